cmake_minimum_required(VERSION 3.22)
project(wavedir VERSION 0.1.0 LANGUAGES CXX)

option(WAVEDIR_NATIVE "Compile for this machine's CPU (-march=native)" ON)
option(WAVEDIR_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(WAVEDIR_BUILD_TESTS "Build the Catch2 tests" ON)
option(WAVEDIR_BUILD_BENCH "Build the Google Benchmark programs under tests/bench" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# -O3, never -Ofast: the numerics rely on IEEE semantics (NaN checks, exact determinism).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)

add_library(wavedir_warnings INTERFACE)
target_compile_options(wavedir_warnings INTERFACE -Wall -Wextra)
if(WAVEDIR_NATIVE)
  target_compile_options(wavedir_warnings INTERFACE -march=native)
endif()
if(WAVEDIR_SANITIZE)
  target_compile_options(wavedir_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(wavedir_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Build description recorded in --version and in every report.
set(WAVEDIR_BUILD_FLAGS "${CMAKE_BUILD_TYPE} ${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_CXX_FLAGS_RELEASE} native=${WAVEDIR_NATIVE} sanitize=${WAVEDIR_SANITIZE}")

add_subdirectory(lib)
add_subdirectory(apps/wavedir)
add_subdirectory(apps/predict_example)
if(WAVEDIR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# One static library per area (docs/design.md §2), so an area builds and tests alone.
# wavedir_area(NAME DEPS ...) compiles every lib/src/NAME/*.cpp. DEPS are the area's direct
# edges in the layering of docs/design.md §10: the links' transitive closure is exactly the set
# of areas the area may include, and the test architecture.layering
# (tests/architecture/layering.cmake, which holds the allowed table) fails on any other link.
# An area is added here with its first source file, not before.
function(wavedir_area name)
  cmake_parse_arguments(A "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  if(name STREQUAL "core")
    list(APPEND sources ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
  endif()
  if(NOT sources)
    message(FATAL_ERROR "lib/src/${name}/ has no sources: add the area with its first source")
  endif()
  add_library(wavedir_${name} STATIC ${sources})
  target_include_directories(wavedir_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(wavedir_${name} PUBLIC ${A_DEPS} PRIVATE wavedir_warnings)
endfunction()

# Git commit at configure time; "unknown" outside a git checkout.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE WAVEDIR_GIT_COMMIT
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0 OR WAVEDIR_GIT_COMMIT STREQUAL "")
  set(WAVEDIR_GIT_COMMIT "unknown")
endif()
configure_file(src/core/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)

wavedir_area(core DEPS Eigen3::Eigen nlohmann_json::nlohmann_json spdlog::spdlog Threads::Threads)
# Only the hashing (core/sha256.cpp) uses libcrypto.
target_link_libraries(wavedir_core PRIVATE OpenSSL::Crypto)
wavedir_area(io DEPS wavedir_core Boost::headers)
wavedir_area(metrics DEPS wavedir_io)
wavedir_area(data DEPS wavedir_io)
wavedir_area(sim DEPS wavedir_io)
target_link_libraries(wavedir_sim PRIVATE wavedir_sleef)
wavedir_area(nn DEPS wavedir_core)
# nn::gemm (a header template) compiles its libxsmm path wherever it is included.
target_link_libraries(wavedir_nn PUBLIC wavedir_xsmm)
wavedir_area(spectral DEPS wavedir_data)
# models: the MLP's spectral input computes its features with the spectral area's.
wavedir_area(models DEPS wavedir_nn wavedir_io wavedir_spectral)
wavedir_area(train DEPS wavedir_models wavedir_data)
wavedir_area(experiment DEPS wavedir_train wavedir_sim wavedir_metrics wavedir_spectral)
wavedir_area(review DEPS wavedir_metrics)

add_library(wavedir_lib INTERFACE)
target_link_libraries(wavedir_lib INTERFACE wavedir_experiment wavedir_review)

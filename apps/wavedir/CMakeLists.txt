file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(wavedir ${app_sources})
target_link_libraries(wavedir PRIVATE wavedir_lib CLI11::CLI11 wavedir_warnings)
# The sanitizer build of .ci/run compiles the CLI's own code (option parsing and wiring, no
# numerics) at -O0 to save CPU; every other build leaves it at the build type's flags.
set(WAVEDIR_APP_CODE_FLAGS "" CACHE STRING "Extra compile flags for the CLI's own code (.ci/run's sanitizer build: -O0)")
if(WAVEDIR_APP_CODE_FLAGS)
  target_compile_options(wavedir PRIVATE ${WAVEDIR_APP_CODE_FLAGS})
endif()

file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(wavedir ${app_sources})
target_link_libraries(wavedir PRIVATE wavedir_lib CLI11::CLI11 wavedir_warnings)

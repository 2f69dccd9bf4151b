# Each tests/bench/bench_*.cpp is one Google Benchmark program; none runs under ctest.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE wavedir_lib benchmark::benchmark wavedir_warnings)
endforeach()

# libFuzzer targets (WAVEDIR_FUZZ=ON, clang only; scripts/fuzz.sh configures, builds and runs
# them). The library areas are compiled with -fsanitize=fuzzer-no-link,address,undefined (see the
# top-level CMakeLists.txt); each target links only the areas it reads through.
function(wavedir_fuzz_target name area)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${area} wavedir_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE WAVEDIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

wavedir_fuzz_target(fuzz_csv wavedir_io)
wavedir_fuzz_target(fuzz_csv_format wavedir_io)
wavedir_fuzz_target(fuzz_format wavedir_io)
wavedir_fuzz_target(fuzz_safetensors wavedir_io)
wavedir_fuzz_target(fuzz_checkpoint wavedir_models)
wavedir_fuzz_target(fuzz_config wavedir_experiment)

# The seeds that are not the repository's files as they are (checkpoints, a canonical CSV).
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE wavedir_models wavedir_warnings)

add_custom_target(fuzz_all DEPENDS fuzz_csv fuzz_csv_format fuzz_format fuzz_safetensors fuzz_checkpoint fuzz_config fuzz_make_seeds)

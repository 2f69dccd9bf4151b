# The regression suite (docs/regression.md): the small pipeline's reports against the committed
# baselines. Label `regression`; plain ctest (as .ci/run runs it) includes it.
add_executable(validate_reports validate_reports.cpp)
target_link_libraries(validate_reports PRIVATE wavedir_test_support wavedir_warnings)
add_test(NAME regression.pipeline
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:wavedir> $<TARGET_FILE:validate_reports>
          ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(regression.pipeline PROPERTIES LABELS regression TIMEOUT 600)

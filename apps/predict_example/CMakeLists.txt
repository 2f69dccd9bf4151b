# A minimal program embedding wavedir::train::Predictor (docs/predict.md).
add_executable(predict_example predict_example.cpp)
target_link_libraries(predict_example PRIVATE wavedir_train wavedir_warnings)

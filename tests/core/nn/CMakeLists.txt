hc_gtest(test_nn LABELS core
  SOURCES
    test_mlp.cpp
    test_gradient.cpp
    test_weight_schedule.cpp
    test_min_max_scaler.cpp
    test_model_json.cpp
    test_training.cpp
    test_batch_pass.cpp
  DEPS hc_nn)

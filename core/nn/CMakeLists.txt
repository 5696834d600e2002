# core/nn: MLP, scaling, loss, trainers (backprop, Levenberg-Marquardt), model JSON. Qt-free.
hc_core_library(hc_nn
  SOURCES
    mlp.cpp
    loss.cpp
    batch_pass.cpp
    weight_schedule.cpp
    training.cpp
    backprop.cpp
    levenberg_marquardt.cpp
    min_max_scaler.cpp
    model_json.cpp
  DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)

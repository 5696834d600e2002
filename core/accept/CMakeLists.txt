# core/accept: acceptance-test plans, their run on the twin, the judge and the seal-wear trend.
hc_core_library(hc_accept SOURCES plan.cpp run.cpp twin_runner.cpp judge.cpp trend.cpp
  DEPS hc_eval hc_rig hc_data hc_numeric nlohmann_json::nlohmann_json)

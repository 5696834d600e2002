# End-to-end runs of the command line on the default campaign.
if(TARGET hydrocast-cli)
  hc_gtest(e2e_default_campaign LABELS e2e SOURCES test_default_campaign.cpp DEPS hc_data hc_rig TIMEOUT 1200)
  set_tests_properties(e2e_default_campaign PROPERTIES FIXTURES_SETUP default_campaign
    ENVIRONMENT "HC_BIN_DIR=${CMAKE_BINARY_DIR}/bin;HC_E2E_DIR=${CMAKE_BINARY_DIR}/e2e")
endif()
if(TARGET hydrocast-cli)
  hc_gtest(e2e_train_evaluate LABELS e2e SOURCES test_train_evaluate.cpp DEPS nlohmann_json::nlohmann_json TIMEOUT 240)
  set_tests_properties(e2e_train_evaluate PROPERTIES FIXTURES_REQUIRED default_campaign
    ENVIRONMENT "HC_BIN_DIR=${CMAKE_BINARY_DIR}/bin;HC_E2E_DIR=${CMAKE_BINARY_DIR}/e2e")
endif()

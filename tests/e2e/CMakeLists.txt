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
# The Debian package: cpack, lintian, dpkg-deb checks; as root also apt-get install, run, purge.
if(TARGET hydrocast AND TARGET hc_package_inputs)
  add_test(NAME e2e_package COMMAND ${PROJECT_SOURCE_DIR}/scripts/package-check.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(e2e_package PROPERTIES LABELS e2e TIMEOUT 900 RUN_SERIAL ON)
endif()
# hydrocast-cli report on a small campaign made in the test: HTML and PDF read back
if(TARGET hydrocast-cli AND TARGET hc_report)
  hc_gtest(e2e_report LABELS e2e SOURCES test_report.cpp DEPS nlohmann_json::nlohmann_json Qt6::Gui TIMEOUT 300)
  set_tests_properties(e2e_report PROPERTIES
    ENVIRONMENT "HC_SOURCE_DIR=${PROJECT_SOURCE_DIR};HC_BIN_DIR=${CMAKE_BINARY_DIR}/bin;HC_E2E_DIR=${CMAKE_BINARY_DIR}/e2e;HC_SCREENSHOT_DIR=${CMAKE_BINARY_DIR}/screenshots;QT_QPA_PLATFORM=offscreen")
endif()
# acceptance tests through hydrocast-cli: the plan on the twin, the verdict, the certificate (en, de, zh_CN), the trend
if(TARGET hydrocast-cli AND TARGET hc_report)
  hc_gtest(e2e_acceptance LABELS e2e SOURCES test_acceptance.cpp DEPS nlohmann_json::nlohmann_json Qt6::Core TIMEOUT 600)
  set_tests_properties(e2e_acceptance PROPERTIES
    ENVIRONMENT "HC_SOURCE_DIR=${PROJECT_SOURCE_DIR};HC_BIN_DIR=${CMAKE_BINARY_DIR}/bin;HC_E2E_DIR=${CMAKE_BINARY_DIR}/e2e;HC_SCREENSHOT_DIR=${CMAKE_BINARY_DIR}/screenshots;QT_QPA_PLATFORM=offscreen")
endif()

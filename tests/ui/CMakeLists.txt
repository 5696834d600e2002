# tests/ui: QtTest suites of the desktop app (label ui; the live-view
# benchmark has label bench). Offscreen except the one run under Xvfb.
if(NOT TARGET hc_ui)
  return()
endif()
set(HC_SCREENSHOT_DIR ${CMAKE_BINARY_DIR}/screenshots)
function(hc_qtest name)
  cmake_parse_arguments(A "XVFB" "TIMEOUT" "LABELS;SOURCES" ${ARGN})
  hc_labels_built()
  if(NOT hc_build_it)
    return()
  endif()
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE hc_ui Qt6::Test)
  hc_target_defaults(${name})
  if(NOT "bench" IN_LIST A_LABELS)
    hc_test_defaults(${name})
    hc_pch_holder(hc_pch_qtest HEADERS ${HC_PCH_STD_HEADERS} <QtTest> <QApplication> <QComboBox> <QLabel> <QLineEdit>
      <QPushButton> <QTableWidget> <QTemporaryDir> <QVBoxLayout> <QtCharts/QChartView> <nlohmann/json.hpp>
      DEPS hc_ui Qt6::Test)
    hc_use_pch(${name} hc_pch_qtest)
    # the test includes its own .moc, so AUTOMOC's mocs_compilation.cpp is empty: loading the
    # precompiled header into it cost 2-3 s a test
    set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/${name}_autogen/mocs_compilation.cpp
      PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  endif()
  if(A_XVFB)
    add_test(NAME ${name} COMMAND xvfb-run -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${name}>)
    set(platform "QT_QPA_PLATFORM=xcb")
  else()
    add_test(NAME ${name} COMMAND ${name})
    set(platform "QT_QPA_PLATFORM=offscreen")
  endif()
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${A_LABELS}" TIMEOUT ${A_TIMEOUT}
    ENVIRONMENT "${platform};HC_SOURCE_DIR=${PROJECT_SOURCE_DIR};HC_SCREENSHOT_DIR=${HC_SCREENSHOT_DIR};HC_BIN_DIR=${CMAKE_BINARY_DIR}/bin;QT_LOGGING_RULES=qt.qpa.*=false")
endfunction()

hc_qtest(test_ui_experiment_run LABELS ui SOURCES test_experiment_run.cpp)
hc_qtest(test_ui_models LABELS ui SOURCES test_models.cpp)
hc_qtest(test_ui_acceptance LABELS ui SOURCES test_acceptance_dialog.cpp)
hc_qtest(test_ui_trend LABELS ui SOURCES test_trend_dialog.cpp)
# the analysis charts on Qt Charts: zoom, pan, reset, legend, crosshair, units, exports
hc_qtest(test_ui_chart_view LABELS ui SOURCES test_chart_view.cpp)
# the live view paused, scrolled back, zoomed, read off and marked
hc_qtest(test_ui_live_explore LABELS ui SOURCES test_live_explore.cpp)
hc_qtest(test_ui_help LABELS ui SOURCES test_help.cpp)
hc_qtest(test_ui_main_window LABELS ui SOURCES test_main_window.cpp TIMEOUT 400)
hc_qtest(test_ui_wizard_xvfb XVFB LABELS ui SOURCES test_wizard_xvfb.cpp)
hc_qtest(bench_ui_live_view LABELS bench SOURCES bench_live_view.cpp TIMEOUT 900)
if(TARGET hydrocast-cli AND TARGET bench_ui_live_view)
  add_dependencies(bench_ui_live_view hydrocast-cli)
endif()
if(TARGET hydrocast)
  add_test(NAME test_ui_app_start COMMAND hydrocast --quit-after-show)
  set_tests_properties(test_ui_app_start PROPERTIES LABELS ui TIMEOUT 60
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_LOGGING_RULES=qt.qpa.*=false" PASS_REGULAR_EXPRESSION "shown in [0-9]+ ms")
endif()
# ui/report: charts, writers and the GUI's exports, read back
hc_qtest(test_ui_report LABELS ui SOURCES test_report.cpp)
# Settings, themes and translations
hc_qtest(test_ui_settings LABELS ui SOURCES test_settings.cpp)
hc_qtest(test_ui_language LABELS ui SOURCES test_language.cpp)
hc_qtest(test_ui_appearance LABELS ui SOURCES test_appearance.cpp)
add_test(NAME test_ui_appearance_hidpi COMMAND test_ui_appearance)
set_tests_properties(test_ui_appearance_hidpi PROPERTIES LABELS ui TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_SCALE_FACTOR=2;HC_SOURCE_DIR=${PROJECT_SOURCE_DIR};HC_SCREENSHOT_DIR=${HC_SCREENSHOT_DIR};QT_LOGGING_RULES=qt.qpa.*=false")
hc_qtest(test_ui_translations LABELS ui SOURCES test_translations.cpp)
target_compile_definitions(test_ui_translations PRIVATE HC_LUPDATE="$<TARGET_FILE:Qt6::lupdate>")
# the app's IoSource over the serial line protocol to hydrocast-rig on a pty
if(TARGET hydrocast-rig)
  hc_qtest(test_ui_io_source LABELS ui SOURCES test_io_source.cpp)
  add_dependencies(test_ui_io_source hydrocast-rig)
  # Run -> Acceptance test over the app's serial and Modbus sources, the port handed over and back
  hc_qtest(test_ui_acceptance_link LABELS ui SOURCES test_acceptance_link.cpp)
  add_dependencies(test_ui_acceptance_link hydrocast-rig)
endif()
if(TARGET hydrocast)
  # the start options: a language and theme for one start; a bad value is refused with a message
  add_test(NAME test_ui_app_start_options COMMAND hydrocast --language zh_CN --theme dark --quit-after-show)
  add_test(NAME test_ui_app_bad_language COMMAND hydrocast --language fr --quit-after-show)
  set_tests_properties(test_ui_app_start_options PROPERTIES LABELS ui TIMEOUT 60
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_LOGGING_RULES=qt.qpa.*=false" PASS_REGULAR_EXPRESSION "shown in [0-9]+ ms")
  set_tests_properties(test_ui_app_bad_language PROPERTIES LABELS ui TIMEOUT 60
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_LOGGING_RULES=qt.qpa.*=false"
    PASS_REGULAR_EXPRESSION "--language fr: not one of en, de, zh_CN")
endif()
# the training view on a small simulated campaign (needs hydrocast-cli simulate)
if(TARGET hydrocast-cli)
  hc_qtest(test_ui_training LABELS ui SOURCES test_training_view.cpp TIMEOUT 900)
  add_dependencies(test_ui_training hydrocast-cli)
endif()
# Campaign -> Import data...: real-export look-alikes through the dialog, its profile read by import-csv
if(TARGET hydrocast-cli)
  hc_qtest(test_ui_import LABELS ui SOURCES test_import_dialog.cpp)
  add_dependencies(test_ui_import hydrocast-cli)
endif()

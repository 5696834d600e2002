# ui/: the desktop app's widgets, presenters and models (library hc_ui).
# Presenters, models and sources need Qt Core only and are tested without
# widgets. The live view paints its plots with QPainter (plot/plot_panel.cpp); the
# analysis charts are Qt Charts views (plot/chart_view.cpp).
# ui/report: the report and exports (hc_report), Qt Gui only, shared with hydrocast-cli.
add_subdirectory(report)
qt_add_resources(HC_UI_RESOURCES ${PROJECT_SOURCE_DIR}/resources/hydrocast.qrc)
add_library(hc_ui STATIC
  settings/app_settings.cpp
  sources/io_source.cpp
  presenters/experiment_run.cpp
  presenters/safety_monitor.cpp
  presenters/matrix_text.cpp
  presenters/campaign.cpp
  presenters/training_run.cpp
  presenters/cv_curves.cpp
  presenters/acceptance_run.cpp
  models/stroke_list_model.cpp
  models/event_log_model.cpp
  plot/sample_ring.cpp
  plot/plot_panel.cpp
  plot/chart_view.cpp
  widgets/live_view.cpp
  widgets/training_view.cpp
  widgets/results_view.cpp
  presenters/background_job.hpp
  widgets/source_dialog.cpp
  widgets/experiment_wizard.cpp
  widgets/main_window.cpp
  widgets/resources.cpp
  widgets/preferences_dialog.cpp
  widgets/acceptance_dialog.cpp
  widgets/trend_dialog.cpp
  widgets/import_dialog.cpp
  widgets/help.cpp
  settings/units.cpp
  settings/theme.cpp
  settings/language.cpp
  ${HC_UI_RESOURCES})
target_include_directories(hc_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(hc_ui PUBLIC Qt6::Widgets Qt6::Charts Qt6::Svg Qt6::SerialPort hc_rig hc_data hc_eval hc_predict hc_report hc_io)
target_compile_definitions(hc_ui PUBLIC HC_VERSION="${PROJECT_VERSION}")
hc_target_defaults(hc_ui)
hc_unity(hc_ui)
hc_app_code(hc_ui)

# Translations: compiled into hc_report (ui/report/CMakeLists.txt), which hc_ui links.

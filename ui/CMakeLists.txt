# ui/: the desktop app's widgets, presenters and models (library hc_ui).
# Presenters, models and sources need Qt Core only and are tested without
# widgets; Qt Charts is included by plot/plot_panel.cpp alone.
qt_add_resources(HC_UI_RESOURCES ${PROJECT_SOURCE_DIR}/resources/hydrocast.qrc)
add_library(hc_ui STATIC
  settings/app_settings.cpp
  sources/sample_source.hpp
  sources/sim_rig_source.cpp
  sources/replay_source.cpp
  sources/replay_source.hpp
  presenters/experiment_run.cpp
  presenters/safety_monitor.cpp
  presenters/matrix_text.cpp
  presenters/campaign.cpp
  models/stroke_list_model.cpp
  models/event_log_model.cpp
  plot/sample_ring.cpp
  plot/plot_panel.cpp
  widgets/live_view.cpp
  widgets/source_dialog.cpp
  widgets/experiment_wizard.cpp
  widgets/main_window.cpp
  widgets/resources.cpp
  ${HC_UI_RESOURCES})
target_include_directories(hc_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(hc_ui PUBLIC Qt6::Widgets Qt6::Charts Qt6::SerialPort hc_rig hc_data)
if(TARGET hc_io)
  target_link_libraries(hc_ui PUBLIC hc_io)
endif()
target_compile_definitions(hc_ui PUBLIC HC_VERSION="${PROJECT_VERSION}")
hc_target_defaults(hc_ui)

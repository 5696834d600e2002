# ui/report: the report (HTML and PDF) and the exports the desktop app and
# hydrocast-cli share (library hc_report). Qt Gui and Qt Svg only: no
# Widgets, no Qt Charts, so the command line can use it without a display.
add_library(hc_report STATIC chart.cpp report_builder.cpp report_writer.cpp exports.cpp)
target_include_directories(hc_report PUBLIC ${PROJECT_SOURCE_DIR}/ui ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(hc_report PUBLIC Qt6::Gui Qt6::Svg hc_eval hc_predict hc_data)
target_compile_definitions(hc_report PRIVATE HC_VERSION="${PROJECT_VERSION}")
set_target_properties(hc_report PROPERTIES AUTOMOC OFF)
hc_target_defaults(hc_report)

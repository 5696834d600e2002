# ui/report: the report model and its page renderers, shared by the desktop
# app and hydrocast-cli.
# hc_report_model: the report as a model (sections, tables, numbers, chart
# descriptions; report.hpp, chart.hpp), loaded (report_data), computed
# (report_analysis) and laid out as sections (report_builder), and the test
# certificate's model. Qt Core and Gui value types only: no widgets, no
# painting.
add_library(hc_report_model STATIC chart.cpp report_data.cpp report_analysis.cpp report_builder.cpp
  certificate.cpp)
target_include_directories(hc_report_model PUBLIC ${PROJECT_SOURCE_DIR}/ui ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(hc_report_model PUBLIC Qt6::Gui hc_eval hc_predict hc_data hc_accept)
target_compile_definitions(hc_report_model PRIVATE HC_VERSION="${PROJECT_VERSION}")
set_target_properties(hc_report_model PROPERTIES AUTOMOC OFF)
hc_target_defaults(hc_report_model)
hc_unity(hc_report_model)
hc_app_code(hc_report_model)

# hc_report: the renderers that only lay out pages (HTML with inline SVG, PDF)
# through the one chart renderer on Qt Charts (chart_render.cpp), the same as
# the app's interactive charts, so it needs Qt Widgets and a QApplication; the
# command line makes one on the offscreen platform, no display needed. And
# the exports (weights, data, report files).
add_library(hc_report STATIC chart_render.cpp report_writer.cpp exports.cpp)
target_link_libraries(hc_report PUBLIC hc_report_model Qt6::Widgets Qt6::Charts Qt6::Svg)
set_target_properties(hc_report PROPERTIES AUTOMOC OFF)
hc_target_defaults(hc_report)
hc_unity(hc_report)
hc_app_code(hc_report)

# Translations (docs/gui.md, "Translations"): translations/hydrocast_<lang>.ts
# hold every tr() string of ui/ and app/gui; `cmake --build B --target
# update_translations` runs lupdate on them, the build compiles them with
# lrelease into hc_report's resources under :/i18n/, so that the desktop app
# (through hc_ui) and hydrocast-cli (the certificate) read the same files.
find_package(Qt6 6.4 REQUIRED COMPONENTS LinguistTools)
file(GLOB_RECURSE HC_TR_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ui/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.hpp
  ${PROJECT_SOURCE_DIR}/app/gui/*.cpp ${PROJECT_SOURCE_DIR}/app/gui/*.hpp)
set(HC_TS_FILES ${PROJECT_SOURCE_DIR}/translations/hydrocast_de.ts ${PROJECT_SOURCE_DIR}/translations/hydrocast_zh_CN.ts)
qt_add_translations(hc_report TS_FILES ${HC_TS_FILES} RESOURCE_PREFIX /i18n SOURCES ${HC_TR_SOURCES}
  LUPDATE_OPTIONS -locations none)

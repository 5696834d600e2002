# the text-stream profile and line parser: Qt-free, compiled in here (core/io needs Qt and is not in the fuzz tree)
hc_fuzz_target(fuzz_text_line SOURCE fuzz_text_line.cpp CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus LABEL core
  DEPS hc_data nlohmann_json::nlohmann_json)
if(HC_FUZZ)
  target_sources(fuzz_text_line PRIVATE ${PROJECT_SOURCE_DIR}/core/io/text_profile.cpp)
else()
  target_sources(fuzz_text_line_replay PRIVATE ${PROJECT_SOURCE_DIR}/core/io/text_profile.cpp)
endif()

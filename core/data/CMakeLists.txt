# core/data: samples, strokes, the campaign store (SQLite), CSV in/out, cleaning.
hc_core_library(hc_data
  SOURCES sample.cpp campaign_store.cpp csv.cpp csv_sniff.cpp lvm.cpp cleaning.cpp phases.cpp stroke_detector.cpp
  DEPS hc_numeric SQLite::SQLite3 nlohmann_json::nlohmann_json)

hc_gtest(test_data LABELS core
  SOURCES test_campaign_store.cpp test_csv.cpp test_csv_import.cpp test_cleaning.cpp test_phases.cpp
  DEPS hc_data)

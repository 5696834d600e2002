# tests/io: core/io units and the integration tests of hydrocast-rig against
# hydrocast-cli acquire over pseudo-terminals. Counts are checked against the
# rig's --log, never against the acquiring side's own counters.
hc_gtest(test_io_units LABELS io SOURCES test_io_units.cpp DEPS hc_io Qt6::Core TIMEOUT 60)
if(UNIX AND TARGET hydrocast-rig AND TARGET hydrocast-cli)
  hc_gtest(test_io_link LABELS io SOURCES test_io_link.cpp link_harness.cpp DEPS hc_io hc_daq hc_data Qt6::Core TIMEOUT 300)
  hc_gtest(test_io_soak LABELS soak SOURCES test_io_soak.cpp link_harness.cpp DEPS hc_io hc_daq hc_data Qt6::Core TIMEOUT 1200)
endif()

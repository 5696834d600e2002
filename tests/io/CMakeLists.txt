# tests/io: core/io units and the integration tests of hydrocast-rig against
# hydrocast-cli acquire over pseudo-terminals. Counts are checked against the
# rig's --log, never against the acquiring side's own counters.
hc_gtest(test_io_units LABELS io SOURCES test_io_units.cpp DEPS hc_io hc_rig Qt6::Core TIMEOUT 60)
hc_gtest(test_io_text LABELS io SOURCES test_io_text.cpp DEPS hc_io TIMEOUT 60)
# the one reconnect state machine with a mock transport, and the last working link remembered
hc_gtest(test_io_reconnect LABELS io SOURCES test_io_reconnect.cpp DEPS hc_io Qt6::Core TIMEOUT 60)
# the built-in simulated rig as a source (the desktop app's default)
hc_gtest(test_io_simulated LABELS io SOURCES test_io_simulated.cpp DEPS hc_io hc_rig Qt6::Core TIMEOUT 60)
# a campaign file played back as a source (the desktop app's replay)
hc_gtest(test_io_replay LABELS io SOURCES test_io_replay.cpp DEPS hc_io hc_data Qt6::Core TIMEOUT 60)
if(UNIX AND TARGET hydrocast-rig AND TARGET hydrocast-cli)
  # the rig device and acquire on a pseudo-terminal pair, compiled once for every test that drives them
  add_library(hc_test_link_harness STATIC link_harness.cpp)
  set_target_properties(hc_test_link_harness PROPERTIES AUTOMOC OFF)
  target_link_libraries(hc_test_link_harness PUBLIC hc_io hc_daq hc_data Qt6::Core nlohmann_json::nlohmann_json)
  hc_target_defaults(hc_test_link_harness)
  hc_test_defaults(hc_test_link_harness)
  hc_gtest(test_io_link LABELS io SOURCES test_io_link.cpp DEPS hc_test_link_harness hc_io TIMEOUT 300)
  # a text-stream device (hydrocast-rig --wire text) read through a profile
  hc_gtest(test_io_text_link LABELS io SOURCES test_io_text_link.cpp DEPS hc_test_link_harness hc_io TIMEOUT 180)
  hc_gtest(test_io_soak LABELS soak SOURCES test_io_soak.cpp DEPS hc_test_link_harness hc_io TIMEOUT 1200)
endif()
# Modbus RTU against independent peers: mbpoll, a libmodbus slave (tests/io/modbus_test_slave.c)
find_path(HC_MODBUS_INCLUDE modbus/modbus.h)
find_library(HC_MODBUS_LIB modbus)
find_program(HC_MBPOLL mbpoll)
find_program(HC_SOCAT socat)
if(UNIX AND TARGET hydrocast-rig AND TARGET hydrocast-cli AND HC_MODBUS_INCLUDE AND HC_MODBUS_LIB AND HC_MBPOLL AND HC_SOCAT)
  add_executable(modbus_test_slave modbus_test_slave.c)
  target_include_directories(modbus_test_slave PRIVATE ${HC_MODBUS_INCLUDE})
  target_link_libraries(modbus_test_slave PRIVATE ${HC_MODBUS_LIB})
  target_compile_options(modbus_test_slave PRIVATE -Wall -Wextra -Wpedantic -Werror)
  add_library(hc_test_modbus_peers STATIC modbus_peers.cpp)
  set_target_properties(hc_test_modbus_peers PROPERTIES AUTOMOC OFF)
  target_link_libraries(hc_test_modbus_peers PUBLIC hc_test_link_harness)
  hc_target_defaults(hc_test_modbus_peers)
  hc_test_defaults(hc_test_modbus_peers)
  hc_gtest(test_io_modbus LABELS io SOURCES test_io_modbus.cpp DEPS hc_test_modbus_peers hc_io ${HC_MODBUS_LIB}
    TIMEOUT 300)
  target_include_directories(test_io_modbus PRIVATE ${HC_MODBUS_INCLUDE})
  add_dependencies(test_io_modbus modbus_test_slave hydrocast-rig hydrocast-cli)
  hc_gtest(test_io_modbus_bench LABELS bench SOURCES test_io_modbus_bench.cpp DEPS hc_test_modbus_peers hc_io
    TIMEOUT 1200)
  hc_gtest(test_io_modbus_soak LABELS soak SOURCES test_io_modbus_soak.cpp DEPS hc_test_modbus_peers hc_io
    TIMEOUT 1200)
endif()
# an acceptance plan over the line protocol and Modbus RTU, against the same plan on the twin in process
if(UNIX AND TARGET hydrocast-rig AND TARGET hydrocast-cli)
  hc_gtest(test_io_acceptance LABELS io SOURCES test_io_acceptance.cpp DEPS hc_test_link_harness hc_io hc_accept
    TIMEOUT 400)
  add_dependencies(test_io_acceptance hydrocast-rig hydrocast-cli)
endif()
# acquire remembers the last working link in the desktop app's settings: in the tests, settings of their own
foreach(t test_io_link test_io_text_link test_io_soak test_io_modbus test_io_modbus_bench test_io_modbus_soak
    test_io_acceptance)
  if(TEST ${t})
    set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/settings")
  endif()
endforeach()

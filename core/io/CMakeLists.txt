# core/io: transports (serial line protocol, in-process simulated rig, replay,
# mock) behind one Source interface, calibration, and the acquisition session
# that writes to the campaign store; the Modbus RTU client and its register
# maps. Qt Core, SerialPort and SerialBus only; no widgets,
# nothing POSIX-only.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core SerialPort SerialBus)
# the shipped Modbus register maps (resources/modbus/*.json), embedded
foreach(map hydrocast-rig generic-daq ethernet-io)
  string(REPLACE "-" "_" var ${map})
  file(READ ${PROJECT_SOURCE_DIR}/resources/modbus/${map}.json HC_MAP_${var})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/modbus/${map}.json)
endforeach()
configure_file(modbus_maps_embedded.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/modbus_maps_embedded.cpp @ONLY)
hc_core_library(hc_io
  SOURCES
    source.hpp source.cpp
    calibration.cpp
    link_lifecycle.hpp link_lifecycle.cpp
    serial_port_worker.hpp serial_port_worker.cpp
    serial_line_source.hpp serial_line_source.cpp
    simulated_source.hpp simulated_source.cpp
    replay_source.hpp replay_source.cpp
    mock_transport.hpp calibration.hpp ports.hpp
    acquisition_session.hpp acquisition_session.cpp
    ports.cpp
    modbus_map.hpp modbus_map.cpp ${CMAKE_CURRENT_BINARY_DIR}/modbus_maps_embedded.cpp
    modbus_rtu_source.hpp modbus_rtu_source.cpp
    link.hpp link.cpp
    rig_link_port.hpp rig_link_port.cpp
    setpoint_commands.hpp setpoint_commands.cpp
    text_profile.hpp text_profile.cpp
    text_stream_source.hpp text_stream_source.cpp
  DEPS hc_daq hc_data hc_rig hc_accept nlohmann_json::nlohmann_json Qt6::Core Qt6::SerialPort Qt6::SerialBus)
set_target_properties(hc_io PROPERTIES AUTOMOC ON)

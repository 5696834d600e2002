# core/daq: the DAQ line protocol (docs/daq-protocol.md): CRC, frame codec,
# streaming framer, sequence tracking, channel scaling. No Qt.
hc_core_library(hc_daq
  SOURCES
    crc16.cpp
    channels.cpp
    frame.cpp
    framer.cpp
    sequence.cpp
    link_budget.cpp
    modbus_rtu.cpp
  DEPS)

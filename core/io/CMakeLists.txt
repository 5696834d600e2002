# core/io: transports (serial line protocol, in-process simulated rig, replay,
# mock) behind one Source interface, calibration, and the acquisition session
# that writes to the campaign store. Qt Core + SerialPort only; no widgets,
# nothing POSIX-only.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core SerialPort SerialBus)
hc_core_library(hc_io
  SOURCES
    source.hpp source.cpp
    calibration.cpp
    stroke_detector.cpp
    serial_line_transport.hpp serial_line_transport.cpp
    simulated_source.hpp simulated_source.cpp
    replay_source.hpp replay_source.cpp
    mock_transport.hpp stroke_detector.hpp calibration.hpp ports.hpp
    acquisition_session.hpp acquisition_session.cpp
    ports.cpp
  DEPS hc_daq hc_data hc_rig Qt6::Core Qt6::SerialPort Qt6::SerialBus)
set_target_properties(hc_io PROPERTIES AUTOMOC ON)

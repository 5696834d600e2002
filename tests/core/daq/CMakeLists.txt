hc_gtest(test_daq LABELS core
  SOURCES
    test_crc16.cpp
    test_channels.cpp
    test_frame.cpp
    test_framer.cpp
    test_sequence.cpp
    test_protocol_doc.cpp
  DEPS hc_daq)

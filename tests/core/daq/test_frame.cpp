// SPDX-License-Identifier: GPL-3.0-or-later
#include "daq/frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "daq/crc16.hpp"
#include "frame_gen.hpp"

namespace hydrocast::daq {
namespace {

using test::FrameGen;
using test::with_crc;

DecodeError error_of(const std::string& line) {
  const DecodeResult r = decode_line(line);
  EXPECT_FALSE(r.ok()) << line;
  return r.ok() ? DecodeError::empty : r.error().code;
}

TEST(Frame, DataFrameTextIsFixedDecimalsAndCrcOverBody) {
  DataFrame f{3, 1234567, 1234567000, {66000, 1800, 4100, 4000, 123456}};
  const std::string body = "D,3,1234567,1234567000,6.6000,0.1800,4.100,40.00,123.456";
  char hex[5];
  std::snprintf(hex, sizeof hex, "%04X", static_cast<unsigned>(crc16(body)));
  const std::string expected = "$" + body + "*" + hex + "\n";
  EXPECT_EQ(encode(f), expected);
  char buf[kMaxLineBytes];
  EXPECT_EQ(std::string(buf, encode_data(f, buf)), expected);
  const DecodeResult r = decode_line(expected);
  ASSERT_TRUE(r.ok()) << describe(r.error());
  EXPECT_EQ(std::get<DataFrame>(r.value()), f);
}

TEST(Frame, NegativeSmallAndMissingValues) {
  DataFrame f{0, 0, 0, {-5, -250000, kMissing, -1, 0}};
  const std::string line = encode(f);
  EXPECT_NE(line.find("D,0,0,0,-0.0005,-25.0000,,-0.01,0.000*"), std::string::npos) << line;
  const DecodeResult r = decode_line(line);
  ASSERT_TRUE(r.ok()) << describe(r.error());
  EXPECT_EQ(std::get<DataFrame>(r.value()), f);
}

TEST(Frame, EngineeringValuesExactToTheStatedDecimals) {
  // Each channel's value survives to its wire resolution: 0.0001 MPa, 0.001 L/min, 0.01 degC, 0.001 mm.
  const double in[] = {12.34567, 0.18004, 4.1236, 39.996, 239.7464};
  const double expect[] = {12.3457, 0.1800, 4.124, 40.00, 239.746};
  const char* text[] = {"12.3457", "0.1800", "4.124", "40.00", "239.746"};
  DataFrame f;
  for (std::size_t i = 0; i < kChannelCount; ++i) {
    f.value[i] = engineering_to_counts(kChannels[i].channel, in[i]);
  }
  const std::string line = encode(f);
  const DataFrame back = std::get<DataFrame>(decode_line(line).value());
  for (std::size_t i = 0; i < kChannelCount; ++i) {
    EXPECT_NE(line.find(text[i]), std::string::npos) << line;
    const double v = counts_to_engineering(kChannels[i].channel, back.value[i]);
    EXPECT_NEAR(v, expect[i], 1e-9) << kChannels[i].name;
    EXPECT_LE(std::fabs(v - in[i]), 0.5 * std::pow(10.0, -kChannels[i].decimals) + 1e-12);
  }
}

TEST(Frame, RoundTripEveryFrameAndCommandType) {
  FrameGen gen(20240611);
  for (std::size_t type = 0; type < std::variant_size_v<Frame>; ++type) {
    for (int n = 0; n < 2000; ++n) {
      const Frame f = gen.make(type);
      ASSERT_EQ(f.index(), type);
      const std::string line = encode(f);
      ASSERT_LE(line.size(), kMaxLineBytes);
      const DecodeResult r = decode_line(line);
      ASSERT_TRUE(r.ok()) << line << " " << describe(r.error());
      ASSERT_EQ(r.value(), f) << line;
      ASSERT_EQ(encode(r.value()), line);
    }
  }
}

TEST(Frame, CommandsAreTheCFrames) {
  FrameGen gen(1);
  for (std::size_t type = 0; type < std::variant_size_v<Frame>; ++type) {
    const std::string line = encode(gen.make(type));
    EXPECT_EQ(is_command(gen.make(type)), line.rfind("$C,", 0) == 0) << line;
  }
}

TEST(Frame, CommandTexts) {
  EXPECT_NE(encode(SetDirectionalValve{7, 17, ValvePosition::retract}).find("$C,7,V17,R*"),
            std::string::npos);
  EXPECT_NE(encode(SetRelief25{8, 1500}).find("$C,8,RV25,1.500*"), std::string::npos);
  EXPECT_NE(encode(SetThrottle9{9, 6000}).find("$C,9,TH9,6.000*"), std::string::npos);
  EXPECT_NE(encode(SetValve8{10, 2000}).find("$C,10,SC8,2.000*"), std::string::npos);
  EXPECT_NE(encode(SetHeaterSetpoint{11, 4650}).find("$C,11,HEATSP,46.50*"), std::string::npos);
  EXPECT_NE(encode(SetHeater{12, true}).find("$C,12,HEAT,1*"), std::string::npos);
  EXPECT_NE(encode(SetRate{13, 1000}).find("$C,13,RATE,1000*"), std::string::npos);
  EXPECT_NE(encode(AckFrame{14, AckCode::ok, ""}).find("$A,14,OK*"), std::string::npos);
}

TEST(Frame, LineEndVariantsAccepted) {
  const std::string line = encode(Heartbeat{42});
  const std::string bare = line.substr(0, line.size() - 1);
  for (const std::string& s : {bare, bare + "\n", bare + "\r\n", bare + "\r"}) {
    const DecodeResult r = decode_line(s);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(std::get<Heartbeat>(r.value()).id, 42u);
  }
}

TEST(Frame, RejectsWhatTheGrammarDoesNot) {
  EXPECT_EQ(error_of(""), DecodeError::empty);
  EXPECT_EQ(error_of("\r\n"), DecodeError::empty);
  EXPECT_EQ(error_of("D,1,2*0000"), DecodeError::no_start);
  EXPECT_EQ(error_of("$C,1,HB"), DecodeError::no_checksum);
  EXPECT_EQ(error_of("$C,1,HB*12"), DecodeError::no_checksum);
  // Lower-case hex digits are not canonical: find a line whose checksum has a letter.
  for (uint32_t id = 0;; ++id) {
    std::string line = encode(Heartbeat{id});
    const std::size_t star = line.find('*');
    if (line.find_first_of("ABCDEF", star) == std::string::npos) continue;
    for (std::size_t i = star; i < line.size(); ++i) line[i] = static_cast<char>(std::tolower(line[i]));
    EXPECT_EQ(error_of(line), DecodeError::no_checksum) << line;
    break;
  }
  EXPECT_EQ(error_of("$" + std::string(300, 'A') + "*0000"), DecodeError::too_long);
  EXPECT_EQ(error_of(with_crc(std::string("C,1,H") + '\0' + "B")), DecodeError::bad_character);
  EXPECT_EQ(error_of(with_crc("C,1,H$B")), DecodeError::bad_character);
  EXPECT_EQ(error_of(with_crc("C,1,H*B")), DecodeError::bad_character);
  EXPECT_EQ(error_of(with_crc("Q,1")), DecodeError::unknown_type);
  EXPECT_EQ(error_of(with_crc("C,1,JUMP")), DecodeError::unknown_type);
  EXPECT_EQ(error_of(with_crc("C,1,HB,1")), DecodeError::bad_field_count);
  {
    // a command of more fields than any takes keeps its id for the error reply (docs/daq-protocol.md)
    std::string many = "C,77,RATE";
    for (int i = 0; i < 20; ++i) many += ",1";
    const DecodeResult r = decode_line(with_crc(many));
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, DecodeError::bad_field_count);
    EXPECT_EQ(r.error().command_id, 77u);
  }
  EXPECT_EQ(error_of(with_crc("D,1,2,3,1.0000,1.0000,1.000,1.00")), DecodeError::bad_field_count);
  EXPECT_EQ(error_of(with_crc("H,2,anything")), DecodeError::unsupported_version);

  // Non-canonical numbers: leading zeros, sign on zero, plus sign, wrong decimals, overflow.
  const std::string good = "D,1,2,3,1.0000,1.0000,1.000,1.00,1.000";
  ASSERT_TRUE(decode_line(with_crc(good)).ok());
  for (const char* bad :
       {"D,01,2,3,1.0000,1.0000,1.000,1.00,1.000", "D,1,4294967296,3,1.0000,1.0000,1.000,1.00,1.000",
        "D,1,2,3,01.0000,1.0000,1.000,1.00,1.000", "D,1,2,3,-0.0000,1.0000,1.000,1.00,1.000",
        "D,1,2,3,+1.0000,1.0000,1.000,1.00,1.000", "D,1,2,3,1.000,1.0000,1.000,1.00,1.000",
        "D,1,2,3,.0000,1.0000,1.000,1.00,1.000", "D,1,2,3,1.0000,1.0000,1.000,1.00,1.0",
        "D,1,2,3,214748.3648,1.0000,1.000,1.00,1.000", "D,1,2,-3,1.0000,1.0000,1.000,1.00,1.000",
        "D,1,2,18446744073709551616,1.0000,1.0000,1.000,1.00,1.000", "D,1,2,3,1e3,1.0000,1.000,1.00,1.000",
        "D, 1,2,3,1.0000,1.0000,1.000,1.00,1.000"}) {
    EXPECT_EQ(error_of(with_crc(bad)), DecodeError::bad_field) << bad;
  }
  EXPECT_EQ(error_of(with_crc("C,1,V7,X")), DecodeError::bad_field);
  EXPECT_EQ(error_of(with_crc("C,1,HEAT,2")), DecodeError::bad_field);
  EXPECT_EQ(error_of(with_crc("A,1,OK,")),
            DecodeError::bad_field);  // an empty message is written by omission
  EXPECT_EQ(error_of(with_crc("A,1,FINE")), DecodeError::bad_field);
  // Hello: channels in order with their v1 names and units.
  const std::string hello = encode(HelloFrame{1, "RIG", "1.0", 1000, 1000, 1, {}});
  ASSERT_TRUE(decode_line(hello).ok());
  std::string swapped = hello.substr(1, hello.find('*') - 1);
  swapped.replace(swapped.find("pn:MPa"), 6, "pn:bar");
  EXPECT_EQ(error_of(with_crc(swapped)), DecodeError::bad_field);
}

TEST(Frame, CommandFailuresCarryTheIdForTheAck) {
  for (const char* body : {"C,77,JUMP", "C,77,RATE", "C,77,V7,X", "C,77"}) {
    const DecodeResult r = decode_line(with_crc(body));
    ASSERT_FALSE(r.ok()) << body;
    EXPECT_EQ(r.error().command_id, 77u) << body;
  }
  const DecodeResult r = decode_line(with_crc("C,x,HB"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().command_id, 0u);
  EXPECT_EQ(r.error().field, 1);
}

TEST(Frame, ChecksumMismatchReported) {
  std::string line = encode(Heartbeat{5});
  line[line.size() - 2] = line[line.size() - 2] == '0' ? '1' : '0';
  EXPECT_EQ(error_of(line), DecodeError::bad_checksum);
}

TEST(Frame, EverySingleBitFlipIsDetected) {
  FrameGen gen(99);
  for (const Frame& f : {Frame{DataFrame{3, 1234567, 1234567000, {66000, 1800, 4100, 4000, 123456}}},
                         gen.make(1), gen.make(3), Frame{SetRelief25{17, 2500}}}) {
    const std::string line = encode(f);
    for (std::size_t i = 0; i < line.size(); ++i) {
      for (int bit = 0; bit < 8; ++bit) {
        std::string bad = line;
        bad[i] = static_cast<char>(bad[i] ^ (1 << bit));
        EXPECT_FALSE(decode_line(bad).ok()) << "byte " << i << " bit " << bit << ": " << bad;
      }
    }
  }
}

TEST(Frame, EncoderRefusesWhatTheProtocolCannotCarry) {
  EXPECT_THROW(encode(HelloFrame{1, "", "1.0", 1000, 1000, 1, {}}), std::invalid_argument);
  EXPECT_THROW(encode(HelloFrame{1, "rig 1", "1.0", 1000, 1000, 1, {}}), std::invalid_argument);
  EXPECT_THROW(encode(HelloFrame{1, std::string(33, 'r'), "1.0", 1000, 1000, 1, {}}), std::invalid_argument);
  HelloFrame missing_range{1, "RIG", "1.0", 1000, 1000, 1, {}};
  missing_range.range[2].hi = kMissing;
  EXPECT_THROW(encode(missing_range), std::invalid_argument);
  EXPECT_THROW(encode(AckFrame{1, AckCode::ok, "a,b"}), std::invalid_argument);
  EXPECT_THROW(encode(EventFrame{1, 2, EventKind::info, std::string(65, 'x')}), std::invalid_argument);
  EXPECT_THROW(encode(SetDirectionalValve{1, 8, ValvePosition::extend}), std::invalid_argument);
  EXPECT_THROW(encode(SetRelief25{1, kMissing}), std::invalid_argument);
  EXPECT_THROW(encode(AckFrame{1, static_cast<AckCode>(9), ""}), std::invalid_argument);
  // A hello whose every field is at its widest does not fit 254 bytes.
  HelloFrame wide{0xFFFFFFFF, std::string(32, 'r'), std::string(32, 'f'), 0xFFFFFFFF, 0xFFFFFFFF, 0xFFFFFFFF,
                  {}};
  for (auto& r : wide.range) r = {-2147483647, -2147483647};
  EXPECT_THROW(encode(wide), std::invalid_argument);
}

TEST(Frame, EncodeToAppendsAndReusesTheString) {
  std::string out = "prefix";
  encode_to(Heartbeat{1}, out);
  encode_to(Heartbeat{2}, out);
  EXPECT_EQ(out, "prefix" + encode(Heartbeat{1}) + encode(Heartbeat{2}));
}

TEST(Frame, SampleConversion) {
  const DataFrame f{7, 99, 1500000, {66000, 1800, 6000, 4000, 123456}};
  const Sample s = to_sample(f);
  EXPECT_EQ(s.epoch, 7u);
  EXPECT_EQ(s.seq, 99u);
  EXPECT_DOUBLE_EQ(s.t, 1.5);
  EXPECT_DOUBLE_EQ(s.measured.pn, 6.6e6);
  EXPECT_DOUBLE_EQ(s.measured.qs, 1e-4);  // 6 L/min
  EXPECT_TRUE(std::isnan(s.truth.pn));
  EXPECT_EQ(to_data_frame(s), f);
}

}  // namespace
}  // namespace hydrocast::daq

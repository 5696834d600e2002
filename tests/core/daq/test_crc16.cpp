// SPDX-License-Identifier: GPL-3.0-or-later
#include "daq/crc16.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace hydrocast::daq {
namespace {

TEST(Crc16, PublishedCheckValue) {
  // CRC-16/CCITT-FALSE (a.k.a. CRC-16/IBM-3740) check value from the CRC catalogue.
  EXPECT_EQ(crc16("123456789"), 0x29B1);
  EXPECT_EQ(kCrc16Check, 0x29B1);
  EXPECT_EQ(crc16_bitwise("123456789"), 0x29B1);
}

TEST(Crc16, EmptyInputIsInit) { EXPECT_EQ(crc16(""), 0xFFFF); }

TEST(Crc16, PublishedSingleByteValue) {
  // CRC-CCITT (0xFFFF) of "A", as tabulated for this variant.
  EXPECT_EQ(crc16("A"), 0xB915);
}

TEST(Crc16, TableMatchesBitwiseAndUpdateComposes) {
  std::mt19937 rng(7);
  for (int n = 0; n < 200; ++n) {
    std::string s(static_cast<std::size_t>(rng() % 100), '\0');
    for (char& c : s) c = static_cast<char>(rng() & 0xFF);
    EXPECT_EQ(crc16(s), crc16_bitwise(s));
    const std::size_t cut = s.empty() ? 0 : rng() % s.size();
    const uint16_t a = crc16_update(kCrc16Init, s.data(), cut);
    EXPECT_EQ(crc16_update(a, s.data() + cut, s.size() - cut), crc16(s));
  }
}

}  // namespace
}  // namespace hydrocast::daq

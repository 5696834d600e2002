// SPDX-License-Identifier: GPL-3.0-or-later
// docs/daq-protocol.md against the codec: its examples decode and re-encode to
// themselves, its rejected lines are rejected for the stated reason, and its
// link-budget tables match the figures the code computes.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../../support/source_dir.hpp"
#include "daq/crc16.hpp"
#include "daq/frame.hpp"
#include "daq/link_budget.hpp"
#include "daq/sequence.hpp"

namespace hydrocast::daq {
namespace {

std::string read_doc() {
  const std::string path = hctest::source_dir() + "/docs/daq-protocol.md";
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot open " << path;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

/// The lines of the fenced code block that follows `<!-- examples: NAME -->`.
std::vector<std::string> example_block(const std::string& name) {
  const std::vector<std::string> doc = lines_of(read_doc());
  const std::string marker = "<!-- examples: " + name + " -->";
  std::vector<std::string> out;
  for (std::size_t i = 0; i < doc.size(); ++i) {
    if (doc[i] != marker) continue;
    std::size_t j = i + 1;
    if (j >= doc.size() || doc[j].rfind("```", 0) != 0) break;
    for (++j; j < doc.size() && doc[j].rfind("```", 0) != 0; ++j) out.push_back(doc[j]);
    break;
  }
  EXPECT_FALSE(out.empty()) << "no example block " << name;
  return out;
}

/// The rows (cells trimmed) of the table that follows `<!-- table: NAME -->`, header and rule excluded.
std::vector<std::vector<std::string>> table(const std::string& name) {
  const std::vector<std::string> doc = lines_of(read_doc());
  const std::string marker = "<!-- table: " + name + " -->";
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < doc.size(); ++i) {
    if (doc[i] != marker) continue;
    for (std::size_t j = i + 3; j < doc.size() && !doc[j].empty() && doc[j][0] == '|'; ++j) {
      std::vector<std::string> cells;
      std::istringstream in(doc[j].substr(1));
      for (std::string c; std::getline(in, c, '|');) {
        const auto a = c.find_first_not_of(' ');
        const auto b = c.find_last_not_of(' ');
        cells.push_back(a == std::string::npos ? "" : c.substr(a, b - a + 1));
      }
      rows.push_back(cells);
    }
    break;
  }
  EXPECT_FALSE(rows.empty()) << "no table " << name;
  return rows;
}

TEST(ProtocolDoc, ValidExamplesDecodeAndReencodeToThemselves) {
  std::set<std::size_t> kinds;
  for (const std::string& line : example_block("valid")) {
    const DecodeResult r = decode_line(line);
    ASSERT_TRUE(r.ok()) << line << ": " << describe(r.error());
    EXPECT_EQ(encode(r.value()), line + "\n");
    kinds.insert(r.value().index());
  }
  EXPECT_EQ(kinds.size(), std::variant_size_v<Frame>) << "every frame and command kind has an example";
}

TEST(ProtocolDoc, SessionExampleDirectionsAndSequence) {
  SequenceTracker seq;
  int data = 0;
  for (const std::string& line : example_block("session")) {
    ASSERT_GE(line.size(), 3u);
    const bool to_device = line.rfind("> ", 0) == 0;
    ASSERT_TRUE(to_device || line.rfind("< ", 0) == 0) << line;
    const DecodeResult r = decode_line(line.substr(2));
    ASSERT_TRUE(r.ok()) << line << ": " << describe(r.error());
    EXPECT_EQ(is_command(r.value()), to_device) << line;
    EXPECT_EQ(encode(r.value()), line.substr(2) + "\n");
    if (const auto* d = std::get_if<DataFrame>(&r.value())) {
      const SeqObservation o = seq.observe(d->epoch, d->seq);
      EXPECT_EQ(o.missing, 0u);
      ++data;
    }
  }
  EXPECT_GT(data, 0);
  EXPECT_EQ(seq.stats().missing + seq.stats().duplicates + seq.stats().backwards, 0u);
}

TEST(ProtocolDoc, InvalidExamplesFailForTheStatedReason) {
  const std::map<std::string, DecodeError> names = {
      {"empty", DecodeError::empty},
      {"no_start", DecodeError::no_start},
      {"too_long", DecodeError::too_long},
      {"bad_character", DecodeError::bad_character},
      {"no_checksum", DecodeError::no_checksum},
      {"bad_checksum", DecodeError::bad_checksum},
      {"unknown_type", DecodeError::unknown_type},
      {"bad_field_count", DecodeError::bad_field_count},
      {"bad_field", DecodeError::bad_field},
      {"unsupported_version", DecodeError::unsupported_version},
  };
  for (const std::string& row : example_block("invalid")) {
    const auto colon = row.find(": ");
    ASSERT_NE(colon, std::string::npos) << row;
    const auto it = names.find(row.substr(0, colon));
    ASSERT_NE(it, names.end()) << row;
    const DecodeResult r = decode_line(row.substr(colon + 2));
    ASSERT_FALSE(r.ok()) << row;
    EXPECT_EQ(r.error().code, it->second) << row << ": " << describe(r.error());
  }
}

TEST(ProtocolDoc, FrameSizesMatchTheCode) {
  const auto rows = table("frame-bytes");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0][0], "typical");
  EXPECT_EQ(std::stoul(rows[0][1]), typical_data_frame_bytes());
  // The typical row quotes its frame: its length plus LF is the figure.
  const std::string& what = rows[0][2];
  const auto a = what.find('`');
  const auto b = what.find('`', a + 1);
  ASSERT_NE(b, std::string::npos);
  const std::string quoted = what.substr(a + 1, b - a - 1);
  ASSERT_TRUE(decode_line(quoted).ok()) << quoted;
  EXPECT_EQ(quoted.size() + 1, typical_data_frame_bytes());
  EXPECT_EQ(rows[1][0], "maximum");
  EXPECT_EQ(std::stoul(rows[1][1]), max_data_frame_bytes());
  EXPECT_LE(max_data_frame_bytes(), kMaxLineBytes);
}

TEST(ProtocolDoc, BaudTableMatchesTheLinkBudget) {
  const auto rows = table("baud");
  std::vector<double> rates;
  for (const auto& row : rows) {
    ASSERT_GE(row.size(), 5u);
    const double rate = std::stod(row[0]);
    rates.push_back(rate);
    const auto typ = typical_data_frame_bytes();
    const auto max = max_data_frame_bytes();
    EXPECT_EQ(std::stod(row[1]), rate * static_cast<double>(typ * kBitsPerByte8N1)) << row[0];
    EXPECT_EQ(std::stod(row[2]), rate * static_cast<double>(max * kBitsPerByte8N1)) << row[0];
    auto baud = [](const std::string& cell) {
      return cell == "none" ? 0u : static_cast<uint32_t>(std::stoul(cell));
    };
    EXPECT_EQ(baud(row[3]), lowest_standard_baud(rate, max)) << row[0];
    EXPECT_EQ(baud(row[4]), lowest_standard_baud(rate, typ)) << row[0];
  }
  EXPECT_EQ(rates, (std::vector<double>{100, 500, 1000, 2000, 5000, 10000}));
}

TEST(ProtocolDoc, StatesTheCheckValueAndWatchdog) {
  const std::string doc = read_doc();
  EXPECT_NE(doc.find("CRC-16/CCITT-FALSE"), std::string::npos);
  EXPECT_NE(doc.find("= **0x29B1**"), std::string::npos);
  EXPECT_EQ(crc16("123456789"), 0x29B1);
  EXPECT_NE(doc.find("the body `C,1,IDENT` has CRC 0x00A1"), std::string::npos);
  EXPECT_EQ(crc16("C,1,IDENT"), 0x00A1);
  EXPECT_NE(doc.find("**1.0 s**"), std::string::npos);
  EXPECT_EQ(kWatchdogTimeoutMs, 1000u);
}

}  // namespace
}  // namespace hydrocast::daq

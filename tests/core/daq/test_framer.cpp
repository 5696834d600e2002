// SPDX-License-Identifier: GPL-3.0-or-later
#include "daq/framer.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "frame_gen.hpp"

namespace hydrocast::daq {
namespace {

using test::FrameGen;

std::vector<Frame> feed_in_chunks(LineFramer& fr, const std::string& bytes, std::mt19937* rng,
                                  std::size_t fixed) {
  std::vector<Frame> out;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    std::size_t n = rng ? 1 + (*rng)() % 97 : fixed;
    n = std::min(n, bytes.size() - pos);
    fr.feed(bytes.data() + pos, n);
    pos += n;
    while (auto f = fr.next()) out.push_back(std::move(*f));
  }
  return out;
}

struct Stream {
  std::string bytes;
  std::vector<Frame> frames;
};

/// `count` frames of every kind, separated by random garbage when `garbage`.
Stream make_stream(uint32_t seed, int count, bool garbage) {
  FrameGen gen(seed);
  Stream s;
  for (int i = 0; i < count; ++i) {
    if (garbage && gen.pick(2) == 0) {
      std::string junk(gen.pick(40), '\0');
      for (char& c : junk) c = static_cast<char>(gen.rng()() & 0xFF);
      s.bytes += junk;
    }
    Frame f = gen.any();
    s.bytes += encode(f);
    s.frames.push_back(std::move(f));
  }
  return s;
}

TEST(LineFramer, SameFramesForEverySplit) {
  const Stream s = make_stream(11, 400, true);
  LineFramer whole;
  const std::vector<Frame> ref = feed_in_chunks(whole, s.bytes, nullptr, s.bytes.size());
  ASSERT_EQ(ref, s.frames);
  {
    LineFramer fr;
    EXPECT_EQ(feed_in_chunks(fr, s.bytes, nullptr, 1), ref);
    EXPECT_EQ(fr.stats(), whole.stats());
  }
  for (uint32_t seed = 0; seed < 20; ++seed) {
    std::mt19937 rng(seed);
    LineFramer fr;
    EXPECT_EQ(feed_in_chunks(fr, s.bytes, &rng, 0), ref) << "seed " << seed;
    EXPECT_EQ(fr.stats(), whole.stats());
  }
}

TEST(LineFramer, EverySplitPointOfTwoFrames) {
  const std::string a = encode(DataFrame{1, 2, 3, {4, 5, 6, 7, 8}});
  const std::string b = encode(SetRelief25{9, 10500});
  const std::string bytes = "xx" + a + b;
  for (std::size_t cut = 0; cut <= bytes.size(); ++cut) {
    for (std::size_t cut2 = cut; cut2 <= bytes.size(); cut2 += 7) {
      LineFramer fr;
      std::vector<Frame> got;
      for (auto [from, to] : {std::pair{std::size_t{0}, cut}, {cut, cut2}, {cut2, bytes.size()}}) {
        fr.feed(bytes.data() + from, to - from);
        while (auto f = fr.next()) got.push_back(*f);
      }
      ASSERT_EQ(got.size(), 2u) << cut << " " << cut2;
      EXPECT_EQ(got[0], decode_line(a).value());
      EXPECT_EQ(got[1], decode_line(b).value());
    }
  }
}

TEST(LineFramer, RecoversEveryFrameAfterRandomGarbage) {
  for (uint32_t seed = 100; seed < 110; ++seed) {
    const Stream s = make_stream(seed, 300, true);
    LineFramer fr;
    fr.feed(s.bytes);
    std::vector<Frame> got;
    fr.drain([&](const Frame& f) { got.push_back(f); });
    ASSERT_EQ(got, s.frames) << "seed " << seed;
    EXPECT_EQ(fr.stats().frames_ok, s.frames.size());
    EXPECT_GT(fr.stats().resyncs, 0u);
    EXPECT_GT(fr.stats().bytes_discarded, 0u);
    EXPECT_EQ(fr.pending(), 0u);
  }
}

TEST(LineFramer, GarbageWithoutStartIsDiscardedAndCounted) {
  LineFramer fr;
  const std::string frame = encode(Heartbeat{1});
  fr.feed("garbage!" + frame);
  ASSERT_TRUE(fr.next());
  EXPECT_EQ(fr.stats().bytes_discarded, 8u);
  EXPECT_EQ(fr.stats().resyncs, 1u);
  EXPECT_EQ(fr.stats().malformed, 0u);
}

TEST(LineFramer, TruncatedFrameIsAbandonedAtTheNextStart) {
  const std::string a = encode(Heartbeat{1});
  const std::string b = encode(Heartbeat{2});
  LineFramer fr;
  fr.feed(a.substr(0, 6) + b);
  const auto f = fr.next();
  ASSERT_TRUE(f);
  EXPECT_EQ(std::get<Heartbeat>(*f).id, 2u);
  EXPECT_FALSE(fr.next());
  EXPECT_EQ(fr.stats().malformed, 1u);
  EXPECT_EQ(fr.stats().resyncs, 1u);
  EXPECT_EQ(fr.stats().bytes_discarded, 6u);
}

/// '$' followed by `n` copies of `fill`.
std::string start_and(std::size_t n, char fill) {
  std::string s(n + 1, fill);
  s[0] = kStartChar;
  return s;
}

TEST(LineFramer, OverLongLinesAreDroppedUpToTheNextStart) {
  LineFramer fr;
  // 254 bytes from '$' is the longest line handed out; 255 is over-long.
  fr.feed(start_and(kMaxFrameBytes - 1, 'A') + "\n");
  const auto longest = fr.next_line();
  ASSERT_TRUE(longest);
  EXPECT_EQ(longest->size(), kMaxFrameBytes);
  fr.feed(start_and(kMaxFrameBytes, 'A') + "\n");
  EXPECT_FALSE(fr.next_line());
  EXPECT_EQ(fr.stats().overlong, 1u);
  // An over-long line running straight into a frame: the frame survives.
  const std::string good = encode(Identify{77});
  fr.feed(start_and(1000, 'B') + good + start_and(600, 'C') + "\r\n" + good);
  std::vector<Frame> got;
  while (auto f = fr.next()) got.push_back(*f);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(std::get<Identify>(got[1]).id, 77u);
  EXPECT_EQ(fr.stats().overlong, 3u);
  EXPECT_EQ(fr.stats().malformed, 0u);  // next_line() hands lines out undecoded
}

TEST(LineFramer, NulBytesInsideAndBetweenFrames) {
  const std::string a = encode(DataFrame{1, 1, 1, {1, 2, 3, 4, 5}});
  const std::string b = encode(DataFrame{1, 2, 2, {1, 2, 3, 4, 5}});
  std::string bytes = std::string(3, '\0') + a.substr(0, 10) + '\0' + a.substr(10) + std::string(2, '\0') + b;
  LineFramer fr;
  fr.feed(bytes);
  std::vector<Frame> got;
  while (auto f = fr.next()) got.push_back(*f);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(std::get<DataFrame>(got[0]).seq, 2u);
  EXPECT_EQ(fr.stats().malformed, 1u);
}

TEST(LineFramer, LineEndVariants) {
  const std::string a = encode(Heartbeat{1});
  const std::string body = a.substr(0, a.size() - 1);
  LineFramer fr;
  fr.feed(body + "\n" + body + "\r\n" + body + "\r" + body + "\n\r" + "\r\n\r\n" + body + "\n");
  int n = 0;
  while (fr.next()) ++n;
  EXPECT_EQ(n, 5);
  EXPECT_EQ(fr.stats().frames_ok, 5u);
  EXPECT_EQ(fr.stats().bytes_discarded, 0u);
  EXPECT_EQ(fr.stats().malformed + fr.stats().bad_checksum + fr.stats().resyncs, 0u);
}

TEST(LineFramer, CountsBadChecksumAndMalformedLines) {
  std::string bad_crc = encode(Heartbeat{1});
  bad_crc[bad_crc.size() - 2] = bad_crc[bad_crc.size() - 2] == '0' ? '1' : '0';
  LineFramer fr;
  fr.feed(bad_crc + test::with_crc("C,1,JUMP") + "$no checksum\n" + encode(Heartbeat{2}));
  const auto f = fr.next();
  ASSERT_TRUE(f);
  EXPECT_EQ(std::get<Heartbeat>(*f).id, 2u);
  EXPECT_EQ(fr.stats().bad_checksum, 1u);
  EXPECT_EQ(fr.stats().malformed, 2u);
  EXPECT_EQ(fr.stats().lines, 4u);
}

TEST(LineFramer, EverySingleBitFlipOfAFrameIsCaught) {
  const std::string a = encode(DataFrame{2, 4000000000u, 123456789, {66000, 1800, 4100, 4000, 123456}});
  const std::string b = encode(Heartbeat{3});
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      std::string bad = a;
      bad[i] = static_cast<char>(bad[i] ^ (1 << bit));
      LineFramer fr;
      fr.feed(bad + b);
      std::vector<Frame> got;
      while (auto f = fr.next()) got.push_back(*f);
      ASSERT_EQ(got.size(), 1u) << "byte " << i << " bit " << bit;
      EXPECT_EQ(got[0], Frame{Heartbeat{3}});
    }
  }
}

TEST(LineFramer, ClearDropsThePartialLine) {
  const std::string a = encode(Heartbeat{1});
  LineFramer fr;
  fr.feed(a.substr(0, 5));
  EXPECT_FALSE(fr.next());
  EXPECT_EQ(fr.pending(), 5u);
  fr.clear();
  EXPECT_EQ(fr.pending(), 0u);
  fr.feed(a.substr(5));  // the rest alone is garbage
  fr.feed(a);
  ASSERT_TRUE(fr.next());
  EXPECT_FALSE(fr.next());
}

TEST(LineFramer, PartialPullsAcrossManyFeeds) {
  const Stream s = make_stream(3, 3000, false);
  LineFramer fr;
  std::vector<Frame> got;
  std::size_t pos = 0;
  std::mt19937 rng(4);
  while (pos < s.bytes.size()) {
    const std::size_t n = std::min<std::size_t>(rng() % 5000, s.bytes.size() - pos);
    fr.feed(s.bytes.data() + pos, n);
    pos += n;
    for (int k = 0; k < 20; ++k) {  // pull only some of what is queued
      auto f = fr.next();
      if (!f) break;
      got.push_back(std::move(*f));
    }
  }
  while (auto f = fr.next()) got.push_back(std::move(*f));
  EXPECT_EQ(got, s.frames);
}

}  // namespace
}  // namespace hydrocast::daq

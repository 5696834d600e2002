// SPDX-License-Identifier: GPL-3.0-or-later
#include "daq/sequence.hpp"

#include <gtest/gtest.h>

namespace hydrocast::daq {
namespace {

SeqObservation obs(SeqStatus s, uint64_t missing = 0, bool wrapped = false) { return {s, missing, wrapped}; }

TEST(Sequence, InOrderAndGaps) {
  SequenceTracker t;
  EXPECT_EQ(t.observe(1, 10), obs(SeqStatus::first));
  EXPECT_EQ(t.observe(1, 11), obs(SeqStatus::in_order));
  EXPECT_EQ(t.observe(1, 15), obs(SeqStatus::gap, 3));
  EXPECT_EQ(t.observe(1, 16), obs(SeqStatus::in_order));
  EXPECT_EQ(t.observe(1, 1016), obs(SeqStatus::gap, 999));
  EXPECT_EQ(t.stats().missing, 1002u);
  EXPECT_EQ(t.stats().gaps, 2u);
  EXPECT_EQ(t.stats().frames, 5u);
}

TEST(Sequence, DuplicatesAndStaleFramesDoNotMoveTheTracker) {
  SequenceTracker t;
  t.observe(2, 100);
  EXPECT_EQ(t.observe(2, 100), obs(SeqStatus::duplicate));
  EXPECT_EQ(t.observe(2, 98), obs(SeqStatus::backwards));
  EXPECT_EQ(t.last_seq(), 100u);
  EXPECT_EQ(t.observe(2, 101), obs(SeqStatus::in_order));
  EXPECT_EQ(t.stats().duplicates, 1u);
  EXPECT_EQ(t.stats().backwards, 1u);
  EXPECT_EQ(t.stats().missing, 0u);
}

TEST(Sequence, WrapAtTwoToThe32) {
  SequenceTracker t;
  t.observe(1, 0xFFFFFFFEu);
  EXPECT_EQ(t.observe(1, 0xFFFFFFFFu), obs(SeqStatus::in_order));
  EXPECT_EQ(t.observe(1, 0), obs(SeqStatus::in_order, 0, true));
  EXPECT_EQ(t.observe(1, 1), obs(SeqStatus::in_order));
  t.observe(1, 0xFFFFFFFDu);  // far behind 1 in modulo order: stale
  EXPECT_EQ(t.stats().backwards, 1u);
  SequenceTracker u;
  u.observe(1, 0xFFFFFFFEu);
  EXPECT_EQ(u.observe(1, 2), obs(SeqStatus::gap, 3, true));  // FFFFFFFF, 0, 1 lost
  EXPECT_EQ(u.stats().wraps, 1u);
  EXPECT_EQ(t.stats().wraps, 1u);
}

TEST(Sequence, EpochChangeIsAResetNotAGap) {
  SequenceTracker t;
  t.observe(4, 5000);
  EXPECT_EQ(t.observe(5, 0), obs(SeqStatus::new_epoch));
  EXPECT_EQ(t.observe(5, 1), obs(SeqStatus::in_order));
  EXPECT_EQ(t.observe(6, 3), obs(SeqStatus::new_epoch, 3));  // seq 0..2 of epoch 6 lost
  EXPECT_EQ(t.observe(5, 2), obs(SeqStatus::new_epoch, 2));  // any other epoch is a change
  EXPECT_EQ(t.stats().epoch_changes, 3u);
  EXPECT_EQ(t.stats().missing, 5u);
  EXPECT_EQ(t.last_epoch(), 5u);
}

TEST(Sequence, RestartForgetsTheLastFrame) {
  SequenceTracker t;
  t.observe(1, 1);
  t.restart();
  EXPECT_EQ(t.observe(1, 50), obs(SeqStatus::first));
  EXPECT_EQ(t.stats().missing, 0u);
}

}  // namespace
}  // namespace hydrocast::daq

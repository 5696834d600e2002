// SPDX-License-Identifier: GPL-3.0-or-later
// The real-time predictor allocates nothing after construction: every global
// allocation of this test binary is counted.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "predict/realtime.hpp"
#include "test_models.hpp"

// GCC pairs the inlined malloc/free of the replacements below with the
// new/delete expressions of the library and warns; the pairing is correct.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace hydrocast::predict {
namespace {

TEST(RealtimeAlloc, NoAllocationIn10000Predictions) {
  const Model m = testing::random_model(3, true, true);
  // The trained default model's shapes, which the fast mode runs as a fused
  // chain (RealtimePredictor::Fused).
  Model chain = m;
  std::mt19937_64 rng(9);
  for (auto& c : chain.ensemble.members)
    c = testing::random_cascade(rng, m.horizon, m.window, {4}, {4, 4}, {8});
  std::vector<Features> in(10000);
  for (auto& f : in) f = testing::random_features(rng);
  const Model* const models[] = {&m, &chain};
  for (const Model* model : models) {
    for (ExpMode mode : {ExpMode::Exact, ExpMode::Fast}) {
      const RealtimePredictor rt(*model, mode);
      if (model == &chain && mode == ExpMode::Fast && simd_available()) {
        EXPECT_EQ(rt.fused_cascade_count(), 3);
      }
      FeatureStream stream(m.window, m.sample_period);
      double sum = 0;
      Features g;
      const long before = g_allocations.load();
      for (const Features& f : in) {
        sum += rt.predict(f).x1;
        if (stream.push(f.pn, f.pr, f.qs, f.temp, f.x, g)) sum += rt.predict(g).x1;
      }
      const long during = g_allocations.load() - before;
      std::printf("allocations during 10000 predictions (%s, %s): %ld\n",
                  model == &m ? "paper shapes" : "chain shapes", mode == ExpMode::Exact ? "exact" : "fast",
                  during);
      EXPECT_EQ(during, 0);
      EXPECT_TRUE(std::isfinite(sum));
    }
  }
  // The counter sees allocations (the test can fail).
  const long before = g_allocations.load();
  { const RealtimePredictor again(m); }
  EXPECT_GT(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace hydrocast::predict

// SPDX-License-Identifier: GPL-3.0-or-later
// A controller built with other -march flags than the predictor library
// (march_controller.cpp, e.g. -march=x86-64-v3 against the library's x86-64
// baseline) copies, saves, loads and runs a Model through the public API and
// gets the library's outputs bit for bit, without crashing. Before Eigen's
// alignment was fixed for every build (EIGEN_MAX_ALIGN_BYTES, CMakeLists.txt)
// the copies made there were freed by the library with the other allocator
// and this test aborted.
#include <gtest/gtest.h>

#include <unistd.h>
#include <bit>
#include <cstdio>
#include <filesystem>
#include <string>

#include "march_controller.hpp"
#include "test_models.hpp"

namespace hydrocast::predict {
namespace {

std::vector<double> library_outputs(const Model& m, const std::vector<Features>& readings) {
  std::vector<double> out;
  for (ExpMode mode : {ExpMode::Exact, ExpMode::Fast}) {
    for (int twice = 0; twice < 2; ++twice) {
      const RealtimePredictor rt(m, mode);
      for (const Features& f : readings) {
        const Prediction p = rt.predict(f);
        out.push_back(p.x1);
        out.push_back(p.qs);
        for (double s : p.state) out.push_back(s);
      }
    }
  }
  return out;
}

TEST(March, ControllerWithOtherFlagsCopiesLoadsAndRunsAModel) {
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma"))
    GTEST_SKIP() << "this CPU cannot run code built with " << march::controller_flags();
#endif
  std::printf("controller built with: %s\n", march::controller_flags());
  std::mt19937_64 rng(12);
  std::vector<Features> readings(200);
  for (Features& f : readings) f = testing::random_features(rng);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("hc_march_" + std::to_string(::getpid()) + ".json"))
          .string();
  for (std::uint64_t seed : {1, 2}) {
    const Model m = testing::random_model(seed, seed == 1, true);
    const std::vector<double> want = library_outputs(m, readings);
    const std::vector<double> got = march::controller_outputs(m, readings, path);
    ASSERT_EQ(got.size(), want.size());
    long differ = 0;
    for (std::size_t i = 0; i < got.size(); ++i)
      differ += std::bit_cast<std::uint64_t>(got[i]) != std::bit_cast<std::uint64_t>(want[i]);
    EXPECT_EQ(differ, 0) << "seed " << seed;
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hydrocast::predict

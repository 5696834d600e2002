// SPDX-License-Identifier: GPL-3.0-or-later
// The distributed node search under mpirun (-n 2, -n 4 --oversubscribe):
// every process runs its share of the (candidate, fold) tasks, the results
// are combined by MPI_Allreduce, and the CV errors and picks equal those of
// a single process searching alone on the same data and seed. Exit status 0
// only if every rank agrees.
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "eval/dataset.hpp"
#include "eval/mpi_search.hpp"
#include "eval/search.hpp"
#include "nn/random.hpp"
#include "rig/rig_config.hpp"

using namespace hydrocast;
using namespace hydrocast::eval;

namespace {
std::vector<Stroke> strokes(int n) {
  const rig::RigConfig rig = rig::default_rig();
  const double s0 = rig.piston_area();
  nn::Rng rng(11);
  std::vector<Stroke> out;
  for (int k = 0; k < n; ++k) {
    Stroke s;
    s.id = k + 1;
    s.status = StrokeStatus::complete;
    const double q = 3e-5 + 7e-5 * ((k * 7) % 11) / 10.0, load = 1.5e6 + 8.5e6 * ((k * 5) % 13) / 12.0;
    double x = 0.006;
    for (int i = 0; i < 120; ++i) {
      Sample p;
      p.t = 0.01 * i;
      x += q / s0 * 0.01;
      p.truth = {load + 2e4 * std::sin(i / 7.0), 2e5 + 1e4 * std::cos(i / 5.0), q, 24.0 + 0.01 * i, x};
      p.measured = p.truth;
      p.measured.pn += nn::uniform(rng, -5e3, 5e3);
      p.measured.pr += nn::uniform(rng, -5e3, 5e3);
      p.measured.qs += nn::uniform(rng, -2e-7, 2e-7);
      p.measured.temp += nn::uniform(rng, -0.01, 0.01);
      p.measured.x += nn::uniform(rng, -3e-6, 3e-6);
      s.samples.push_back(p);
    }
    out.push_back(s);
  }
  return out;
}
}  // namespace

int main() {
  int bad = 0;
  mpi::Session session;
  {
    const CampaignData d = make_campaign(strokes(12), rig::default_rig());
    std::vector<int> all;
    for (int i = 0; i < 12; ++i) all.push_back(i);
    const RowSettings rs;
    const auto rows = build_rows(d, all, rs);
    SearchSettings ss;
    ss.folds = 3;
    ss.threads = 1;
    ss.trainer.trainer = "lm";
    ss.trainer.lm.epochs = 8;
    const std::vector<std::vector<int>> cand = {{2}, {3}, {2, 2}, {3, 2}, {4}};
    const StageData s2 = stage2_data(rows, rs);
    const StageSearch alone = node_search("stage2", s2, rows, all, cand, -1, ss);
    ss.rank = session.rank();
    ss.ranks = session.size();
    ss.combine = mpi::allreduce_sum;
    const StageSearch dist = node_search("stage2", s2, rows, all, cand, -1, ss);
    for (std::size_t i = 0; i < cand.size(); ++i)
      if (dist.points[i].fold_rmse != alone.points[i].fold_rmse ||
          dist.points[i].score != alone.points[i].score)
        ++bad;
    if (dist.pick_paper != alone.pick_paper || dist.pick_fewest != alone.pick_fewest) ++bad;
    int all_bad = 0;
    MPI_Allreduce(&bad, &all_bad, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    if (session.rank() == 0)
      std::printf("%d ranks: picks paper %d fewest %d (alone %d, %d); %d mismatches\n", session.size(),
                  dist.pick_paper, dist.pick_fewest, alone.pick_paper, alone.pick_fewest, all_bad);
    bad = all_bad;
  }
  return bad == 0 ? 0 : 1;
}

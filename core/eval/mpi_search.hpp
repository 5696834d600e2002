// SPDX-License-Identifier: GPL-3.0-or-later
// MPI glue of the distributed node search (docs/training.md "MPI"): built
// only with HC_WITH_MPI and an MPI implementation (HC_HAVE_MPI defined).
#pragma once

#include <vector>

namespace hydrocast::eval::mpi {

/// MPI_Init on construction (unless already initialised), MPI_Finalize on
/// destruction if this object initialised it.
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  bool owner_ = false;
  int rank_ = 0, size_ = 1;
};

/// Elementwise sum of v over all processes of MPI_COMM_WORLD (MPI_Allreduce).
void allreduce_sum(std::vector<double>& v);

}  // namespace hydrocast::eval::mpi

// SPDX-License-Identifier: GPL-3.0-or-later
#include "eval/mpi_search.hpp"

#include <mpi.h>

#include "eval/dataset.hpp"

namespace hydrocast::eval::mpi {

Session::Session() {
  int init = 0;
  MPI_Initialized(&init);
  if (!init) {
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
      throw EvalError("MPI_Init_thread failed");
    owner_ = true;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() {
  if (owner_) MPI_Finalize();
}

void allreduce_sum(std::vector<double>& v) {
  if (MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM,
                    MPI_COMM_WORLD) != MPI_SUCCESS)
    throw EvalError("MPI_Allreduce failed");
}

}  // namespace hydrocast::eval::mpi

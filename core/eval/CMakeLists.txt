# core/eval: stage datasets, stroke splits, node search, baselines, metrics, training and evaluation.
hc_core_library(hc_eval
  SOURCES dataset.cpp split.cpp metrics.cpp baselines.cpp search.cpp summary.cpp train.cpp pipeline.cpp
  DEPS hc_predict hc_nn hc_data hc_rig hc_physics hc_numeric Threads::Threads)
target_sources(hc_eval PRIVATE positioning.cpp stop_model.cpp)
# Distributed node search under MPI (OpenMPI from Debian), optional.
if(HC_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    target_sources(hc_eval PRIVATE mpi_search.cpp)
    target_link_libraries(hc_eval PUBLIC MPI::MPI_CXX)
    target_compile_definitions(hc_eval PUBLIC HC_HAVE_MPI=1)
  else()
    message(STATUS "HC_WITH_MPI: no MPI found, the MPI node-search driver is not built")
  endif()
endif()

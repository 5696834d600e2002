hc_gtest(test_eval LABELS core
  SOURCES test_eval.cpp
  DEPS hc_eval)
hc_gtest(test_positioning LABELS core SOURCES test_positioning.cpp DEPS hc_eval)
hc_gtest(test_stop_model LABELS core SOURCES test_stop_model.cpp DEPS hc_eval)
# The distributed node search under mpirun (HC_WITH_MPI with OpenMPI).
if(HC_WITH_MPI AND NOT HC_FUZZ)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(HC_WITH_MPI AND TARGET MPI::MPI_CXX AND MPIEXEC_EXECUTABLE AND NOT HC_FUZZ)
  add_executable(test_search_mpi test_search_mpi.cpp)
  target_link_libraries(test_search_mpi PRIVATE hc_eval)
  hc_target_defaults(test_search_mpi)
  add_test(NAME search_mpi_2 COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root -n 2 $<TARGET_FILE:test_search_mpi>)
  add_test(NAME search_mpi_4
    COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root -n 4 --oversubscribe $<TARGET_FILE:test_search_mpi>)
  set_tests_properties(search_mpi_2 search_mpi_4 PROPERTIES LABELS core TIMEOUT 300)
endif()

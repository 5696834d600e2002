hc_core_library(hc_rig SOURCES rig_config.cpp rig_model.cpp simulator.cpp stiff_solver.cpp sensors.cpp
  simulated_rig.cpp protocol.cpp campaign_runner.cpp disturbance.cpp setpoints.cpp
  DEPS hc_physics hc_data Boost::boost nlohmann_json::nlohmann_json Threads::Threads)
# Boost 1.74 uBLAS (inside Odeint's Rosenbrock stepper) does not compile as C++20.
set_source_files_properties(stiff_solver.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")

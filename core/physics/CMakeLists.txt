hc_core_library(hc_physics SOURCES oil.cpp flow_balance.cpp orifice.cpp friction.cpp)

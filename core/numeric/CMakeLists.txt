#core / numeric : the least - squares fits every module shares(one NaN policy).
hc_core_library(hc_numeric SOURCES least_squares.cpp DEPS Eigen3::Eigen)

# Shared build settings and helpers for HydroCast targets.

# hc_target_defaults(<target>): warnings as errors, sanitizers when asked.
function(hc_target_defaults tgt)
  target_compile_options(${tgt} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # g++ 12 reports -Wrestrict falsely on std::string concatenation at -O3
    # (GCC bug 105329); the warning stays on for every other compiler.
    target_compile_options(${tgt} PRIVATE -Wno-restrict)
  endif()
  if(HC_SANITIZE)
    target_compile_options(${tgt} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(${tgt} PRIVATE -fsanitize=address,undefined)
  endif()
  if(HC_FUZZ)
    target_compile_options(${tgt} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  endif()
endfunction()

# hc_core_library(<name> SOURCES ... [DEPS ...]): a core/ module library.
function(hc_core_library name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${A_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/core)
  target_link_libraries(${name} PUBLIC ${A_DEPS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  hc_target_defaults(${name})
endfunction()

# hc_gtest(<name> LABELS ... SOURCES ... DEPS ...): a GoogleTest executable
# registered with ctest under the given labels (core, io, ...).
function(hc_gtest name)
  cmake_parse_arguments(A "" "TIMEOUT" "LABELS;SOURCES;DEPS" ${ARGN})
  if(HC_FUZZ)
    return()
  endif()
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_DEPS} GTest::gtest GTest::gtest_main Threads::Threads)
  target_compile_definitions(${name} PRIVATE HC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  hc_target_defaults(${name})
  add_test(NAME ${name} COMMAND ${name} --gtest_color=no)
  if(NOT A_TIMEOUT)
    set(A_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${A_LABELS}" TIMEOUT ${A_TIMEOUT}
    ENVIRONMENT "HC_SOURCE_DIR=${PROJECT_SOURCE_DIR};HC_BIN_DIR=${CMAKE_BINARY_DIR}/bin")
endfunction()

# hc_fuzz_target(<name> SOURCE <file> CORPUS <dir> LABEL <label> DEPS ...):
# with HC_FUZZ a libFuzzer binary (ctest label "fuzz", runs FUZZ_SECONDS);
# otherwise a replay driver that feeds every corpus file to the same entry
# point as an ordinary test under LABEL.
set(HC_FUZZ_SECONDS 600 CACHE STRING "Seconds each fuzz target runs under the fuzz label")
function(hc_fuzz_target name)
  cmake_parse_arguments(A "" "SOURCE;CORPUS;LABEL" "DEPS" ${ARGN})
  if(HC_FUZZ)
    add_executable(${name} ${A_SOURCE})
    target_link_libraries(${name} PRIVATE ${A_DEPS})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E env
      ${CMAKE_BINARY_DIR}/bin/${name} -max_total_time=${HC_FUZZ_SECONDS} -timeout=10
      -max_len=8192 ${A_CORPUS})
    set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 7200)
  else()
    add_executable(${name}_replay ${A_SOURCE} ${PROJECT_SOURCE_DIR}/tests/support/fuzz_replay_main.cpp)
    target_link_libraries(${name}_replay PRIVATE ${A_DEPS})
    hc_target_defaults(${name}_replay)
    add_test(NAME ${name}_replay COMMAND ${name}_replay ${A_CORPUS})
    set_tests_properties(${name}_replay PROPERTIES LABELS "${A_LABEL}" TIMEOUT 300)
  endif()
endfunction()

# hc_benchmark(<name> SOURCES ... DEPS ... [INCLUDES ...] [FANN]): a Google
# Benchmark executable under the ctest label "bench". FANN: also compiled and
# linked against libdoublefann (the comparison library of the benchmarks);
# without it the benchmark is not built, with a warning.
function(hc_benchmark name)
  cmake_parse_arguments(A "FANN" "" "SOURCES;DEPS;INCLUDES" ${ARGN})
  find_package(benchmark REQUIRED)
  if(A_FANN)
    find_library(FANN_DOUBLE_LIB doublefann)
    find_path(FANN_INCLUDE_DIR doublefann.h)
    if(NOT FANN_DOUBLE_LIB OR NOT FANN_INCLUDE_DIR)
      message(WARNING "libdoublefann (libfann-dev) not found: ${name} is not built")
      return()
    endif()
  endif()
  add_executable(${name} ${A_SOURCES})
  if(A_INCLUDES)
    target_include_directories(${name} PRIVATE ${A_INCLUDES})
  endif()
  target_link_libraries(${name} PRIVATE ${A_DEPS} benchmark::benchmark)
  if(A_FANN)
    target_include_directories(${name} SYSTEM PRIVATE ${FANN_INCLUDE_DIR})
    target_link_libraries(${name} PRIVATE ${FANN_DOUBLE_LIB} m)
  endif()
  hc_target_defaults(${name})
  add_test(NAME ${name} COMMAND ${name} --benchmark_min_time=0.2)
  set_tests_properties(${name} PROPERTIES LABELS bench TIMEOUT 600)
endfunction()

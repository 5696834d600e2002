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
    # UBSan without its pointer-overflow check: g++ instruments every pointer increment, which made the
    # Eigen-heavy libraries compile 1.25-1.3 x slower; a pointer that overflows and is then used is still an
    # access out of bounds, which ASan reports.
    target_compile_options(${tgt} PRIVATE -fsanitize=address,undefined -fno-sanitize=pointer-overflow
      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(${tgt} PRIVATE -fsanitize=address,undefined)
  endif()
  if(HC_FUZZ)
    target_compile_options(${tgt} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  endif()
endfunction()

# hc_unity(<target>...): compile the target's sources in batches of eight
# (one translation unit per batch), so the headers every file of a library
# includes (Eigen, nlohmann-json, Qt) are parsed, and their templates
# instantiated, once per batch instead of once per file. HC_UNITY=OFF builds
# file by file. In a batch the files are included into one source, so GCC's
# -Wsubobject-linkage (a header's class using a type of an anonymous
# namespace) fires on each .cpp's own private types: it is off for these
# targets only, where every such type is a .cpp's private one.
option(HC_UNITY "Unity (batched) builds of the libraries and programs" ON)
function(hc_unity)
  if(NOT HC_UNITY)
    return()
  endif()
  foreach(tgt ${ARGN})
    set_target_properties(${tgt} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${tgt} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Wno-subobject-linkage>)
    endif()
  endforeach()
endfunction()

# hc_test_defaults(<target>): a test program's own code is compiled at -O1 in
# the release build: the libraries it tests keep their -O3, and the test
# bodies (GoogleTest's and QtTest's macros, expanded thousands of times) took
# a third of the test programs' compile time for optimisations that do not
# change what they compute (no -ffast-math: IEEE results are the same at every
# level). Benchmarks are not tests: they keep the release flags.
# g++ 12 at -O1 reports -Warray-bounds and -Wstringop-overflow falsely inside
# std::string's copy (char_traits::copy) when a test builds a path string
# from the source tree's path, depending on that path's length; both are off for the
# tests' own code with g++ < 13 (the libraries keep them).
# In the sanitizer tree the tests' own code is compiled at -O0 (0.6 x the
# compile time of its -O1): ASan and UBSan instrument it at any level, and the
# libraries under test keep the tree's -O1.
function(hc_test_defaults tgt)
  target_compile_options(${tgt} PRIVATE $<$<CONFIG:Release>:-O1>)
  if(HC_SANITIZE)
    target_compile_options(${tgt} PRIVATE -O0)
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${tgt} PRIVATE $<$<CONFIG:Release>:-Wno-array-bounds -Wno-stringop-overflow>)
  endif()
endfunction()

# hc_app_code(<target>...): the GUI, the report and the programs' own code at
# -O2 in the release build (Debian's own level; 0.85 x the compile time of
# -O3): their work is laying out, parsing and calling core/, whose libraries
# keep -O3 for the numerics. No -ffast-math at either level, so IEEE results
# do not change.
function(hc_app_code)
  foreach(tgt ${ARGN})
    target_compile_options(${tgt} PRIVATE $<$<CONFIG:Release>:-O2>)
  endforeach()
endfunction()

# hc_core_library(<name> SOURCES ... [DEPS ...]): a core/ module library.
function(hc_core_library name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${A_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/core)
  target_link_libraries(${name} PUBLIC ${A_DEPS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  hc_target_defaults(${name})
  hc_unity(${name})
endfunction()

# Precompiled headers shared by the test programs. Most tests are one source
# file that spends a third (GoogleTest, Eigen, nlohmann-json) to four fifths
# (QtTest, Qt Widgets) of its compile time in the same headers; each family
# parses them once into a holder's precompiled header and every test of the
# family reuses it (REUSE_FROM). A precompiled header is only valid for
# sources compiled with its flags and definitions, so each holder links what
# its tests link, and CMake's -Winvalid-pch (an error here) reports a test
# whose flags differ. HC_PCH=OFF compiles every test from its headers.
option(HC_PCH "Precompiled headers shared by the test programs" ON)
# hc_pch_holder(<name> HEADERS ... DEPS ...): the holder of one family's header.
function(hc_pch_holder name)
  cmake_parse_arguments(A "" "" "HEADERS;DEPS" ${ARGN})
  if(NOT HC_PCH OR TARGET ${name})
    return()
  endif()
  set(src ${CMAKE_BINARY_DIR}/pch/${name}.cpp)
  if(NOT EXISTS ${src})
    file(WRITE ${src} "// The holder of the ${name} precompiled header (generated).\n")
  endif()
  add_library(${name} OBJECT ${src})
  set_target_properties(${name} PROPERTIES AUTOMOC OFF)
  target_link_libraries(${name} PRIVATE ${A_DEPS})
  hc_target_defaults(${name})
  hc_test_defaults(${name})
  target_precompile_headers(${name} PRIVATE ${A_HEADERS})
endfunction()
# hc_use_pch(<target> <holder>): the target's sources include the holder's precompiled header first
# (a source with other -march or -O flags sets SKIP_PRECOMPILE_HEADERS).
function(hc_use_pch tgt holder)
  if(HC_PCH AND TARGET ${holder})
    target_precompile_headers(${tgt} REUSE_FROM ${holder})
  endif()
endfunction()
set(HC_PCH_STD_HEADERS <algorithm> <array> <cmath> <cstdint> <cstdio> <cstdlib> <filesystem> <fstream> <functional>
  <map> <memory> <optional> <random> <set> <sstream> <stdexcept> <string> <string_view> <vector>)

# hc_labels_built(): in hc_gtest and hc_qtest, sets hc_build_it to FALSE when
# A_LABELS name a kind of run this build leaves out (bench without HC_BENCH,
# soak without HC_SOAK; scripts/test.sh builds them only with --all).
macro(hc_labels_built)
  set(hc_build_it TRUE)
  if(("bench" IN_LIST A_LABELS AND NOT HC_BENCH) OR ("soak" IN_LIST A_LABELS AND NOT HC_SOAK))
    set(hc_build_it FALSE)
  endif()
endmacro()

# hc_gtest(<name> LABELS ... SOURCES ... DEPS ...): a GoogleTest executable
# registered with ctest under the given labels (core, io, ...).
# No absolute path is compiled into a test: a test finds the source tree from
# HC_SOURCE_DIR in its environment (tests/support/source_dir.hpp), so its
# object files are the same in every clone and ccache reuses them.
function(hc_gtest name)
  cmake_parse_arguments(A "" "TIMEOUT" "LABELS;SOURCES;DEPS" ${ARGN})
  hc_labels_built()
  if(HC_FUZZ OR NOT hc_build_it)
    return()
  endif()
  add_executable(${name} ${A_SOURCES})
  # no GoogleTest test declares a QObject: no moc scan, no empty mocs_compilation.cpp to compile
  set_target_properties(${name} PROPERTIES AUTOMOC OFF)
  # a test of several files is one unity source: the shared header is loaded (1.5-2 s) and
  # GoogleTest's templates instantiated once for the program instead of once per file
  list(LENGTH A_SOURCES n_sources)
  if(n_sources GREATER 1)
    hc_unity(${name})
  endif()
  target_link_libraries(${name} PRIVATE ${A_DEPS} GTest::gtest GTest::gtest_main Threads::Threads)
  hc_target_defaults(${name})
  # the family's shared header: core tests, and the core/io tests (Qt Core, position-independent);
  # a benchmark is built as released, without the tests' -O1 and so without their header
  set(gtest_pch_deps GTest::gtest Threads::Threads Eigen3::Eigen nlohmann_json::nlohmann_json)
  if(NOT "bench" IN_LIST A_LABELS)
    hc_test_defaults(${name})
    if("hc_io" IN_LIST A_DEPS)
      hc_pch_holder(hc_pch_gtest_io HEADERS ${HC_PCH_STD_HEADERS} <gtest/gtest.h> <nlohmann/json.hpp>
        <QCoreApplication> <QObject> <QString> <QTimer> DEPS ${gtest_pch_deps} hc_io hc_daq hc_data)
      target_link_libraries(${name} PRIVATE hc_io hc_daq hc_data Eigen3::Eigen nlohmann_json::nlohmann_json)
      hc_use_pch(${name} hc_pch_gtest_io)
    elseif(NOT A_DEPS MATCHES "Qt6::")
      hc_pch_holder(hc_pch_gtest HEADERS ${HC_PCH_STD_HEADERS} <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Dense>
        DEPS ${gtest_pch_deps})
      target_link_libraries(${name} PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
      hc_use_pch(${name} hc_pch_gtest)
    endif()
  endif()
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
    # the replay driver's main, compiled once for every target
    if(NOT TARGET hc_fuzz_replay_main)
      add_library(hc_fuzz_replay_main STATIC ${PROJECT_SOURCE_DIR}/tests/support/fuzz_replay_main.cpp)
      set_target_properties(hc_fuzz_replay_main PROPERTIES AUTOMOC OFF)
      hc_target_defaults(hc_fuzz_replay_main)
    endif()
    add_executable(${name}_replay ${A_SOURCE})
    set_target_properties(${name}_replay PROPERTIES AUTOMOC OFF)
    target_link_libraries(${name}_replay PRIVATE ${A_DEPS} hc_fuzz_replay_main)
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
  set_target_properties(${name} PROPERTIES AUTOMOC OFF)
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

cmake_minimum_required(VERSION 3.25)
project(HydroCast VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Hydraulic cylinder displacement prediction for test rigs")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HC_WITH_QT "Build the Qt parts (core/io, ui, app GUI)" ON)
option(HC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HC_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(HC_WITH_MPI "Build the MPI node-search driver" ON)
option(HC_BENCH "Build the benchmarks (ctest label bench)" ON)
option(HC_SOAK "Build the soak tests (ctest label soak)" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

include(cmake/HydroCast.cmake)

# Links with LLVM's lld where the compiler driver finds it (else gold, else
# the default bfd): a Qt program links in 0.3 s instead of 1.4 s with bfd.
option(HC_FAST_LINKER "Link with lld or gold where available" ON)
if(HC_FAST_LINKER)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=lld HC_HAVE_LLD)
  if(HC_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  else()
    check_linker_flag(CXX -fuse-ld=gold HC_HAVE_GOLD)
    if(HC_HAVE_GOLD)
      add_link_options(-fuse-ld=gold)
    endif()
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# One layout and one allocator of Eigen's objects for every target and every
# program that links the libraries, whatever its -march. By default Eigen
# assumes 16-byte alignment for SSE, 32 for AVX and 64 for AVX-512, and
# allocates with malloc for 16 but with its own aligned allocator above, so a
# controller built with -march=x86-64-v3 freed the library's networks with
# the wrong allocator (docs/deployment.md "Linking the predictor"). Pinned:
# objects assumed 16-byte aligned (the x86-64 baseline's own value, so the
# library's arithmetic does not change) and Eigen's allocator everywhere
# (it frees a block whatever alignment the other build allocated it with).
set_property(TARGET Eigen3::Eigen APPEND PROPERTY INTERFACE_COMPILE_DEFINITIONS EIGEN_MAX_ALIGN_BYTES=16
  EIGEN_MALLOC_ALREADY_ALIGNED=0)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)

enable_testing()
add_subdirectory(core)
add_subdirectory(firmware)
if(HC_WITH_QT AND NOT HC_FUZZ)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts SerialPort SerialBus Test Concurrent PrintSupport Svg)
  set(CMAKE_AUTOMOC ON)
  # Qt's test module compiles the test's source and build folders into every
  # QtTest program (for QFINDTESTDATA, which HydroCast's tests do not use:
  # they read HC_SOURCE_DIR at run time). Those absolute paths made each test
  # object, and the shared precompiled header, differ from one clone to the
  # next, so a compiler cache could not reuse them.
  get_target_property(hc_qttest_defs Qt6::Test INTERFACE_COMPILE_DEFINITIONS)
  list(FILTER hc_qttest_defs EXCLUDE REGEX "^QT_TESTCASE_")
  set_target_properties(Qt6::Test PROPERTIES INTERFACE_COMPILE_DEFINITIONS "${hc_qttest_defs}")
  foreach(d ui)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
      add_subdirectory(${d})
    endif()
  endforeach()
endif()
add_subdirectory(app)
add_subdirectory(packaging)
add_subdirectory(tests)

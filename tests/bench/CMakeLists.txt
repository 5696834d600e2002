# tests/bench: Google Benchmark executables, ctest label "bench". Every
# subfolder with a CMakeLists.txt is added.
if(NOT HC_BENCH OR HC_FUZZ)
  return()
endif()
file(GLOB HC_BENCH_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${HC_BENCH_DIRS})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()

# Each subfolder holds one libFuzzer target: a CMakeLists.txt calling
# hc_fuzz_target(), its source, and its corpus/ (kept in the repo and replayed
# by the default test run).
file(GLOB HC_FUZZ_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${HC_FUZZ_DIRS})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()

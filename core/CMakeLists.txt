# core/: libraries with no Qt Widgets. Every module except io/ builds without Qt.
foreach(mod numeric physics rig data nn predict eval daq accept)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${mod}/CMakeLists.txt)
    add_subdirectory(${mod})
  endif()
endforeach()
if(HC_WITH_QT AND NOT HC_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/io/CMakeLists.txt)
  add_subdirectory(io)
endif()

# Only for building omninav_msgs against the ROS 2 wheels from PyPI (the ros-peer venv), never
# in a real ROS install: the wheels export include paths of the machine they were built on
# (/opt/python/cp311-cp311/...). At the end of configuration, drop include directories that do
# not exist here from every imported target. Passed as -DCMAKE_PROJECT_INCLUDE=this file.
function(_omninav_drop_missing_includes)
  get_property(_imported DIRECTORY "${CMAKE_SOURCE_DIR}" PROPERTY IMPORTED_TARGETS)
  foreach(_t IN LISTS _imported)
    get_target_property(_inc ${_t} INTERFACE_INCLUDE_DIRECTORIES)
    if(_inc)
      set(_kept "")
      foreach(_d IN LISTS _inc)
        if(_d MATCHES "^\\$<" OR EXISTS "${_d}")
          list(APPEND _kept "${_d}")
        endif()
      endforeach()
      set_target_properties(${_t} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_kept}")
    endif()
  endforeach()
endfunction()
cmake_language(DEFER DIRECTORY "${CMAKE_SOURCE_DIR}" CALL _omninav_drop_missing_includes)

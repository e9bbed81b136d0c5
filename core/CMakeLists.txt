# One library per stage folder, lowest first; each may depend only on the
# folders above it in this list.
foreach(_fw_dir common geometry io preprocess segmentation features classify detect map fusion eval sim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_fw_dir}/CMakeLists.txt)
    add_subdirectory(${_fw_dir})
  endif()
endforeach()

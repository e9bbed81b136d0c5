foreach(_fw_dir testing core/common core/geometry core/io core/preprocess core/segmentation
        core/features core/classify core/detect core/map core/fusion core/eval core/sim
        server client fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_fw_dir}/CMakeLists.txt)
    add_subdirectory(${_fw_dir})
  endif()
endforeach()

add_executable(floorwatch
  main.cc
  commands.h
  info_command.cc
  patrol_png.h
  patrol_png.cc
  sim_command.cc
  detect_command.cc
  bench_command.cc
  train_command.cc
  eval_command.cc
  service_commands.cc
  fuse_command.cc
)
target_compile_definitions(floorwatch PRIVATE FLOORWATCH_VERSION="${PROJECT_VERSION}")
target_include_directories(floorwatch PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
target_link_libraries(floorwatch PRIVATE floorwatch::io floorwatch::geometry floorwatch::version
  CLI11::CLI11 absl::str_format)
foreach(_fw_lib sim detect eval fusion map)
  if(TARGET floorwatch_${_fw_lib})
    target_link_libraries(floorwatch PRIVATE floorwatch::${_fw_lib})
  endif()
endforeach()
if(TARGET floorwatch_api_proto)
  target_link_libraries(floorwatch PRIVATE floorwatch::api_proto)
endif()
# The API's frame encoding (server/convert.h), shared with the server.
if(TARGET floorwatch_server_convert)
  target_link_libraries(floorwatch PRIVATE floorwatch::server_convert floorwatch::common)
endif()
floorwatch_warnings(floorwatch)

# The connection options and channel shared by the service commands and
# floorwatch-health (gRPC only).
floorwatch_cc_library(
  NAME client_connection
  HDRS connection.h
  SRCS connection.cc
  DEPS floorwatch::health_check gRPC::grpc++ CLI11::CLI11 absl::statusor
)

# The standard health check in a program that links no PCL: the health
# check of the server-only container image (deploy/Dockerfile).
add_executable(floorwatch-health health_main.cc)
target_include_directories(floorwatch-health PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(floorwatch-health PRIVATE floorwatch::client_connection CLI11::CLI11)
floorwatch_warnings(floorwatch-health)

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
  floorwatch::client_connection CLI11::CLI11 absl::str_format)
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

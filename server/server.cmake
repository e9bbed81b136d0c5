# floorwatch-server: the gRPC service library and its executable (included
# by server/CMakeLists.txt once the API proto exists).
set(_fw_srv_gen ${PROJECT_BINARY_DIR}/server_proto)
file(MAKE_DIRECTORY ${_fw_srv_gen}/server)
add_custom_command(
  OUTPUT ${_fw_srv_gen}/server/config.pb.cc ${_fw_srv_gen}/server/config.pb.h
  COMMAND protobuf::protoc
  ARGS --cpp_out=${_fw_srv_gen} -I ${PROJECT_SOURCE_DIR} -I ${PROJECT_SOURCE_DIR}/proto
       ${CMAKE_CURRENT_SOURCE_DIR}/config.proto
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/config.proto protobuf::protoc)
# grpc.health.v1 descriptors, only for server reflection (server/proto/...).
add_custom_command(
  OUTPUT ${_fw_srv_gen}/grpc/health/v1/health.pb.cc ${_fw_srv_gen}/grpc/health/v1/health.pb.h
  COMMAND protobuf::protoc
  ARGS --cpp_out=${_fw_srv_gen} -I ${CMAKE_CURRENT_SOURCE_DIR}/proto
       ${CMAKE_CURRENT_SOURCE_DIR}/proto/grpc/health/v1/health.proto
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/proto/grpc/health/v1/health.proto protobuf::protoc)
add_library(floorwatch_server_config_proto STATIC ${_fw_srv_gen}/server/config.pb.cc
  ${_fw_srv_gen}/grpc/health/v1/health.pb.cc)
target_include_directories(floorwatch_server_config_proto PUBLIC ${_fw_srv_gen})
target_link_libraries(floorwatch_server_config_proto PUBLIC floorwatch::options_proto)

# The API's wire helpers shared by the server, the floorwatch client and the
# tests: proto <-> core conversions, the health-service client.
# The health-service client alone (gRPC, no PCL): floorwatch-health links
# only this.
floorwatch_cc_library(
  NAME health_check
  HDRS health_check.h
  SRCS health_check.cc
  DEPS gRPC::grpc++ absl::status absl::statusor absl::strings
)
floorwatch_cc_library(
  NAME server_convert
  HDRS convert.h
  SRCS convert.cc
  DEPS floorwatch::api_proto floorwatch::geometry floorwatch::health_check gRPC::grpc++ absl::status
       absl::statusor absl::strings
)

set(_fw_server_deps floorwatch::server_convert floorwatch::api_proto floorwatch_server_config_proto floorwatch::io
    floorwatch::geometry floorwatch::common floorwatch::map floorwatch::fusion gRPC::grpc++ gRPC::grpc++_reflection
    SQLite::SQLite3 absl::status absl::statusor absl::strings absl::str_format
    absl::synchronization Threads::Threads)
set(_fw_server_defs)
# The core stages the server uses, when they are built.
foreach(_fw_lib detect classify)
  if(TARGET floorwatch_${_fw_lib})
    list(APPEND _fw_server_deps floorwatch::${_fw_lib})
    string(TOUPPER ${_fw_lib} _fw_up)
    list(APPEND _fw_server_defs FLOORWATCH_HAVE_${_fw_up}=1)
  endif()
endforeach()

floorwatch_cc_library(
  NAME server
  HDRS config.h alert_log.h detector_factory.h worker_pool.h site.h service.h server.h auth.h
       handlers/handlers.h
  SRCS config.cc alert_log.cc detector_factory.cc worker_pool.cc site.cc service.cc server.cc auth.cc
       handlers/patrol_handler.cc handlers/detect_frame_handler.cc
       handlers/watch_alerts_handler.cc handlers/list_alerts_handler.cc handlers/resolve_alert_handler.cc
       handlers/server_info_handler.cc
  DEPS ${_fw_server_deps}
)
target_compile_definitions(floorwatch_server PUBLIC ${_fw_server_defs}
  PRIVATE FLOORWATCH_VERSION="${PROJECT_VERSION}")
target_link_libraries(floorwatch_server PRIVATE floorwatch::version)

add_executable(floorwatch-server server_main.cc)
target_link_libraries(floorwatch-server PRIVATE floorwatch::server CLI11::CLI11)
floorwatch_warnings(floorwatch-server)

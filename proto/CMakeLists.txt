# Generated protobuf/gRPC code, built once as libraries that core, server and
# client link (the route_guide pattern).
set(_fw_proto_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(_fw_gen_dir ${PROJECT_BINARY_DIR}/proto)
file(MAKE_DIRECTORY ${_fw_gen_dir}/floorwatch/v1)

# Options messages (plain protobuf, linked by core): every *options.proto.
set(_fw_options_srcs)
foreach(_fw_name options sim_options)
  set(_fw_file ${_fw_proto_dir}/floorwatch/v1/${_fw_name}.proto)
  if(EXISTS ${_fw_file})
    set(_fw_src ${_fw_gen_dir}/floorwatch/v1/${_fw_name}.pb.cc)
    add_custom_command(
      OUTPUT ${_fw_src} ${_fw_gen_dir}/floorwatch/v1/${_fw_name}.pb.h
      COMMAND protobuf::protoc
      ARGS --cpp_out=${_fw_gen_dir} -I ${_fw_proto_dir} ${_fw_file}
      DEPENDS ${_fw_file} protobuf::protoc)
    list(APPEND _fw_options_srcs ${_fw_src})
  endif()
endforeach()
add_library(floorwatch_options_proto STATIC ${_fw_options_srcs})
target_include_directories(floorwatch_options_proto PUBLIC ${_fw_gen_dir})
target_link_libraries(floorwatch_options_proto PUBLIC protobuf::libprotobuf)
add_library(floorwatch::options_proto ALIAS floorwatch_options_proto)

# The service API (protobuf + gRPC), linked by server and client.
if(EXISTS ${_fw_proto_dir}/floorwatch/v1/detector.proto)
  set(_fw_api_srcs ${_fw_gen_dir}/floorwatch/v1/detector.pb.cc ${_fw_gen_dir}/floorwatch/v1/detector.grpc.pb.cc)
  set(_fw_api_hdrs ${_fw_gen_dir}/floorwatch/v1/detector.pb.h ${_fw_gen_dir}/floorwatch/v1/detector.grpc.pb.h)
  add_custom_command(
    OUTPUT ${_fw_api_srcs} ${_fw_api_hdrs}
    COMMAND protobuf::protoc
    ARGS --cpp_out=${_fw_gen_dir} --grpc_out=${_fw_gen_dir}
         --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>
         -I ${_fw_proto_dir} ${_fw_proto_dir}/floorwatch/v1/detector.proto
    DEPENDS ${_fw_proto_dir}/floorwatch/v1/detector.proto protobuf::protoc)
  add_library(floorwatch_api_proto STATIC ${_fw_api_srcs})
  target_include_directories(floorwatch_api_proto PUBLIC ${_fw_gen_dir})
  target_link_libraries(floorwatch_api_proto PUBLIC floorwatch_options_proto gRPC::grpc++ protobuf::libprotobuf)
  add_library(floorwatch::api_proto ALIAS floorwatch_api_proto)
endif()

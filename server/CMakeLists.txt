# The gRPC service (floorwatch-server). Built once proto/ has the API.
if(TARGET floorwatch_api_proto AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/server_main.cc)
  include(${CMAKE_CURRENT_SOURCE_DIR}/server.cmake)
endif()

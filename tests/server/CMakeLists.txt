add_library(floorwatch_server_testing STATIC server_test_util.h server_test_util.cc)
target_include_directories(floorwatch_server_testing PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
target_link_libraries(floorwatch_server_testing PUBLIC floorwatch::server floorwatch::testing)

floorwatch_cc_test(NAME server_service_test SRCS service_test.cc
  DEPS floorwatch_server_testing LABELS server)

# The floorwatch service commands against a real server process.
if(TARGET floorwatch AND TARGET floorwatch-test-server)
  floorwatch_cc_test(NAME client_service_commands_test SRCS service_commands_test.cc
    DEPS floorwatch_server_testing floorwatch::io LABELS client)
  target_compile_definitions(client_service_commands_test PRIVATE
    FLOORWATCH_TEST_SERVER="$<TARGET_FILE:floorwatch-test-server>"
    FLOORWATCH_CLI="$<TARGET_FILE:floorwatch>")
  add_dependencies(client_service_commands_test floorwatch floorwatch-test-server)
endif()

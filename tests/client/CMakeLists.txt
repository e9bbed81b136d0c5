# The floorwatch service commands against a real server process.
if(TARGET floorwatch AND TARGET floorwatch-test-server)
  floorwatch_cc_test(NAME client_service_commands_test SRCS service_commands_test.cc
    DEPS floorwatch_server_testing floorwatch::io LABELS client)
  target_compile_definitions(client_service_commands_test PRIVATE
    FLOORWATCH_TEST_SERVER="$<TARGET_FILE:floorwatch-test-server>"
    FLOORWATCH_CLI="$<TARGET_FILE:floorwatch>"
    FLOORWATCH_HEALTH="$<TARGET_FILE:floorwatch-health>")
  add_dependencies(client_service_commands_test floorwatch floorwatch-health floorwatch-test-server)
endif()

# A tiny end-to-end train -> eval on a few simulated frames (the full
# training runs offline: scripts/train-default-models.sh).
if(TARGET floorwatch)
  add_test(NAME client_train_eval_end_to_end
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/train_eval_test.sh $<TARGET_FILE:floorwatch>)
  set_tests_properties(client_train_eval_end_to_end PROPERTIES LABELS client TIMEOUT 300)
endif()

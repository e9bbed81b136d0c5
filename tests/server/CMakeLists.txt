add_library(floorwatch_server_testing STATIC server_test_util.h server_test_util.cc)
target_include_directories(floorwatch_server_testing PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
target_link_libraries(floorwatch_server_testing PUBLIC floorwatch::server floorwatch::testing)

floorwatch_cc_test(NAME server_service_test SRCS service_test.cc
  DEPS floorwatch_server_testing LABELS server)
floorwatch_cc_test(NAME server_alert_log_test SRCS alert_log_test.cc
  DEPS floorwatch::server floorwatch::testing LABELS server)
floorwatch_cc_test(NAME server_alert_merge_test SRCS alert_merge_test.cc
  DEPS floorwatch_server_testing LABELS server)
floorwatch_cc_test(NAME server_convert_test SRCS convert_test.cc
  DEPS floorwatch::server_convert LABELS server)

add_executable(floorwatch-test-server test_server_main.cc)
target_link_libraries(floorwatch-test-server PRIVATE floorwatch_server_testing)

floorwatch_cc_test(NAME server_restart_test SRCS restart_test.cc
  DEPS floorwatch_server_testing LABELS server)
target_compile_definitions(server_restart_test PRIVATE
  FLOORWATCH_TEST_SERVER="$<TARGET_FILE:floorwatch-test-server>")
add_dependencies(server_restart_test floorwatch-test-server)

# deploy/: the configs, the Dockerfile and the unit checked without docker
# or systemd; runtime-packages.sh run on a built program.
floorwatch_cc_test(NAME server_deploy_test SRCS deploy_test.cc
  DEPS floorwatch::server LABELS server)
target_compile_definitions(server_deploy_test PRIVATE
  FLOORWATCH_TEST_SERVER="$<TARGET_FILE:floorwatch-test-server>"
  FLOORWATCH_HEALTH="$<TARGET_FILE:floorwatch-health>")
add_dependencies(server_deploy_test floorwatch-test-server floorwatch-health)

# The Python grpcio client (Debian's /usr/bin/python3 with python3-grpcio
# and python3-grpc-tools; stubs generated at test time into the build dir).
if(EXISTS /usr/bin/python3)
  add_test(NAME server_python_grpc_client_test
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/grpc_client_test.py
            $<TARGET_FILE:floorwatch-test-server> ${PROJECT_SOURCE_DIR}/proto
            ${CMAKE_CURRENT_BINARY_DIR}/python_stubs)
  set_tests_properties(server_python_grpc_client_test PROPERTIES LABELS server TIMEOUT 120)
  # docs/service.md's grpcurl commands, checked against the server's
  # reflection (grpcurl itself is not installable here), and its buf curl
  # commands run with buf when it is installed (else skipped: exit 77).
  foreach(_fw_cli grpcurl buf)
    set(_fw_name server_${_fw_cli}_commands_test)
    if(_fw_cli STREQUAL "buf")
      set(_fw_name server_buf_curl_commands_test)
    endif()
    add_test(NAME ${_fw_name}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/doc_commands_test.py ${_fw_cli}
              $<TARGET_FILE:floorwatch-test-server> ${PROJECT_SOURCE_DIR}/proto
              ${CMAKE_CURRENT_BINARY_DIR}/python_stubs_${_fw_cli} ${PROJECT_SOURCE_DIR}/docs/service.md)
    set_tests_properties(${_fw_name} PROPERTIES LABELS server TIMEOUT 120 SKIP_RETURN_CODE 77)
  endforeach()
endif()

find_program(FLOORWATCH_OPENSSL openssl)
if(FLOORWATCH_OPENSSL)
  floorwatch_cc_test(NAME server_tls_test SRCS tls_test.cc
    DEPS floorwatch_server_testing LABELS server)
endif()

# floorwatch-server's numeric flags out of range are refused at parse time.
if(TARGET floorwatch-server)
  add_test(NAME server_flags_out_of_range_test
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/server_flags_test.sh $<TARGET_FILE:floorwatch-server>
            ${PROJECT_SOURCE_DIR}/models/default)
  set_tests_properties(server_flags_out_of_range_test PROPERTIES LABELS server TIMEOUT 60)
endif()

# Fuzz targets for every decoder of outside input (tests/fuzz/README.md).
# With FLOORWATCH_FUZZ (clang) each is a libFuzzer binary; otherwise each
# links replay_main.cc and the suite runs it over its corpus folder
# (label `fuzz`), so the seeds and every input a campaign kept stay tested
# by the ordinary build.
add_library(floorwatch_fuzz_util STATIC fuzz_util.h fuzz_util.cc)
target_link_libraries(floorwatch_fuzz_util PUBLIC floorwatch::testing floorwatch::classify floorwatch::features
                      floorwatch::geometry absl::strings)
floorwatch_warnings(floorwatch_fuzz_util)

function(floorwatch_fuzz_target name)
  cmake_parse_arguments(FW "" "" "DEPS" ${ARGN})
  set(_target ${name}_fuzz)
  if(FLOORWATCH_FUZZ)
    add_executable(${_target} ${name}_fuzz.cc)
    target_link_options(${_target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${_target} ${name}_fuzz.cc replay_main.cc)
    add_test(NAME fuzz_corpus_${name}
             COMMAND ${_target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    # The whole corpus replays in seconds; a hang (the found inputs include
    # one) fails within 2 minutes.
    set_tests_properties(fuzz_corpus_${name} PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
  target_link_libraries(${_target} PRIVATE floorwatch_fuzz_util ${FW_DEPS})
  floorwatch_warnings(${_target})
endfunction()

floorwatch_fuzz_target(sequence_files DEPS floorwatch::io)
floorwatch_fuzz_target(map_files DEPS floorwatch::io)
floorwatch_fuzz_target(image DEPS floorwatch::io)
floorwatch_fuzz_target(pcd DEPS floorwatch::io floorwatch_pcl)
floorwatch_fuzz_target(model_files DEPS floorwatch::classify floorwatch::features)
if(TARGET floorwatch_server)
  floorwatch_fuzz_target(frame_request DEPS floorwatch::server_convert floorwatch::detect floorwatch::map
                         floorwatch_pcl)
  floorwatch_fuzz_target(options DEPS floorwatch::server floorwatch::detect floorwatch::fusion floorwatch::map
                         floorwatch::common floorwatch_pcl)
endif()
if(TARGET floorwatch_server_testing)
  floorwatch_fuzz_target(patrol_stream DEPS floorwatch_server_testing floorwatch::server)
  floorwatch_fuzz_target(alert_requests DEPS floorwatch_server_testing floorwatch::server)
  # The client's service commands, compiled in from client/ (the
  # `floorwatch` program is an executable, not a library).
  floorwatch_fuzz_target(client_replies DEPS floorwatch_server_testing floorwatch::client_connection
                         floorwatch::server_convert floorwatch::io floorwatch::sim floorwatch::common
                         CLI11::CLI11 absl::str_format)
  target_sources(client_replies_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/client/service_commands.cc
                 ${PROJECT_SOURCE_DIR}/client/patrol_png.cc)
endif()

# Writes the seed corpus of the frame targets (small synthetic frames as
# API requests): tests/fuzz/make_seeds.sh runs it.
add_executable(fuzz_make_seeds make_seeds.cc)
target_link_libraries(fuzz_make_seeds PRIVATE floorwatch_fuzz_util floorwatch::server_convert floorwatch::io floorwatch::features
                      floorwatch_server_testing floorwatch_pcl)
floorwatch_warnings(fuzz_make_seeds)

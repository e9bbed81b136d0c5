# floorwatch_cc_library(NAME name HDRS ... SRCS ... DEPS ...)
# One static library per core folder, with explicit source lists (no globs),
# in the style of Abseil's absl_cc_library. The target is called
# floorwatch_<name> and has the alias floorwatch::<name>.
function(floorwatch_cc_library)
  cmake_parse_arguments(FW "" "NAME" "HDRS;SRCS;DEPS" ${ARGN})
  set(_target floorwatch_${FW_NAME})
  if(FW_SRCS)
    add_library(${_target} STATIC ${FW_SRCS} ${FW_HDRS})
    target_include_directories(${_target} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
    target_link_libraries(${_target} PUBLIC ${FW_DEPS})
    floorwatch_warnings(${_target})
  else()
    add_library(${_target} INTERFACE)
    target_include_directories(${_target} INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
    target_link_libraries(${_target} INTERFACE ${FW_DEPS})
  endif()
  add_library(floorwatch::${FW_NAME} ALIAS ${_target})
endfunction()

function(floorwatch_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
  if(FLOORWATCH_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# floorwatch_cc_test(NAME name SRCS ... DEPS ... [LABELS ...])
function(floorwatch_cc_test)
  cmake_parse_arguments(FW "" "NAME" "SRCS;DEPS;LABELS" ${ARGN})
  add_executable(${FW_NAME} ${FW_SRCS})
  target_link_libraries(${FW_NAME} PRIVATE ${FW_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(${FW_NAME} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  target_compile_definitions(${FW_NAME} PRIVATE
    FLOORWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLOORWATCH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  floorwatch_warnings(${FW_NAME})
  include(GoogleTest)
  gtest_discover_tests(${FW_NAME} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${FW_LABELS}" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

# floorwatch_cc_benchmark(NAME name SRCS ... DEPS ...)
# A Google Benchmark program beside the hot code it measures (Ceres'
# *_benchmark.cc). ctest runs each once, briefly, to show it builds and runs
# (label `benchmark`; no figure is checked: speed is read off its output,
# docs/performance.md).
function(floorwatch_cc_benchmark)
  cmake_parse_arguments(FW "" "NAME" "SRCS;DEPS" ${ARGN})
  add_executable(${FW_NAME} ${FW_SRCS})
  target_link_libraries(${FW_NAME} PRIVATE ${FW_DEPS} benchmark::benchmark)
  target_include_directories(${FW_NAME} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  floorwatch_warnings(${FW_NAME})
  add_test(NAME ${FW_NAME} COMMAND ${FW_NAME} --benchmark_min_time=0.01)
  set_tests_properties(${FW_NAME} PROPERTIES LABELS benchmark TIMEOUT 120)
endfunction()

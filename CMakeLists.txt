cmake_minimum_required(VERSION 3.25)
project(floorwatch VERSION 0.1.0 LANGUAGES C CXX)

# Debian's PCL is built with the distribution's default flags for x86-64
# (no -march, no extra SSE/AVX); Eigen's alignment assumptions must match it
# or SupervoxelClustering::extract() crashes. So: C++17, -O2, no -march.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG")
add_compile_options(-fstack-protector-strong -Wformat -Werror=format-security)

set(FLOORWATCH_SANITIZE "" CACHE STRING
    "Sanitizers: empty, 'address;undefined[;float-cast-overflow]' or 'thread'")
if(FLOORWATCH_SANITIZE)
  string(REPLACE ";" "," _fw_san "${FLOORWATCH_SANITIZE}")
  add_compile_options(-fsanitize=${_fw_san} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${_fw_san})
endif()
# Fuzzing (tests/fuzz/README.md, scripts/fuzz.sh): clang's libFuzzer.
# Every library gets coverage instrumentation and the targets link
# libFuzzer's main; without it the targets are ordinary programs that
# replay their corpus in the test suite.
option(FLOORWATCH_FUZZ "Build tests/fuzz as libFuzzer targets (clang)" OFF)
if(FLOORWATCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FLOORWATCH_FUZZ needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
option(FLOORWATCH_WERROR "Treat warnings in project code as errors" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FloorwatchHelpers)

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(absl REQUIRED)
find_package(Protobuf REQUIRED)
find_package(gRPC REQUIRED)
find_package(PCL 1.13 REQUIRED COMPONENTS common io kdtree search filters sample_consensus segmentation features octree)
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(embree 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_library(LIBSVM_LIBRARY NAMES svm REQUIRED)
find_path(LIBSVM_INCLUDE_DIR NAMES libsvm/svm.h REQUIRED)
add_library(floorwatch_libsvm INTERFACE)
target_link_libraries(floorwatch_libsvm INTERFACE ${LIBSVM_LIBRARY})
# PCL's libpcl_ml carries its own, older copy of libsvm with the same symbol
# names and other struct layouts; the dynamic loader binds svm_* to whichever
# library comes first in the executable's NEEDED list. Putting libsvm first
# on every link line (and keeping it even where --as-needed would drop it)
# makes Debian's libsvm 3.24, whose headers we compile against, win.
# tests/core/eval/libsvm_binding_test.cc checks it.
link_libraries("-Wl,--push-state,--no-as-needed" ${LIBSVM_LIBRARY} "-Wl,--pop-state")
target_include_directories(floorwatch_libsvm SYSTEM INTERFACE ${LIBSVM_INCLUDE_DIR})

# PCL as one imported-style interface target with its include dirs as SYSTEM
# so its headers' warnings do not drown ours.
add_library(floorwatch_pcl INTERFACE)
target_include_directories(floorwatch_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_link_libraries(floorwatch_pcl INTERFACE ${PCL_LIBRARIES})
target_compile_definitions(floorwatch_pcl INTERFACE ${PCL_DEFINITIONS})

# floorwatch::version: GitRevision() (core/common/version.h), regenerated at
# every build so that incremental builds report the revision they were
# built from.
set(_fw_revision_cc ${CMAKE_CURRENT_BINARY_DIR}/generated/git_revision.cc)
add_custom_target(floorwatch_git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${_fw_revision_cc}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${_fw_revision_cc}
  COMMENT "git revision"
  VERBATIM)
add_library(floorwatch_version STATIC ${_fw_revision_cc})
add_dependencies(floorwatch_version floorwatch_git_revision)
target_include_directories(floorwatch_version PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_library(floorwatch::version ALIAS floorwatch_version)

enable_testing()

add_subdirectory(proto)
add_subdirectory(core)
add_subdirectory(server)
add_subdirectory(client)
add_subdirectory(tests)

floorwatch_cc_library(
  NAME eval
  HDRS matching.h frame_runner.h training.h evaluation.h plot.h
  SRCS matching.cc frame_runner.cc training.cc evaluation.cc plot.cc
  DEPS floorwatch::detect floorwatch::fusion floorwatch::map floorwatch::classify floorwatch::io
       floorwatch::common
       floorwatch::geometry absl::str_format Threads::Threads
)
target_compile_definitions(floorwatch_eval PRIVATE FLOORWATCH_GIT_REVISION="${FLOORWATCH_GIT_REVISION}")

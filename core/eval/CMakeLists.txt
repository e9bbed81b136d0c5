floorwatch_cc_library(
  NAME eval
  HDRS matching.h frame_runner.h training.h evaluation.h plot.h
  SRCS matching.cc frame_runner.cc training.cc evaluation.cc plot.cc
  DEPS floorwatch::detect floorwatch::fusion floorwatch::map floorwatch::classify floorwatch::io
       floorwatch::common
       floorwatch::geometry absl::str_format Threads::Threads
)
target_link_libraries(floorwatch_eval PRIVATE floorwatch::version)

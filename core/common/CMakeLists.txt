floorwatch_cc_library(
  NAME common
  HDRS status_macros.h timer.h options_io.h percentile.h allocator.h cpu_features.h
  SRCS options_io.cc percentile.cc allocator.cc cpu_features.cc
  DEPS absl::status absl::statusor absl::strings floorwatch::options_proto yaml-cpp
)

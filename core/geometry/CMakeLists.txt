floorwatch_cc_library(
  NAME geometry
  HDRS types.h
  SRCS types.cc
  DEPS floorwatch::common Eigen3::Eigen absl::status absl::strings
)

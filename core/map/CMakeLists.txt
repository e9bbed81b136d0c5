floorwatch_cc_library(
  NAME map
  HDRS map_verification.h
  SRCS map_verification.cc
  DEPS floorwatch::io floorwatch::geometry floorwatch::options_proto Eigen3::Eigen
       absl::status absl::statusor absl::str_format
)

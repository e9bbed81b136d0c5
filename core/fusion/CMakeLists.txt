floorwatch_cc_library(
  NAME fusion
  HDRS fusion.h multi_view.h view.h
  SRCS fusion.cc multi_view.cc view.cc
  DEPS floorwatch::map floorwatch::io floorwatch::geometry floorwatch::options_proto floorwatch::common
       Eigen3::Eigen absl::status absl::statusor absl::strings absl::str_format
)

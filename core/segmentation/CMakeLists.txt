floorwatch_cc_library(
  NAME segmentation
  HDRS supervoxels.h
  SRCS supervoxels.cc
  DEPS floorwatch::options_proto floorwatch_pcl Eigen3::Eigen absl::status absl::statusor
       absl::strings
)

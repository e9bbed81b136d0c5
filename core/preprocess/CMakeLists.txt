floorwatch_cc_library(
  NAME preprocess
  HDRS preprocess.h k_smallest.h
  SRCS preprocess.cc k_smallest.cc
  DEPS floorwatch::common floorwatch::geometry floorwatch::options_proto floorwatch_pcl Eigen3::Eigen
       absl::status absl::statusor absl::strings absl::str_format
)

floorwatch_cc_benchmark(
  NAME k_smallest_benchmark
  SRCS k_smallest_benchmark.cc
  DEPS floorwatch::preprocess
)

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

# The SSE2 and AVX2 paths must round alike (the same bits, k_smallest.h):
# no fused multiply-adds, even in a build whose flags would allow them.
set_source_files_properties(k_smallest.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

floorwatch_cc_library(
  NAME classify
  HDRS svm.h model_set.h spatial.h rbf_kernel.h
  SRCS svm.cc model_set.cc spatial.cc rbf_kernel.cc
  DEPS floorwatch::features floorwatch::common floorwatch::options_proto floorwatch_libsvm yaml-cpp Eigen3::Eigen absl::status absl::statusor
       absl::strings absl::str_format
)

floorwatch_cc_benchmark(
  NAME rbf_kernel_benchmark
  SRCS rbf_kernel_benchmark.cc
  DEPS floorwatch::classify
)

# The SSE2 and AVX2 paths must round alike (the same bits, rbf_kernel.h):
# no fused multiply-adds, even in a build whose flags would allow them.
set_source_files_properties(rbf_kernel.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

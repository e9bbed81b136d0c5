floorwatch_cc_test(
  NAME svm_test
  SRCS svm_test.cc
  DEPS floorwatch::classify
)
floorwatch_cc_test(
  NAME spatial_test
  SRCS spatial_test.cc
  DEPS floorwatch::classify
)
floorwatch_cc_test(
  NAME rbf_kernel_test
  SRCS rbf_kernel_test.cc
  DEPS floorwatch::classify
)

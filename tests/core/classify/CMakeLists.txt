floorwatch_cc_test(
  NAME svm_test
  SRCS svm_test.cc
  DEPS floorwatch::classify
)

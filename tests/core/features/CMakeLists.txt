floorwatch_cc_test(
  NAME features_test
  SRCS features_test.cc
  DEPS floorwatch::features
)

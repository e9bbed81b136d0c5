floorwatch_cc_test(
  NAME preprocess_test
  SRCS preprocess_test.cc
  DEPS floorwatch::preprocess
)

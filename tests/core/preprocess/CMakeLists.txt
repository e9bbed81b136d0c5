floorwatch_cc_test(
  NAME preprocess_test
  SRCS preprocess_test.cc
  DEPS floorwatch::preprocess
)

floorwatch_cc_test(
  NAME k_smallest_test
  SRCS k_smallest_test.cc
  DEPS floorwatch::preprocess
)

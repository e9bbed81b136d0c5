floorwatch_cc_test(
  NAME supervoxels_test
  SRCS supervoxels_test.cc
  DEPS floorwatch::segmentation
)

floorwatch_cc_test(
  NAME detector_test
  SRCS detector_test.cc
  DEPS floorwatch::detect floorwatch::io
)

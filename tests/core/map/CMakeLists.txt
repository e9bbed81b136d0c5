floorwatch_cc_test(NAME map_verification_test SRCS map_verification_test.cc
  DEPS floorwatch::map floorwatch::io floorwatch::testing)

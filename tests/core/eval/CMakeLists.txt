floorwatch_cc_test(NAME eval_matching_test SRCS matching_test.cc DEPS floorwatch::eval)

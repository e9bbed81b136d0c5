floorwatch_cc_test(NAME eval_matching_test SRCS matching_test.cc DEPS floorwatch::eval)
floorwatch_cc_test(NAME eval_training_test SRCS training_test.cc DEPS floorwatch::eval)
floorwatch_cc_test(NAME eval_libsvm_binding_test SRCS libsvm_binding_test.cc DEPS floorwatch::eval ${CMAKE_DL_LIBS})
floorwatch_cc_test(NAME eval_ground_truth_test SRCS ground_truth_test.cc DEPS floorwatch::eval floorwatch::io floorwatch::testing)

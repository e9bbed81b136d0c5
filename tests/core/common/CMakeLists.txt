floorwatch_cc_test(NAME common_options_io_test SRCS options_io_test.cc DEPS floorwatch::common)
floorwatch_cc_test(NAME common_percentile_test SRCS percentile_test.cc DEPS floorwatch::common)
floorwatch_cc_test(NAME common_version_test SRCS version_test.cc DEPS floorwatch::version)

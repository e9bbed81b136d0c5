floorwatch_cc_test(NAME geometry_types_test SRCS types_test.cc DEPS floorwatch::geometry)

floorwatch_cc_test(NAME fusion_multi_view_test SRCS multi_view_test.cc DEPS floorwatch::fusion)

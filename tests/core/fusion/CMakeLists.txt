floorwatch_cc_test(NAME fusion_multi_view_test SRCS multi_view_test.cc DEPS floorwatch::fusion)
floorwatch_cc_test(NAME fusion_view_test SRCS view_test.cc test_views.h DEPS floorwatch::fusion)
floorwatch_cc_test(NAME fusion_site_test SRCS site_fusion_test.cc test_views.h DEPS floorwatch::fusion)

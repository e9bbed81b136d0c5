floorwatch_cc_test(NAME io_text_formats_test SRCS text_formats_test.cc DEPS floorwatch::io floorwatch::testing)
floorwatch_cc_test(NAME io_image_pcd_test SRCS image_pcd_test.cc DEPS floorwatch::io floorwatch::testing)
floorwatch_cc_test(NAME io_map_test SRCS map_io_test.cc DEPS floorwatch::io floorwatch::testing)
floorwatch_cc_test(NAME io_sequence_test SRCS sequence_test.cc DEPS floorwatch::io floorwatch::testing)

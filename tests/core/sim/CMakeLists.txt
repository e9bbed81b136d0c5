floorwatch_cc_test(
  NAME sim_renderer_test
  SRCS renderer_test.cc
  DEPS floorwatch::sim
)
floorwatch_cc_test(
  NAME sim_scene_test
  SRCS scene_test.cc
  DEPS floorwatch::sim floorwatch::io
)
floorwatch_cc_test(
  NAME sim_progress_test
  SRCS progress_test.cc
  DEPS floorwatch::sim
)

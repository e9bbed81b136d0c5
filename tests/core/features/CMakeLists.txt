floorwatch_cc_test(
  NAME features_test
  SRCS features_test.cc
  DEPS floorwatch::features
)

floorwatch_cc_test(
  NAME cluster_context_test
  SRCS cluster_context_test.cc
  DEPS floorwatch::features
)

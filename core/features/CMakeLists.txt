floorwatch_cc_library(
  NAME features
  HDRS feature_defs.h
)

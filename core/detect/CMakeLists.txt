floorwatch_cc_library(
  NAME detect
  HDRS detection.h detector.h
  SRCS detector.cc
  DEPS floorwatch::preprocess floorwatch::segmentation floorwatch::features floorwatch::classify
       floorwatch::geometry floorwatch::common absl::status absl::statusor absl::strings
       absl::str_format
)

floorwatch_cc_library(
  NAME eval
  HDRS matching.h
  SRCS matching.cc
  DEPS floorwatch::classify floorwatch::io floorwatch::geometry
)

floorwatch_cc_library(
  NAME io
  HDRS text_formats.h image_io.h pcd_io.h map_io.h sequence.h
  SRCS text_formats.cc image_io.cc pcd_io.cc map_io.cc sequence.cc
  DEPS floorwatch::geometry floorwatch::common floorwatch_pcl PNG::PNG yaml-cpp
       absl::status absl::statusor absl::strings absl::str_format
)

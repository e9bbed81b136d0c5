# Uses core/segmentation's Patch and the OrientedBox value type of
# core/detect/detection.h (header only).
floorwatch_cc_library(
  NAME features
  HDRS feature_defs.h obb.h patch_features.h cluster_features.h cluster_context.h
  SRCS obb.cc patch_features.cc cluster_features.cc cluster_context.cc
  DEPS floorwatch::segmentation floorwatch::geometry Eigen3::Eigen
)

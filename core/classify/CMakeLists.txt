floorwatch_cc_library(
  NAME classify
  HDRS svm.h model_set.h
  SRCS svm.cc model_set.cc
  DEPS floorwatch::features floorwatch_libsvm yaml-cpp absl::status absl::statusor
       absl::strings absl::str_format
)

add_library(floorwatch_testing STATIC temp_dir.h temp_dir.cc)
target_include_directories(floorwatch_testing PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
target_compile_definitions(floorwatch_testing PUBLIC
  FLOORWATCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLOORWATCH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
add_library(floorwatch::testing ALIAS floorwatch_testing)

floorwatch_cc_library(
  NAME sim
  HDRS random.h mesh.h renderer.h sensor.h body.h scene.h patrol.h preview.h generator.h
  SRCS mesh.cc renderer.cc sensor.cc body.cc scene.cc patrol.cc preview.cc generator.cc
  DEPS floorwatch::io floorwatch::geometry floorwatch::common floorwatch::options_proto embree
       yaml-cpp Eigen3::Eigen absl::status absl::statusor absl::strings absl::str_format
)
target_compile_definitions(floorwatch_sim PRIVATE
  FLOORWATCH_SIM_DEFAULT_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes/makehuman")

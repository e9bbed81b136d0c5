// The detector the server runs: the supervoxel detector of core/detect with
// the models of config.models_dir, one instance per worker thread.
//
//   FW_ASSIGN_OR_RETURN(ServiceDeps deps, MakeDefaultDeps(config));
//   FW_ASSIGN_OR_RETURN(auto server, FloorwatchServer::Start(config, std::move(deps)));
#ifndef FLOORWATCH_SERVER_DETECTOR_FACTORY_H_
#define FLOORWATCH_SERVER_DETECTOR_FACTORY_H_

#include "absl/status/statusor.h"
#include "server/config.pb.h"
#include "server/service.h"

namespace floorwatch::server {

// Loads the models once (NOT_FOUND / DATA_LOSS / FAILED_PRECONDITION as
// LoadModelSet) and returns a factory that builds detectors sharing them,
// with the models' metadata for GetServerInfo. UNIMPLEMENTED when this
// build has no single-view detector.
absl::StatusOr<ServiceDeps> MakeDefaultDeps(const ServerConfig& config);

}  // namespace floorwatch::server

#endif  // FLOORWATCH_SERVER_DETECTOR_FACTORY_H_

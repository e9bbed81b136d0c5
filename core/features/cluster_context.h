// Beyond the paper: 3 cluster features of what surrounds the cluster in the
// depth image (ClassifierOptions::cluster_context_features).
//
//   ClusterContextInput in{&cloud, &roi.pixel, &patches, focal_px};
//   ClusterContextScratch scratch;          // reused across clusters / frames
//   std::array<float, 3> f = ClusterContext(in, members, &scratch);
//
// Why: a person seen through few pixels is small because something hides
// the rest of the body (a sofa in front, the image border, no return), while
// a cushion, a bag or a chair base is small, or continues upward, because
// that is its shape. The paper's 9 features see only the cluster itself.
//
// How: from every point of the member patches, at optical depth d, the image
// is probed r = round(f * 0.10 m / d) pixels (clamped to 2..30) left, right,
// up and down, f the focal length in pixels. Probes that land on a point of
// the cluster itself are skipped; each other probe is
//   border    - outside the image: the view cuts the cluster off (a body
//               lying close to the robot is seen only in part, the bottom
//               edge of the image crossing it);
//   no return - a pixel without a return (dark or glossy surfaces, the
//               floor at grazing incidence, range);
//   occluder  - a return nearer than d - 0.15 m (something in front);
//   other     - the floor, the same surface or one behind (not counted).
// Features, in order (shares of the counted probes, 0..1; all 0 when no probe
// counts or the cloud is not organised):
//   0: share of border probes
//   1: share of no-return probes
//   2: share of occluder probes
// (A first version counted border and no-return probes together and had a
// third share, the same surface going on above the ROI's top; measured in
// docs/results.md, "v34".)
#ifndef FLOORWATCH_CORE_FEATURES_CLUSTER_CONTEXT_H_
#define FLOORWATCH_CORE_FEATURES_CLUSTER_CONTEXT_H_

#include <array>
#include <vector>

#include "core/features/feature_defs.h"
#include "core/geometry/types.h"
#include "core/segmentation/supervoxels.h"

namespace floorwatch {

extern const char* const kClusterContextFeatureNames[kClusterContextFeatureCount];

struct ClusterContextInput {
  const PointCloud* cloud = nullptr;        // the frame's input, optical frame
  const std::vector<int>* pixel = nullptr;  // per ROI point: index into `cloud`
  const std::vector<Patch>* patches = nullptr;  // point indices into the ROI
  double focal_px = 0.0;                    // 0: not organised, features are 0
};

// Scratch memory: a per-pixel cluster stamp, kept between calls.
struct ClusterContextScratch {
  std::vector<int> stamp;
  int next = 0;
};

// Probe distance, metres, and depth tolerance, metres (see above).
inline constexpr double kContextProbeM = 0.10;
inline constexpr double kContextDepthToleranceM = 0.15;

std::array<float, kClusterContextFeatureCount> ClusterContext(const ClusterContextInput& in,
                                                              const std::vector<int>& members,
                                                              ClusterContextScratch* scratch);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_FEATURES_CLUSTER_CONTEXT_H_

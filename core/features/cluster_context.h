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

// Beyond the paper: 2 cluster features of how far the image's edges cut the
// cluster off (ClassifierOptions::cluster_cut_features), after all the
// others:
//
//   ClusterCutInput in{cloud.width, cloud.height, &roi.pixel, &patches, 3};
//   ClusterCutScratch scratch;             // reused across clusters / frames
//   std::array<float, 2> f = ClusterCut(in, members, &scratch);
//
// Why: a body lying close to the robot is seen in part, the image's bottom
// edge crossing it (the Kinect v2 at 1.16 m sees the floor from 2 m out),
// and the part has the short box and few patches of a bag or a cushion; the
// cluster SVM rejects such views most (docs/results.md: 59 % of the
// well-seen views it rejects touch the bottom edge). Told that the view goes
// on past the edge, it can weigh the box as a lower bound. The context's
// border share above counts probes from every point, so a long cut of a
// large cluster and a corner of a small one can give the same share; these
// measure the cut against the cluster's extent in the image instead.
//
// Features, in order (0..1; both 0 when the cloud is not organised):
//   0: cut_bottom - of the image columns the cluster spans (first to last
//      column with one of its points), the share with a point of the
//      cluster within edge_px rows of the bottom edge;
//   1: cut_side - of the image rows it spans, the share with a point within
//      edge_px columns of the left or the right edge.
extern const char* const kClusterCutFeatureNames[kClusterCutFeatureCount];

struct ClusterCutInput {
  int width = 0;                            // the depth image's size; the
  int height = 0;                           // ROI's pixel indices are into it
  const std::vector<int>* pixel = nullptr;  // per ROI point: v * width + u
  const std::vector<Patch>* patches = nullptr;  // point indices into the ROI
  int edge_px = 3;                          // ClassifierOptions::cut_cluster_edge_px
};

// Scratch memory: a mark per image column and per row, kept between calls.
struct ClusterCutScratch {
  std::vector<unsigned char> columns, rows;
};

std::array<float, kClusterCutFeatureCount> ClusterCut(const ClusterCutInput& in,
                                                      const std::vector<int>& members,
                                                      ClusterCutScratch* scratch);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_FEATURES_CLUSTER_CONTEXT_H_

// Ground-truth scoring of detections: the paper's metrics (§IV), counted
// as ../shared/docs/dataset-format.md defines them (the paper gives the
// formulas only; visibility and TN, a frame with no visible person and no
// detection, are the data contract's).
//
//   std::vector<int> match;   // detection -> truth index or -1
//   int tp = MatchOneToOne(detections_xy, truth_xy, 1.0, &match);
//
// Per frame: detections matched one-to-one to *visible* people within 1.0 m
// on the floor plane are TP, unmatched detections FP, unmatched visible
// people FN, and a frame with no visible person and no detection is a TN. A
// person is visible in a frame when at least 200 of its labelled pixels have
// a valid depth within the sensor's range.
#ifndef FLOORWATCH_CORE_EVAL_MATCHING_H_
#define FLOORWATCH_CORE_EVAL_MATCHING_H_

#include <cstdint>
#include <map>
#include <vector>

#include <Eigen/Core>

#include "core/classify/svm.h"
#include "core/geometry/types.h"
#include "core/io/text_formats.h"

namespace floorwatch {

// Maximum-cardinality one-to-one matching of detections to truths where a
// pair may match only when closer than or equal to `max_distance` (metres, on
// the floor plane). Among maximum matchings the one found by augmenting
// paths from the nearest candidates first is returned. `det_to_truth`, when
// given, receives for each detection its truth index or -1. Returns the
// number of matched pairs.
int MatchOneToOne(const std::vector<Eigen::Vector2d>& detections,
                  const std::vector<Eigen::Vector2d>& truths, double max_distance,
                  std::vector<int>* det_to_truth = nullptr);

struct VisibilityOptions {
  int min_pixels = 200;        // labelled pixels with a valid return
  double min_range_m = 0.5;    // the sensor's range (Kinect v2)
  double max_range_m = 4.5;
};

// The ids of the people visible in a frame: labels from the frame's label
// image or its cloud's `label` field. Range is the point's distance from
// the camera. Empty when the frame has no labels.
std::vector<int> VisiblePeople(const PointCloud& camera_cloud, const VisibilityOptions& options = {});

// The same with each visible person's count of valid in-range pixels, by id.
std::vector<std::pair<int, int>> VisiblePeopleWithPixels(const PointCloud& camera_cloud,
                                                         const VisibilityOptions& options = {});

// Where a person's counted pixels (valid, in range) lie in an organised
// cloud's image: columns u0..u1 and rows v0..v1, inclusive; and which of
// the image's edges they touch (within `margin` pixels), for telling a
// view cut by the image from a whole one.
struct ImageBox {
  int u0 = -1, v0 = -1, u1 = -1, v1 = -1;  // -1 when the cloud is not organised or has none
  bool left = false, right = false, top = false, bottom = false;
};
ImageBox PersonImageBox(const PointCloud& camera_cloud, int id, const VisibilityOptions& options = {},
                        int margin = 2);

// Detection counts with accuracy, precision, recall and F0.5 (the paper's
// formulas; see CvMetrics::Finish).
using DetectionMetrics = CvMetrics;

// Adds one frame to `metrics`: detections (map-frame x, y) against the
// visible people's ground-truth locations.
void ScoreFrame(const std::vector<Eigen::Vector2d>& detections,
                const std::vector<Eigen::Vector2d>& visible_people, double max_distance,
                DetectionMetrics* metrics);

// After a whole patrol: validated people against every person of
// people.txt. TP = matched people, FP = unmatched validated people, P = all.
// Beyond the paper's table: with `frames_visible` (per person of `people`,
// the frames of the patrol in which the person was visible), p_seen counts
// the people visible in at least `min_frames` frames and tp_seen those of
// them matched (the same one-to-one matching as TP); without it both stay 0.
struct MultiViewScore {
  int p = 0;
  int tp = 0;
  int fp = 0;
  int p_seen = 0;
  int tp_seen = 0;
};
MultiViewScore ScorePatrol(const std::vector<Eigen::Vector2d>& validated,
                           const std::vector<PersonLocation>& people, double max_distance = 1.0,
                           const std::vector<int>* frames_visible = nullptr, int min_frames = 1);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_EVAL_MATCHING_H_

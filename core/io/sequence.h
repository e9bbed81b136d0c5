// A floorwatch sequence on disk (../shared/docs/dataset-format.md) and a
// dataset (a folder of sequences, or one sequence).
//
//   FW_ASSIGN_OR_RETURN(Sequence seq, Sequence::Open("data/lab_b_patrol_1"));
//   for (size_t i = 0; i < seq.size(); ++i) {
//     FW_ASSIGN_OR_RETURN(Frame frame, seq.LoadFrame(i));
//     ...
//   }
#ifndef FLOORWATCH_CORE_IO_SEQUENCE_H_
#define FLOORWATCH_CORE_IO_SEQUENCE_H_

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geometry/types.h"
#include "core/io/map_io.h"
#include "core/io/text_formats.h"

namespace floorwatch {

class Sequence {
 public:
  // Reads sequence.yaml, depth.txt and, where present, poses.txt,
  // people.txt and the map. Frame files are read lazily by LoadFrame. A
  // patrol without poses.txt is INVALID_ARGUMENT; so is a poses.txt that has
  // no pose for some frame (within 1 ms).
  static absl::StatusOr<Sequence> Open(const std::string& dir);

  const std::string& dir() const { return dir_; }
  const SequenceInfo& info() const { return info_; }
  size_t size() const { return frames_.size(); }
  const std::vector<FrameEntry>& frames() const { return frames_; }
  const std::vector<TimedPose>& poses() const { return poses_; }
  const std::vector<PersonLocation>& people() const { return people_; }
  const std::optional<OccupancyMap>& map() const { return map_; }

  // The i-th frame with its pose (when poses.txt exists) and labels (from
  // labels/<stem>.png for depth PNGs, the `label` field for PCDs). The image
  // must match the camera size: INVALID_ARGUMENT otherwise. NOT_FOUND for a
  // missing frame file, DATA_LOSS for a truncated one.
  absl::StatusOr<Frame> LoadFrame(size_t i) const;

 private:
  std::string dir_;
  SequenceInfo info_;
  std::vector<FrameEntry> frames_;
  std::vector<TimedPose> poses_;
  std::vector<PersonLocation> people_;
  std::optional<OccupancyMap> map_;
};

// The sequences of a dataset folder: the folder itself when it has a
// sequence.yaml, else its immediate sub-folders that have one (sorted by
// name). NOT_FOUND when there are none.
absl::StatusOr<std::vector<std::string>> FindSequences(const std::string& dataset_dir);

// Writes a sequence incrementally: depth PNGs (and label PNGs) in depth/ and
// labels/, then depth.txt, poses.txt and people.txt on Finish().
class SequenceWriter {
 public:
  // Creates `dir` (and parents) and writes sequence.yaml.
  static absl::StatusOr<SequenceWriter> Create(const std::string& dir, const SequenceInfo& info);

  // Appends a frame: its depth image (required, size = the camera's),
  // optional labels, optional pose.
  absl::Status AddFrame(double timestamp, const DepthImage& depth, const LabelImage* labels,
                        const Pose* T_map_camera);
  // Appends a cloud frame (clouds/NNNNNN.pcd).
  absl::Status AddCloudFrame(double timestamp, const PointCloud& cloud, const Pose* T_map_camera);
  void SetPeople(std::vector<PersonLocation> people) { people_ = std::move(people); }
  // Writes the map as map.yaml + map.pgm; call before Finish().
  absl::Status WriteMap(const OccupancyMap& map);
  absl::Status Finish();

  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  SequenceInfo info_;
  std::vector<FrameEntry> frames_;
  std::vector<TimedPose> poses_;
  std::vector<PersonLocation> people_;
};

// Creates a folder and its parents; INTERNAL/PERMISSION_DENIED on failure.
absl::Status MakeDirs(const std::string& dir);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_IO_SEQUENCE_H_

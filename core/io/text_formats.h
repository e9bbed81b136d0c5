// Readers and writers of the text files of a floorwatch sequence
// (../shared/docs/dataset-format.md): sequence.yaml, depth.txt, poses.txt
// (TUM trajectory) and people.txt.
//
// Every reader returns INVALID_ARGUMENT naming the file and line for
// malformed content and NOT_FOUND when the file cannot be opened.
//
//   FW_ASSIGN_OR_RETURN(SequenceInfo info, ReadSequenceYaml(dir + "/sequence.yaml"));
//   FW_ASSIGN_OR_RETURN(std::vector<FrameEntry> frames, ReadDepthList(dir + "/depth.txt"));
#ifndef FLOORWATCH_CORE_IO_TEXT_FORMATS_H_
#define FLOORWATCH_CORE_IO_TEXT_FORMATS_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/geometry/types.h"

namespace floorwatch {

inline constexpr char kSequenceFormat[] = "floorwatch-sequence/1";

enum class SequenceKind { kStatic, kPatrol };
const char* SequenceKindName(SequenceKind kind);

// The contents of sequence.yaml.
struct SequenceInfo {
  std::string name;
  SequenceKind kind = SequenceKind::kStatic;
  CameraIntrinsics camera;
  double depth_scale = 0.001;  // metres per depth unit
  std::string map;             // relative to the sequence folder; empty = none
};

// Strict: `format` must be floorwatch-sequence/1, `camera` complete and
// valid, `depth_scale` finite and positive; an unknown key is an error.
absl::StatusOr<SequenceInfo> ReadSequenceYaml(const std::string& path);
absl::StatusOr<SequenceInfo> ParseSequenceYaml(const std::string& text, const std::string& source);
absl::Status WriteSequenceYaml(const std::string& path, const SequenceInfo& info);

// A line of depth.txt: timestamp (seconds, sensor clock) and the frame file
// relative to the sequence folder.
struct FrameEntry {
  double timestamp = 0.0;
  std::string path;
};
// Timestamps must be finite and strictly increasing.
absl::StatusOr<std::vector<FrameEntry>> ReadDepthList(const std::string& path);
absl::Status WriteDepthList(const std::string& path, const std::vector<FrameEntry>& frames);

// A line of poses.txt: `timestamp tx ty tz qx qy qz qw`, T_map_camera.
struct TimedPose {
  double timestamp = 0.0;
  Pose T_map_camera = Pose::Identity();
};
// Quaternions must be unit within 1e-3 (then normalised); timestamps
// strictly increasing.
absl::StatusOr<std::vector<TimedPose>> ReadPoses(const std::string& path);
absl::Status WritePoses(const std::string& path, const std::vector<TimedPose>& poses);

// The pose in `poses` (sorted) whose timestamp is within `tolerance_s` of
// `timestamp`, or nullptr.
const TimedPose* FindPose(const std::vector<TimedPose>& poses, double timestamp,
                          double tolerance_s = 1e-3);

// A line of people.txt: fallen person `id` lies at (x, y) in the map frame.
struct PersonLocation {
  int id = 0;
  double x = 0.0;
  double y = 0.0;
};
// Ids must be positive and unique.
absl::StatusOr<std::vector<PersonLocation>> ReadPeople(const std::string& path);
absl::Status WritePeople(const std::string& path, const std::vector<PersonLocation>& people);

// Reads a whole file; NOT_FOUND when it cannot be opened.
absl::StatusOr<std::string> ReadFileToString(const std::string& path);
// Writes atomically (temporary file + rename); INTERNAL/PERMISSION_DENIED on failure.
absl::Status WriteStringToFile(const std::string& path, const std::string& contents);

}  // namespace floorwatch

#endif  // FLOORWATCH_CORE_IO_TEXT_FORMATS_H_

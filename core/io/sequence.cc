#include "core/io/sequence.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/match.h"
#include "core/common/status_macros.h"
#include "core/io/image_io.h"
#include "core/io/pcd_io.h"

namespace floorwatch {
namespace fs = std::filesystem;

absl::Status MakeDirs(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return absl::PermissionDeniedError(absl::StrCat(dir, ": cannot create (", ec.message(), ")"));
  return absl::OkStatus();
}

absl::StatusOr<Sequence> Sequence::Open(const std::string& dir) {
  Sequence seq;
  seq.dir_ = dir;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return absl::NotFoundError(absl::StrCat(dir, ": not a folder"));
  // A folder (or a device) where a text file belongs reads as empty; say so.
  for (const char* name : {"sequence.yaml", "depth.txt", "poses.txt", "people.txt"}) {
    const fs::path p = fs::path(dir) / name;
    if (fs::exists(p, ec) && !fs::is_regular_file(p, ec)) {
      return absl::InvalidArgumentError(absl::StrCat(p.string(), ": not a regular file"));
    }
  }
  FW_ASSIGN_OR_RETURN(seq.info_, ReadSequenceYaml(dir + "/sequence.yaml"));
  FW_ASSIGN_OR_RETURN(seq.frames_, ReadDepthList(dir + "/depth.txt"));
  const std::string poses_path = dir + "/poses.txt";
  if (fs::exists(poses_path, ec)) {
    FW_ASSIGN_OR_RETURN(seq.poses_, ReadPoses(poses_path));
    for (const FrameEntry& f : seq.frames_) {
      if (FindPose(seq.poses_, f.timestamp) == nullptr) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s: no pose within 1 ms of frame %s at t=%.6f", poses_path, f.path, f.timestamp));
      }
    }
  } else if (seq.info_.kind == SequenceKind::kPatrol) {
    return absl::InvalidArgumentError(absl::StrCat(dir, ": a patrol sequence needs poses.txt"));
  }
  const std::string people_path = dir + "/people.txt";
  if (fs::exists(people_path, ec)) {
    FW_ASSIGN_OR_RETURN(seq.people_, ReadPeople(people_path));
  }
  if (!seq.info_.map.empty()) {
    auto map = LoadMapYaml(dir + "/" + seq.info_.map);
    if (!map.ok()) return map.status();
    seq.map_ = std::move(*map);
  }
  return seq;
}

absl::StatusOr<Frame> Sequence::LoadFrame(size_t i) const {
  if (i >= frames_.size()) {
    return absl::OutOfRangeError(absl::StrCat(dir_, ": frame ", i, " of ", frames_.size()));
  }
  const FrameEntry& entry = frames_[i];
  const std::string path = dir_ + "/" + entry.path;
  Frame frame;
  frame.timestamp = entry.timestamp;
  frame.source = path;
  if (!poses_.empty()) {
    if (const TimedPose* p = FindPose(poses_, entry.timestamp)) frame.T_map_camera = p->T_map_camera;
  }
  const CameraIntrinsics& cam = info_.camera;
  if (absl::EndsWithIgnoreCase(entry.path, ".pcd")) {
    FW_ASSIGN_OR_RETURN(PointCloud cloud, ReadPcd(path));
    // An organised cloud need not match the camera (it carries XYZ, and the
    // single-view stages use its own rows and columns); the multi-view
    // analyser, which projects into the camera's image, refuses one that
    // does not (MakeCameraView), and unorganised clouds alike.
    frame.cloud = std::move(cloud);
    return frame;
  }
  std::error_code ec;
  if (!fs::exists(path, ec)) return absl::NotFoundError(absl::StrCat(path, ": frame file missing"));
  FW_ASSIGN_OR_RETURN(RasterImage img, ReadGray16Png(path));
  if (img.width != cam.width || img.height != cam.height) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": image is ", img.width, "x", img.height,
                                                   " but the camera is ", cam.width, "x", cam.height));
  }
  DepthImage depth;
  depth.intrinsics = cam;
  depth.depth_scale = info_.depth_scale;
  depth.data = std::move(img.samples);
  frame.depth = std::move(depth);
  // labels/<stem>.png beside depth/<stem>.png
  const fs::path stem = fs::path(entry.path).stem();
  const std::string label_path = dir_ + "/labels/" + stem.string() + ".png";
  if (fs::exists(label_path, ec)) {
    FW_ASSIGN_OR_RETURN(RasterImage lab, ReadPng(label_path));
    if (lab.channels != 1 || lab.width != cam.width || lab.height != cam.height) {
      return absl::InvalidArgumentError(
          absl::StrCat(label_path, ": a label image must be single channel and ", cam.width, "x",
                       cam.height));
    }
    LabelImage labels;
    labels.width = lab.width;
    labels.height = lab.height;
    labels.data = std::move(lab.samples);
    frame.labels = std::move(labels);
    frame.labels_source = label_path;
  } else if (fs::is_directory(dir_ + "/labels", ec)) {
    // A labelled sequence labels every frame: a frame without its label
    // image would be scored as one without people.
    return absl::NotFoundError(
        absl::StrCat(label_path, ": missing (the sequence has labels/ for its other frames)"));
  }
  return frame;
}

absl::StatusOr<std::vector<std::string>> FindSequences(const std::string& dataset_dir) {
  std::error_code ec;
  if (fs::exists(fs::path(dataset_dir) / "sequence.yaml", ec)) return std::vector<std::string>{dataset_dir};
  if (!fs::is_directory(dataset_dir, ec)) {
    return absl::NotFoundError(absl::StrCat(dataset_dir, ": not a folder"));
  }
  std::vector<std::string> out;
  // error_code overloads throughout: an entry that cannot be followed (a
  // symlink loop, a dangling link, no permission) is skipped, not thrown.
  for (const auto& entry : fs::directory_iterator(dataset_dir, ec)) {
    std::error_code entry_ec;
    if (entry.is_directory(entry_ec) && fs::exists(entry.path() / "sequence.yaml", entry_ec)) {
      out.push_back(entry.path().string());
    }
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) {
    return absl::NotFoundError(absl::StrCat(dataset_dir, ": no sequence (no sequence.yaml in it or its sub-folders)"));
  }
  return out;
}

absl::StatusOr<SequenceWriter> SequenceWriter::Create(const std::string& dir, const SequenceInfo& info) {
  FW_RETURN_IF_ERROR(info.camera.Validate());
  FW_RETURN_IF_ERROR(MakeDirs(dir));
  SequenceWriter w;
  w.dir_ = dir;
  w.info_ = info;
  FW_RETURN_IF_ERROR(WriteSequenceYaml(dir + "/sequence.yaml", info));
  return w;
}

absl::Status SequenceWriter::AddFrame(double timestamp, const DepthImage& depth,
                                      const LabelImage* labels, const Pose* T_map_camera) {
  if (depth.width() != info_.camera.width || depth.height() != info_.camera.height ||
      depth.data.size() != static_cast<size_t>(depth.width()) * depth.height()) {
    return absl::InvalidArgumentError("SequenceWriter: depth image does not match the camera");
  }
  if (!frames_.empty() && timestamp <= frames_.back().timestamp) {
    return absl::InvalidArgumentError("SequenceWriter: timestamps must increase");
  }
  const std::string name = absl::StrFormat("%06d", frames_.size());
  if (frames_.empty()) {
    FW_RETURN_IF_ERROR(MakeDirs(dir_ + "/depth"));
    if (labels) FW_RETURN_IF_ERROR(MakeDirs(dir_ + "/labels"));
  }
  RasterImage img;
  img.width = depth.width();
  img.height = depth.height();
  img.bit_depth = 16;
  img.max_value = 65535;
  img.samples = depth.data;
  FW_RETURN_IF_ERROR(WritePng(dir_ + "/depth/" + name + ".png", img));
  if (labels) {
    RasterImage lab;
    lab.width = labels->width;
    lab.height = labels->height;
    lab.bit_depth = 16;
    lab.max_value = 65535;
    lab.samples = labels->data;
    FW_RETURN_IF_ERROR(MakeDirs(dir_ + "/labels"));
    FW_RETURN_IF_ERROR(WritePng(dir_ + "/labels/" + name + ".png", lab));
  }
  frames_.push_back({timestamp, "depth/" + name + ".png"});
  if (T_map_camera) poses_.push_back({timestamp, *T_map_camera});
  return absl::OkStatus();
}

absl::Status SequenceWriter::AddCloudFrame(double timestamp, const PointCloud& cloud,
                                           const Pose* T_map_camera) {
  if (!frames_.empty() && timestamp <= frames_.back().timestamp) {
    return absl::InvalidArgumentError("SequenceWriter: timestamps must increase");
  }
  const std::string name = absl::StrFormat("%06d", frames_.size());
  FW_RETURN_IF_ERROR(MakeDirs(dir_ + "/clouds"));
  FW_RETURN_IF_ERROR(WritePcd(dir_ + "/clouds/" + name + ".pcd", cloud));
  frames_.push_back({timestamp, "clouds/" + name + ".pcd"});
  if (T_map_camera) poses_.push_back({timestamp, *T_map_camera});
  return absl::OkStatus();
}

absl::Status SequenceWriter::WriteMap(const OccupancyMap& map) {
  FW_RETURN_IF_ERROR(SaveMapTrinary(dir_ + "/map.yaml", map));
  info_.map = "map.yaml";
  return WriteSequenceYaml(dir_ + "/sequence.yaml", info_);
}

absl::Status SequenceWriter::Finish() {
  FW_RETURN_IF_ERROR(WriteDepthList(dir_ + "/depth.txt", frames_));
  if (!poses_.empty()) FW_RETURN_IF_ERROR(WritePoses(dir_ + "/poses.txt", poses_));
  if (!people_.empty() || info_.kind == SequenceKind::kPatrol) {
    FW_RETURN_IF_ERROR(WritePeople(dir_ + "/people.txt", people_));
  }
  return absl::OkStatus();
}

}  // namespace floorwatch

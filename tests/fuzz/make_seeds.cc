// Writes the seed corpus of every fuzz target into CORPUS_DIR/<target>/
// (seed-* files; inputs a campaign keeps are added beside them by hand):
// small valid files of each format, made by the project's own writers and
// PCL's, so that the seeds follow the formats as the code does.
//   build/tests/fuzz/fuzz_make_seeds tests/fuzz/corpus
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <grpcpp/grpcpp.h>

#include "absl/strings/str_cat.h"
#include "core/features/feature_defs.h"
#include "core/io/image_io.h"
#include "floorwatch/v1/detector.pb.h"
#include "server/convert.h"
#include "tests/fuzz/fuzz_util.h"
#include "tests/server/server_test_util.h"

namespace {

std::string g_root;

std::string Dir(const std::string& target) {
  const std::string d = g_root + "/" + target;
  std::filesystem::create_directories(d);
  return d;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void Write(const std::string& target, const std::string& name, const std::string& bytes) {
  const std::string path = Dir(target) + "/seed-" + name;
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  if (!out) {
    std::fprintf(stderr, "%s: cannot write\n", path.c_str());
    std::exit(1);
  }
  std::printf("%s (%zu bytes)\n", path.c_str(), bytes.size());
}

std::string Selected(char selector, const std::string& body) { return std::string(1, selector) + body; }

floorwatch::v1::DetectFrameRequest Request(const floorwatch::Frame& frame,
                                           const floorwatch::CameraIntrinsics& k) {
  floorwatch::v1::DetectFrameRequest request;
  floorwatch::server::IntrinsicsToProto(k, request.mutable_intrinsics());
  floorwatch::server::FrameToProto(frame, request.mutable_frame());
  return request;
}

void FrameSeeds() {
  const floorwatch::Frame depth = floorwatch::fuzz::SyntheticFrame(128, 106);
  auto request = Request(depth, depth.depth->intrinsics);
  request.set_depth_scale(0.001);
  Write("frame_request", "depth-128x106", request.SerializeAsString());
  request.mutable_frame()->set_want_patches(true);
  Write("frame_request", "depth-128x106-patches", request.SerializeAsString());
  request.mutable_frame()->clear_pose();
  request.mutable_frame()->set_want_patches(false);
  Write("frame_request", "depth-128x106-no-pose", request.SerializeAsString());
  const floorwatch::Frame cloud = floorwatch::fuzz::SyntheticCloudFrame(64, 53);
  Write("frame_request", "cloud-64x53",
        Request(cloud, floorwatch::fuzz::SyntheticFrame(64, 53).depth->intrinsics).SerializeAsString());
}

void SequenceSeeds() {
  Write("sequence_files", "sequence-yaml",
        Selected(0, "format: floorwatch-sequence/1\nname: lab_b_patrol_1\nkind: patrol\n"
                    "camera: {width: 512, height: 424, fx: 365.5, fy: 365.5, cx: 254.9, cy: 205.4}\n"
                    "depth_scale: 0.001\nmap: map.yaml\n"));
  Write("sequence_files", "depth-txt",
        Selected(1, "# timestamp path\n0.000000 depth/000000.png\n0.066667 depth/000001.png\n"
                    "0.133333 clouds/000002.pcd\n"));
  Write("sequence_files", "poses-txt",
        Selected(2, "# timestamp tx ty tz qx qy qz qw\n0.000000 1.0 2.0 0.9 -0.5 0.5 -0.5 0.5\n"
                    "0.066667 1.01 2.0 0.9 -0.521474 0.516085 -0.482969 0.477977\n"));
  Write("sequence_files", "people-txt", Selected(3, "# id x y\n1 2.5 -0.3\n2 4.0 1.25\n"));
}

floorwatch::RasterImage Gradient(int w, int h, int bit_depth) {
  floorwatch::RasterImage img;
  img.width = w;
  img.height = h;
  img.bit_depth = bit_depth;
  img.max_value = bit_depth == 16 ? 65535 : 255;
  img.samples.resize(static_cast<size_t>(w) * h);
  for (size_t i = 0; i < img.samples.size(); ++i) {
    img.samples[i] = static_cast<uint16_t>(bit_depth == 16 ? 500 + 37 * i : (i * 13) % 256);
  }
  return img;
}

void ImageAndMapSeeds() {
  const std::string tmp = floorwatch::fuzz::ScratchDir();
  auto check = [](const absl::Status& s) {
    if (!s.ok()) {
      std::fprintf(stderr, "%s\n", std::string(s.message()).c_str());
      std::exit(1);
    }
  };
  check(floorwatch::WritePng(tmp + "/d16.png", Gradient(8, 6, 16)));
  check(floorwatch::WritePng(tmp + "/g8.png", Gradient(8, 6, 8)));
  check(floorwatch::WritePgm(tmp + "/g8.pgm", Gradient(8, 6, 8)));
  Write("image", "depth16.png", ReadAll(tmp + "/d16.png"));
  Write("image", "gray8.png", ReadAll(tmp + "/g8.png"));
  Write("image", "gray8.pgm", ReadAll(tmp + "/g8.pgm"));
  Write("image", "ascii.pgm", "P2\n# a comment\n3 2\n255\n0 128 255\n205 254 0\n");
  const std::string yaml_pgm =
      "image: map.pgm\nresolution: 0.05\norigin: [-1.0, -2.0, 0.0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  Write("map_files", "trinary-pgm", yaml_pgm + std::string(1, '\0') + ReadAll(tmp + "/g8.pgm"));
  Write("map_files", "scale-png",
        "image: map.png\nmode: scale\nresolution: 0.1\norigin: [0, 0, 0.5]\nnegate: 1\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.25\n" + std::string(1, '\0') + ReadAll(tmp + "/g8.png"));
}

void PcdSeeds() {
  pcl::PointCloud<pcl::PointXYZL> cloud;
  cloud.width = 4;
  cloud.height = 3;
  cloud.resize(12);
  for (int i = 0; i < 12; ++i) {
    cloud[i].x = 0.1f * (i % 4);
    cloud[i].y = 0.1f * (i / 4);
    cloud[i].z = 2.0f + 0.01f * i;
    cloud[i].label = i % 3;
  }
  cloud[5].x = cloud[5].y = cloud[5].z = std::numeric_limits<float>::quiet_NaN();
  const std::string tmp = floorwatch::fuzz::ScratchDir();
  pcl::PCDWriter writer;
  if (writer.writeASCII(tmp + "/a.pcd", cloud) != 0 || writer.writeBinary(tmp + "/b.pcd", cloud) != 0 ||
      writer.writeBinaryCompressed(tmp + "/c.pcd", cloud) != 0) {
    std::fprintf(stderr, "PCDWriter failed\n");
    std::exit(1);
  }
  Write("pcd", "ascii.pcd", ReadAll(tmp + "/a.pcd"));
  Write("pcd", "binary.pcd", ReadAll(tmp + "/b.pcd"));
  Write("pcd", "binary_compressed.pcd", ReadAll(tmp + "/c.pcd"));
}

void ModelSeeds() {
  Write("model_files", "patch-svm", Selected(0, floorwatch::fuzz::TinyPatchModel()));
  Write("model_files", "patch-scale", Selected(1, floorwatch::fuzz::TinyPatchScale()));
  Write("model_files", "metadata-yaml",
        Selected(2, absl::StrCat("feature_version: ", floorwatch::kFeatureVersion,
                                 "\npatch_threshold: 0.1\ncluster_threshold: -0.2\n"
                                 "detector:\n  classifier: {min_positive_neighbours: 3}\n")));
}

void OptionSeeds() {
  Write("options", "detector",
        Selected(0, "preprocess: {max_range_m: 6.0}\nsupervoxels: {voxel_resolution_m: 0.06, seed_resolution_m: 0.12}\n"
                    "classifier: {min_positive_neighbours: 5, neighbour_radius_m: 0.5}\n"));
  std::string records;
  for (int i = 0; i < 12; ++i) {
    const float v[4] = {2.0f + 0.05f * (i % 3), -0.3f, 0.2f, 0.8f};
    records.append(reinterpret_cast<const char*>(v), sizeof v);
  }
  Write("options", "fusion",
        Selected(1, std::string("linkage_distance_m: 1.0\nmin_frequency_hz: 1.0\nmin_detections: 5\n") +
                        std::string(1, '\0') + records));
  Write("options", "map-verification", Selected(2, "footprint_max_bad_fraction: 0.3\n"));
  Write("options", "server-config",
        Selected(3, "listen_address: 127.0.0.1:0\nworkers: 2\nsites:\n  - {id: home, map: map.yaml}\n"
                    "fusion: {min_detections: 5}\n"));
}

std::string Record(uint8_t op, const std::string& payload) {
  std::string r(1, static_cast<char>(op));
  r.push_back(static_cast<char>(payload.size() & 0xff));
  r.push_back(static_cast<char>(payload.size() >> 8));
  return r + payload;
}

std::string U16Pair(unsigned a, unsigned b) {
  return std::string({static_cast<char>(a & 0xff), static_cast<char>(a >> 8), static_cast<char>(b & 0xff),
                      static_cast<char>(b >> 8)});
}

void PatrolSeeds() {
  // A start and a person seen in 12 frames 0.1 s apart (the test config
  // validates after 3 detections), then one the map rejects.
  std::string s = Record(2, "");
  for (unsigned i = 0; i < 12; ++i) s += Record(1, U16Pair(100 * i, 1500));
  s += Record(1, U16Pair(1300, 4500));
  Write("patrol_stream", "start-and-frames", s);
  // The same as serialized requests, for mutations of their fields.
  floorwatch::v1::PatrolRequest start;
  *start.mutable_start() = floorwatch::testing::TestStart("robot-seed");
  std::string p = Record(0, start.SerializeAsString());
  for (int i = 0; i < 4; ++i) p += Record(0, floorwatch::testing::TestFrame(0.2 * i, 1500).SerializeAsString());
  Write("patrol_stream", "serialized", p);
  // A frame before any start, then a second start.
  Write("patrol_stream", "out-of-order", Record(1, U16Pair(0, 1500)) + Record(2, "") + Record(2, "") +
                                             Record(1, U16Pair(50, 1500)) + Record(1, U16Pair(40, 1500)));
}

void AlertRequestSeeds() {
  namespace v1 = floorwatch::v1;
  // Watch from the start, from a sequence far beyond the log, and one site.
  v1::WatchAlertsRequest all;
  v1::WatchAlertsRequest beyond;
  beyond.set_after_sequence(1000000);
  v1::WatchAlertsRequest home;
  home.set_site_id("home");
  Write("alert_requests", "watch", Record(0, all.SerializeAsString()) + Record(0, beyond.SerializeAsString()) +
                                       Record(0, home.SerializeAsString()));
  // List: everything, one site, an unknown site, the active ones, a window.
  v1::ListAlertsRequest list;
  std::string l = Record(1, list.SerializeAsString());
  list.set_site_id("home");
  l += Record(1, list.SerializeAsString());
  list.set_site_id("nowhere");
  l += Record(1, list.SerializeAsString());
  list.Clear();
  list.set_only_active(true);
  l += Record(1, list.SerializeAsString());
  list.Clear();
  list.set_recent_s(60);
  l += Record(1, list.SerializeAsString());
  Write("alert_requests", "list", l);
  // Resolve: an unknown id, then the first alert, then it again.
  v1::ResolveAlertRequest unknown;
  unknown.set_alert_id("home-1/0/1");
  unknown.set_resolved_by("fuzz");
  Write("alert_requests", "resolve", Record(2, unknown.SerializeAsString()) + Record(3, "carer") +
                                         Record(3, "carer") + Record(0, all.SerializeAsString()));
}

void ClientSeeds() {
  namespace v1 = floorwatch::v1;
  auto position = [](v1::Vector3* p, double x, double y) {
    p->set_x(x);
    p->set_y(y);
  };
  // stream: started, three frames (a detection, one the map rejects, an
  // alert), the end of the patrol, then the site's alerts.
  v1::PatrolResponse started;
  started.mutable_started()->set_session_id("s-1");
  started.mutable_started()->set_detector("supervoxel");
  started.mutable_started()->set_max_fps(30);
  std::string stream = Record(0, started.SerializeAsString());
  for (int i = 0; i < 3; ++i) {
    v1::PatrolResponse r;
    v1::FrameResult* f = r.mutable_frame();
    f->set_timestamp_s(0.1 * i);
    v1::Detection* d = f->add_kept();
    position(d->mutable_centroid(), 1.0 + 0.1 * i, 0.5);
    d->set_score(0.8);
    if (i == 1) {
      v1::Detection* m = f->add_map_rejected();
      position(m->mutable_centroid(), -1.0, 1.0);
      m->set_map_reason("occupied");
    }
    if (i == 2) {
      v1::AlertEvent* e = f->add_alerts();
      e->set_type(v1::AlertEvent::CONFIRMED);
      e->set_alert_id("alert-1");
      e->set_sequence(1);
      position(e->mutable_position(), 1.1, 0.5);
      v1::ValidatedPerson* p = f->add_people();
      p->set_alert_id("alert-1");
      position(p->mutable_position(), 1.1, 0.5);
      p->set_num_detections(3);
    }
    f->add_diagnostics("a server note");
    stream += Record(0, r.SerializeAsString());
  }
  v1::ListAlertsResponse list;
  v1::Alert* a = list.add_alerts();
  a->set_alert_id("alert-1");
  a->set_active(true);
  position(a->mutable_position(), 1.1, 0.5);
  a->set_num_detections(3);
  list.set_last_sequence(1);
  stream += Record(3, list.SerializeAsString());
  Write("client_replies", "stream", Selected(0, stream));
  // watch: two events, a redelivery, an UNAVAILABLE drop, then one more.
  std::string watch;
  for (uint64_t seq : {1, 2, 2}) {
    v1::AlertEvent e;
    e.set_type(seq == 1 ? v1::AlertEvent::CONFIRMED : v1::AlertEvent::CLEARED);
    e.set_sequence(seq);
    e.set_alert_id("alert-1");
    e.set_site_id("home");
    position(e.mutable_position(), 2.0, -0.5);
    watch += Record(1, e.SerializeAsString());
  }
  watch += Record(5, std::string(1, static_cast<char>(grpc::StatusCode::UNAVAILABLE)) + "dropped");
  Write("client_replies", "watch", Selected(1, watch));
  // status: the server's info, then its alerts.
  v1::ServerInfo info;
  info.set_version("0.1.0");
  info.set_serving(true);
  info.set_max_fps(15);
  v1::SiteInfo* site = info.add_sites();
  site->set_site_id("home");
  site->set_width(80);
  site->set_height(80);
  site->set_resolution_m(0.05);
  info.mutable_counters()->set_alerts_unlogged(1);
  Write("client_replies", "status", Selected(2, Record(2, info.SerializeAsString()) + Record(3, list.SerializeAsString())));
  // resolve: the resolved alert and its event.
  v1::ResolveAlertResponse resolved;
  resolved.mutable_alert()->set_alert_id("alert-1");
  resolved.mutable_alert()->set_resolved_by("fuzz");
  resolved.mutable_event()->set_sequence(3);
  Write("client_replies", "resolve", Selected(3, Record(4, resolved.SerializeAsString())));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
    return 2;
  }
  g_root = argv[1];
  FrameSeeds();
  SequenceSeeds();
  ImageAndMapSeeds();
  PcdSeeds();
  ModelSeeds();
  OptionSeeds();
  PatrolSeeds();
  AlertRequestSeeds();
  ClientSeeds();
  return 0;
}

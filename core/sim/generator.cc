#include "core/sim/generator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <tuple>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include "absl/status/status.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "core/common/status_macros.h"
#include "core/io/image_io.h"
#include "core/io/sequence.h"
#include "core/sim/patrol.h"
#include "core/sim/preview.h"
#include "core/sim/random.h"
#include "core/sim/renderer.h"
#include "core/sim/sensor.h"

namespace floorwatch::sim {
namespace {

double NowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Mount {
  double height_m, pitch_deg, roll_deg, noise_scale;
  double correlated_sigma_1m_mm;
  int correlated_cell_px;
  double lateral_smoothing_px;
  double sigma_exponent, incidence_exponent;
};

Mount DrawMount(const v1::SimOptions& o, Rng* rng) {
  const auto& s = o.sensor();
  Mount m;
  m.height_m = s.height_m() + rng->Uniform(-1, 1) * s.height_jitter_m();
  m.pitch_deg = s.pitch_deg() + rng->Uniform(-1, 1) * s.pitch_jitter_deg();
  m.roll_deg = s.roll_deg();
  m.noise_scale = 1.0 + rng->Uniform(-1, 1) * o.noise().noise_scale_jitter();
  const CorrelatedError corr = DrawCorrelatedError(o.noise(), rng);
  m.correlated_sigma_1m_mm = corr.sigma_1m_mm;
  m.correlated_cell_px = corr.cell_px;
  m.lateral_smoothing_px = corr.lateral_smoothing_px;
  m.sigma_exponent = corr.sigma_exponent;
  m.incidence_exponent = corr.incidence_exponent;
  return m;
}

// Every number of the options finite, every *_probability and *_fraction
// in [0, 1]: a NaN or infinite pitch, height or rocking sigma aborted in
// Embree's ray check, an infinite map resolution in std::bad_alloc, a NaN
// turn rate or robot radius passed the range checks below (NaN compares
// false) and a probability of 5 was taken as always.
absl::Status CheckNumbers(const google::protobuf::Message& m, const std::string& prefix) {
  const google::protobuf::Descriptor* d = m.GetDescriptor();
  const google::protobuf::Reflection* r = m.GetReflection();
  for (int i = 0; i < d->field_count(); ++i) {
    const google::protobuf::FieldDescriptor* f = d->field(i);
    if (f->is_repeated()) continue;
    const std::string name = prefix + f->name();
    if (f->cpp_type() == google::protobuf::FieldDescriptor::CPPTYPE_MESSAGE) {
      FW_RETURN_IF_ERROR(CheckNumbers(r->GetMessage(m, f), name + "."));
    } else if (f->cpp_type() == google::protobuf::FieldDescriptor::CPPTYPE_DOUBLE) {
      const double v = r->GetDouble(m, f);
      if (!std::isfinite(v)) {
        return absl::InvalidArgumentError(absl::StrCat("sim option ", name, " = ", v, ": must be finite"));
      }
      if ((absl::EndsWith(f->name(), "_probability") || absl::EndsWith(f->name(), "_fraction")) &&
          !(v >= 0 && v <= 1)) {
        return absl::InvalidArgumentError(absl::StrCat("sim option ", name, " = ", v, ": must be in [0, 1]"));
      }
    }
  }
  return absl::OkStatus();
}

absl::Status ValidateOptions(const v1::SimOptions& o) {
  FW_RETURN_IF_ERROR(CheckNumbers(o, ""));
  const auto& s = o.sensor();
  const CameraIntrinsics k{s.width(), s.height(), s.fx(), s.fy(), s.cx(), s.cy()};
  FW_RETURN_IF_ERROR(Annotate(k.Validate(), "sensor"));
  if (s.height_m() <= 0.05 || s.height_m() > 5.0) {
    return absl::InvalidArgumentError("sensor.height_m must be in (0.05, 5] m");
  }
  const auto& n = o.noise();
  if (n.min_range_m() < 0 || n.max_range_m() <= n.min_range_m() || n.far_range_m() < n.max_range_m()) {
    return absl::InvalidArgumentError("noise: need 0 <= min_range_m < max_range_m <= far_range_m");
  }
  if (n.sigma_1m_mm() < 0 || n.glass_pass_probability() + n.glass_noise_probability() > 1.0) {
    return absl::InvalidArgumentError(
        "noise: sigma_1m_mm must be >= 0 and glass_pass + glass_noise probabilities <= 1");
  }
  if (n.correlated_sigma_1m_mm() < 0 || n.correlated_sigma_max_1m_mm() < 0 ||
      n.correlated_cell_px_max() < 0 ||
      (n.correlated_cell_px_max() > 0 && n.correlated_cell_px_max() < n.correlated_cell_px())) {
    return absl::InvalidArgumentError(
        "noise: correlated_sigma_1m_mm and correlated_sigma_max_1m_mm must be >= 0, and "
        "correlated_cell_px_max 0 or >= correlated_cell_px");
  }
  if (n.correlated_sigma_max_1m_mm() > 0 && n.correlated_sigma_max_1m_mm() < n.correlated_sigma_1m_mm()) {
    return absl::InvalidArgumentError(
        "noise: correlated_sigma_max_1m_mm must be 0 (off) or >= correlated_sigma_1m_mm");
  }
  if (n.lateral_smoothing_px() < 0 || n.lateral_smoothing_max_px() < 0 || n.lateral_smoothing_px() > 20 ||
      n.lateral_smoothing_max_px() > 20 || n.lateral_smoothing_edge() <= 0 ||
      (n.lateral_smoothing_max_px() > 0 && n.lateral_smoothing_max_px() < n.lateral_smoothing_px())) {
    return absl::InvalidArgumentError(
        "noise: lateral_smoothing_px and lateral_smoothing_max_px must be in [0, 20] px (max 0 = off or >= "
        "lateral_smoothing_px), lateral_smoothing_edge > 0");
  }
  if (n.sigma_exponent() < 0 || n.sigma_exponent() > 4 || n.incidence_exponent() < 0 ||
      n.incidence_exponent() > 4 || n.sigma_exponent_max() < 0 || n.sigma_exponent_max() > 4 ||
      n.incidence_exponent_max() < 0 || n.incidence_exponent_max() > 4 ||
      (n.sigma_exponent_max() > 0 && n.sigma_exponent_max() < n.sigma_exponent()) ||
      (n.incidence_exponent_max() > 0 && n.incidence_exponent_max() < n.incidence_exponent())) {
    return absl::InvalidArgumentError(
        "noise: sigma_exponent, incidence_exponent and their _max must be in [0, 4] (max 0 = off or >= "
        "the exponent)");
  }
  if (o.patrol().map_resolution_m() <= 0.005 || o.patrol().people() < 0) {
    return absl::InvalidArgumentError("patrol: map_resolution_m must be > 0.005 m and people >= 0");
  }
  // Bounded, so that a typo is an error rather than an abort, a machine's
  // memory or a loop without end.
  if (!(o.patrol().frame_rate_hz() >= 0.1 && o.patrol().frame_rate_hz() <= 1000)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "patrol.frame_rate_hz = ", o.patrol().frame_rate_hz(), ", must be in [0.1, 1000] Hz"));
  }
  if (o.patrol().people() > 20) {
    return absl::InvalidArgumentError(
        absl::StrCat("patrol.people = ", o.patrol().people(), ", must be at most 20"));
  }
  // Orders and signs the scene and patrol builders assume (each once
  // accepted: a negative pause moved the clock back, min above max drew
  // from an empty range or made an empty map band).
  const auto& pa = o.patrol();
  if (!(pa.waypoint_pause_s() >= 0 && pa.waypoint_pause_s() <= 60)) {
    return absl::InvalidArgumentError(
        absl::StrCat("patrol.waypoint_pause_s = ", pa.waypoint_pause_s(), ", must be in [0, 60] s"));
  }
  if (!(pa.min_speed_mps() > 0 && pa.max_speed_mps() <= 5 && pa.min_speed_mps() <= pa.max_speed_mps())) {
    return absl::InvalidArgumentError(absl::StrCat("patrol: speeds must be in (0, 5] m/s with min <= max, got ",
                                                   pa.min_speed_mps(), " .. ", pa.max_speed_mps()));
  }
  if (!(pa.map_min_height_m() >= 0 && pa.map_min_height_m() < pa.map_max_height_m() &&
        pa.map_max_height_m() <= 10)) {
    return absl::InvalidArgumentError(
        absl::StrCat("patrol: need 0 <= map_min_height_m < map_max_height_m <= 10 m, got ",
                     pa.map_min_height_m(), " .. ", pa.map_max_height_m()));
  }
  if (!(n.grazing_start_deg() >= 0 && n.grazing_start_deg() < n.grazing_end_deg() &&
        n.grazing_end_deg() <= 90)) {
    return absl::InvalidArgumentError(absl::StrCat("noise: need 0 <= grazing_start_deg < grazing_end_deg <= 90, got ",
                                                   n.grazing_start_deg(), " .. ", n.grazing_end_deg()));
  }
  if (n.correlated_cell_px() < 1 || n.correlated_cell_px() > 1000) {
    return absl::InvalidArgumentError(
        absl::StrCat("noise.correlated_cell_px = ", n.correlated_cell_px(), ", must be in [1, 1000] px"));
  }
  if (!(s.height_jitter_m() >= 0 && s.height_jitter_m() < s.height_m() - 0.05)) {
    return absl::InvalidArgumentError(absl::StrCat("sensor.height_jitter_m = ", s.height_jitter_m(),
                                                   ", must be >= 0 and keep the sensor above 0.05 m"));
  }
  const auto& sc = o.scene();
  // 1000 m of clearance around each fallen person hung the scene builder.
  for (const auto& [name, v] : {std::pair{"scene.fallen_clearance_m", sc.fallen_clearance_m()},
                                std::pair{"scene.doorway_clearance_m", sc.doorway_clearance_m()}}) {
    if (!(v >= 0 && v <= 5)) {
      return absl::InvalidArgumentError(absl::StrCat("sim option ", name, " = ", v, ": must be in [0, 5] m"));
    }
  }
  // 2e9 subjects ended in std::bad_alloc; a frame interval of 0 failed
  // after the first frame with "timestamps must increase".
  const auto& st = o.static_frames();
  if (st.subjects() > 1000 || st.views() > 100) {
    return absl::InvalidArgumentError(absl::StrCat("static_frames: subjects = ", st.subjects(), ", views = ",
                                                   st.views(), ": at most 1000 subjects and 100 views"));
  }
  if (!(st.frame_interval_s() >= 1e-3 && st.frame_interval_s() <= 3600)) {
    return absl::InvalidArgumentError(absl::StrCat("sim option static_frames.frame_interval_s = ",
                                                   st.frame_interval_s(), ": must be in [0.001, 3600] s"));
  }
  for (const auto& [name, lo, hi] :
       {std::tuple{"lab_a", sc.lab_a_min_width_m(), sc.lab_a_max_width_m()},
        std::tuple{"lab_a", sc.lab_a_min_depth_m(), sc.lab_a_max_depth_m()},
        std::tuple{"lab_b", sc.lab_b_min_width_m(), sc.lab_b_max_width_m()},
        std::tuple{"lab_b", sc.lab_b_min_depth_m(), sc.lab_b_max_depth_m()},
        std::tuple{"apartment", sc.apartment_min_width_m(), sc.apartment_max_width_m()},
        std::tuple{"apartment", sc.apartment_min_depth_m(), sc.apartment_max_depth_m()}}) {
    if (!(lo >= 2.0 && hi <= 50.0 && lo <= hi)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "scene: ", name, " room sizes must be in [2, 50] m with min <= max, got ", lo, " .. ", hi));
    }
  }
  if (!(sc.min_wall_height_m() >= 1.0 && sc.max_wall_height_m() <= 10.0 &&
        sc.min_wall_height_m() <= sc.max_wall_height_m())) {
    return absl::InvalidArgumentError("scene: wall heights must be in [1, 10] m with min <= max");
  }
  if (sc.min_floor_clutter() < 0 || sc.max_floor_clutter() > 100 ||
      sc.min_floor_clutter() > sc.max_floor_clutter() || sc.min_upright_people() < 0 ||
      sc.max_upright_people() > 20 || sc.min_upright_people() > sc.max_upright_people()) {
    return absl::InvalidArgumentError(
        "scene: floor clutter counts must be in [0, 100] and upright people in [0, 20], min <= max");
  }
  return absl::OkStatus();
}

DepthSensor MakeSensor(const v1::SimOptions& o, const Mount& m) {
  DepthSensor sensor(o.sensor(), o.noise());
  sensor.set_noise_scale(m.noise_scale);
  sensor.set_correlated(m.correlated_sigma_1m_mm, m.correlated_cell_px);
  sensor.set_lateral_smoothing(m.lateral_smoothing_px);
  sensor.set_exponents(m.sigma_exponent, m.incidence_exponent);
  return sensor;
}

SequenceInfo MakeInfo(const std::string& name, SequenceKind kind, const DepthSensor& sensor) {
  SequenceInfo info;
  info.name = name;
  info.kind = kind;
  info.camera = sensor.intrinsics();
  info.depth_scale = 0.001;
  return info;
}

absl::Status WritePreviewFrame(const std::string& dir, int index, const DepthImage& depth,
                               const LabelImage& labels, double max_depth) {
  FW_RETURN_IF_ERROR(MakeDirs(dir + "/preview"));
  return WritePng(absl::StrFormat("%s/preview/frame_%06d.png", dir, index),
                  DepthPreview(depth, &labels, max_depth));
}

std::string DescribeScene(const Scene& scene) {
  std::ostringstream s;
  s << "# simulated scene: " << scene.name << "\n";
  for (size_t i = 0; i < scene.people.size(); ++i) {
    s << absl::StrFormat("person %d %s %.3f %.3f\n", scene.people[i].id, BodyPoseName(scene.people_poses[i]),
                         scene.people[i].x, scene.people[i].y);
  }
  for (const auto& o : scene.objects) {
    if (o.kind == ObjectKind::kFallenPerson || o.name == "wall" || o.name == "floor" || o.name == "ceiling") continue;
    const auto b = o.mesh.Bounds();
    s << absl::StrFormat("object %s %.2f %.2f %.2f %.2f %.2f %.2f\n", o.name, b.min().x(), b.min().y(), b.min().z(),
                         b.max().x(), b.max().y(), b.max().z());
  }
  return s.str();
}

// Number of labelled pixels with a return.
int CountLabelled(const DepthImage& depth, const LabelImage& labels, uint16_t id) {
  int n = 0;
  for (size_t i = 0; i < labels.data.size(); ++i) n += (labels.data[i] == id && depth.data[i] > 0);
  return n;
}

}  // namespace

std::vector<std::string> PresetNames() { return {"demo", "part1", "lab-a", "lab-b", "apartments"}; }

absl::StatusOr<std::string> FindMeshDir(const v1::SimOptions& options) {
  std::vector<std::string> candidates;
  if (!options.body().mesh_dir().empty()) {
    candidates.push_back(options.body().mesh_dir());
  } else {
    candidates.push_back("../shared/data/meshes/makehuman");
#ifdef FLOORWATCH_SIM_DEFAULT_MESH_DIR
    candidates.push_back(FLOORWATCH_SIM_DEFAULT_MESH_DIR);
#endif
  }
  for (const auto& c : candidates) {
    std::ifstream f(c + "/base.obj");
    if (f) return c;
  }
  return absl::NotFoundError(absl::StrCat("no MakeHuman base.obj in ", absl::StrJoin(candidates, " or "),
                                          " (set body.mesh_dir)"));
}

Progress::Progress(std::ostream* out, int total, bool tty)
    : out_(out), total_(std::max(1, total)), tty_(tty), start_s_(NowS()) {}

void Progress::Step(int n) {
  done_ += n;
  if (!tty_) {
    const int tenth = static_cast<int>(10LL * std::min(done_, total_) / total_);
    if (tenth != last_tenth_) {
      last_tenth_ = tenth;
      Print();
    }
    return;
  }
  const double now = NowS();
  if (now - last_print_s_ >= 0.5 || done_ >= total_) {
    last_print_s_ = now;
    Print();
  }
}

void Progress::Print() {
  if (!out_) return;
  const double el = NowS() - start_s_;
  const double fps = el > 0 ? done_ / el : 0;
  const int width = 30;
  const int fill = static_cast<int>(static_cast<double>(done_) / total_ * width);
  const double eta = fps > 0 ? (total_ - done_) / fps : 0;
  *out_ << absl::StrFormat("%s[%s%s] %d/%d frames  %.1f fps  ETA %.0f s%s", tty_ ? "\r" : "",
                           std::string(fill, '#'), std::string(width - fill, '.'), done_, total_, fps, eta,
                           tty_ ? "   " : "\n")
        << std::flush;
}

void Progress::Done() {
  if (!out_) return;
  if (tty_) Print();
  *out_ << absl::StrFormat("%sdone: %d frames in %.1f s\n", tty_ ? "\n" : "", done_, NowS() - start_s_);
}

absl::Status GeneratePatrol(EnvironmentKind kind, uint64_t seed, int frames, const std::string& dir,
                            const std::string& name, const v1::SimOptions& options, const BodyModel& body,
                            bool preview, Progress* progress) {
  FW_RETURN_IF_ERROR(ValidateOptions(options));
  if (frames <= 0) return absl::InvalidArgumentError("patrol: frames must be > 0");
  Rng rng(DeriveSeed(seed, "patrol"));
  // A scene whose free space is too fragmented to patrol is replaced by the
  // next one of the same seed (a few tries).
  Scene scene;
  OccupancyMap map, grid;
  absl::StatusOr<PatrolPlan> planned = absl::UnknownError("not planned");
  for (int attempt = 0; attempt < 6; ++attempt) {
    std::vector<FallenSpec> specs;
    for (int i = 0; i < options.patrol().people(); ++i) specs.push_back(RandomFallenSpec(options, &rng));
    FW_ASSIGN_OR_RETURN(scene, BuildScene(kind, options, body, specs, DeriveSeed(seed, "scene", attempt)));
    const double res = options.patrol().map_resolution_m();
    map = BuildStaticMap(scene, res, options.patrol());
    grid = BuildObstacleGrid(scene, res, options.patrol().robot_height_m());
    std::vector<Eigen::Vector2d> poi;
    for (const auto& p : scene.people) poi.emplace_back(p.x, p.y);
    planned = PlanPatrol(grid, poi, options.patrol(), frames, &rng);
    if (planned.ok() || planned.status().code() != absl::StatusCode::kFailedPrecondition) break;
  }
  if (!planned.ok()) {
    // Leave the obstacle grid behind to see why.
    if (MakeDirs(dir + "/preview").ok()) {
      WritePng(dir + "/preview/obstacles.png", PatrolPreview(grid, {}, scene.people)).IgnoreError();
      WriteStringToFile(dir + "/scene.txt", DescribeScene(scene)).IgnoreError();
    }
    return Annotate(planned.status(), dir);
  }
  PatrolPlan plan = std::move(*planned);
  Renderer renderer;
  AddSceneToRenderer(scene, &renderer);
  renderer.Commit();
  const Mount mount = DrawMount(options, &rng);
  DepthSensor sensor = MakeSensor(options, mount);
  FW_ASSIGN_OR_RETURN(SequenceWriter writer,
                      SequenceWriter::Create(dir, MakeInfo(name, SequenceKind::kPatrol, sensor)));
  FW_RETURN_IF_ERROR(writer.WriteMap(map));
  FW_RETURN_IF_ERROR(WriteStringToFile(dir + "/scene.txt", DescribeScene(scene)));
  const auto& so = options.sensor();
  double rock_p = 0, rock_r = 0;
  DepthImage depth;
  LabelImage labels;
  for (int f = 0; f < frames; ++f) {
    const RobotState& st = plan.states[f];
    const double k = st.driving ? 1.0 : so.rocking_still_fraction();
    // AR(1) rocking with the configured stationary sigma.
    rock_p = 0.6 * rock_p + 0.8 * rng.Normal() * so.frame_pitch_sigma_deg() * k;
    rock_r = 0.6 * rock_r + 0.8 * rng.Normal() * so.frame_roll_sigma_deg() * k;
    const Pose nominal = CameraPose(st, mount.height_m, mount.pitch_deg, mount.roll_deg);
    const Pose actual = CameraPose(st, mount.height_m, mount.pitch_deg + rock_p, mount.roll_deg + rock_r);
    sensor.Capture(renderer, actual, DeriveSeed(seed, "frame", f), &depth, &labels);
    const Pose& written = so.pose_includes_rocking() ? actual : nominal;
    FW_RETURN_IF_ERROR(writer.AddFrame(st.t, depth, &labels, &written));
    if (preview && (f == 0 || f == frames / 3 || f == 2 * frames / 3)) {
      FW_RETURN_IF_ERROR(WritePreviewFrame(dir, f, depth, labels, options.noise().max_range_m()));
    }
    if (progress) progress->Step();
  }
  writer.SetPeople(scene.people);
  FW_RETURN_IF_ERROR(writer.Finish());
  if (preview) {
    FW_RETURN_IF_ERROR(MakeDirs(dir + "/preview"));
    FW_RETURN_IF_ERROR(WritePng(dir + "/preview/patrol.png", PatrolPreview(map, plan.path, scene.people)));
  }
  return absl::OkStatus();
}

absl::Status GenerateStatic(uint64_t seed, int frames, const std::string& dir, const std::string& name,
                            const v1::SimOptions& options, const BodyModel& body, bool preview,
                            Progress* progress) {
  FW_RETURN_IF_ERROR(ValidateOptions(options));
  const auto& st = options.static_frames();
  std::vector<EnvironmentKind> envs;
  for (absl::string_view e : absl::StrSplit(st.environments(), ',', absl::SkipWhitespace())) {
    if (e == "lab_a") envs.push_back(EnvironmentKind::kLabA);
    else if (e == "lab_b") envs.push_back(EnvironmentKind::kLabB);
    else if (e == "apartment") envs.push_back(EnvironmentKind::kApartment);
    else return absl::InvalidArgumentError(absl::StrCat("static_frames.environments: unknown '", e, "'"));
  }
  if (envs.empty()) return absl::InvalidArgumentError("static_frames.environments is empty");
  if (st.subjects() <= 0 || st.views() <= 0 || st.min_distance_m() <= 0 ||
      st.max_distance_m() < st.min_distance_m()) {
    return absl::InvalidArgumentError("static_frames: subjects, views and distances must be positive, min <= max");
  }
  Rng rng(DeriveSeed(seed, "static"));
  std::vector<FallenSpec> subjects;
  for (int s = 0; s < st.subjects(); ++s) subjects.push_back(RandomFallenSpec(options, &rng));
  const std::vector<BodyPose> poses = st.paper_poses_only() ? PaperLyingPoses() : FloorPoses();
  struct Item {
    bool positive;
    FallenSpec spec;
  };
  std::vector<Item> items;
  for (const auto& subj : subjects) {
    for (BodyPose p : poses) {
      for (int v = 0; v < st.views(); ++v) {
        FallenSpec s = subj;
        s.pose = p;
        items.push_back({true, s});
      }
    }
  }
  const int negatives = static_cast<int>(std::lround(items.size() * st.negative_fraction()));
  for (int i = 0; i < negatives; ++i) items.push_back({false, {}});
  for (size_t k = items.size(); k > 1; --k) std::swap(items[k - 1], items[rng.UniformInt(0, static_cast<int>(k) - 1)]);
  if (frames > 0) {
    std::vector<Item> resized;
    for (int i = 0; i < frames; ++i) resized.push_back(items[i % items.size()]);
    items.swap(resized);
  }

  FW_ASSIGN_OR_RETURN(SequenceWriter writer,
                      SequenceWriter::Create(dir, MakeInfo(name, SequenceKind::kStatic,
                                                           DepthSensor(options.sensor(), options.noise()))));
  std::vector<PersonLocation> people;
  std::ostringstream description;
  int next_id = 1;
  DepthImage depth;
  LabelImage labels;
  const double deg = M_PI / 180.0;
  for (size_t k = 0; k < items.size(); ++k) {
    const Item& item = items[k];
    bool done = false;
    for (int attempt = 0; attempt < 8 && !done; ++attempt) {
      const uint64_t fseed = DeriveSeed(seed, "static_frame", k * 16 + attempt);
      Rng frng(fseed);
      const EnvironmentKind env = envs[frng.UniformInt(0, static_cast<int>(envs.size()) - 1)];
      std::vector<FallenSpec> fallen;
      if (item.positive) fallen.push_back(item.spec);
      FW_ASSIGN_OR_RETURN(Scene scene, BuildScene(env, options, body, fallen, DeriveSeed(fseed, "scene")));
      if (item.positive && scene.people.empty()) continue;
      Renderer renderer;
      AddSceneToRenderer(scene, &renderer);
      renderer.Commit();
      const OccupancyMap free = InflateObstacles(
          BuildObstacleGrid(scene, 0.05, options.patrol().robot_height_m()), 0.25);
      const Mount mount = DrawMount(options, &frng);
      DepthSensor sensor = MakeSensor(options, mount);
      Eigen::Vector2d target;
      if (item.positive) {
        target = Eigen::Vector2d(scene.people[0].x, scene.people[0].y);
      } else {
        const auto& a = scene.free_areas[0];
        target = Eigen::Vector2d(frng.Uniform(a.min().x(), a.max().x()), frng.Uniform(a.min().y(), a.max().y()));
      }
      for (int view_try = 0; view_try < 40 && !done; ++view_try) {
        const double dist = frng.Uniform(st.min_distance_m(), st.max_distance_m());
        const double ang = frng.Uniform(-M_PI, M_PI);
        const Eigen::Vector2d p = target + dist * Eigen::Vector2d(std::cos(ang), std::sin(ang));
        int c, r;
        if (!free.WorldToCell(p.x(), p.y(), &c, &r) || free.at(c, r) != 0) continue;
        const Eigen::Vector2d to = target - p;
        const double yaw = std::atan2(to.y(), to.x()) + frng.Uniform(-1, 1) * st.max_off_axis_deg() * deg;
        // Pedestal tilt: a near body lies below a level camera's view (the
        // ray to it is atan(h / d) below the horizon, the view 29 degrees),
        // so tilt down until it is 5-25 degrees below the optical axis.
        const double below = std::atan2(mount.height_m, dist) / deg;
        const double pitch = mount.pitch_deg - std::max(0.0, below - frng.Uniform(5.0, 25.0));
        const Pose T = CameraPose(p.x(), p.y(), yaw, mount.height_m, pitch, mount.roll_deg);
        if (item.positive) {
          // Cheap visibility test first: a ray to the body centroid.
          const Eigen::Vector3f o = T.translation().cast<float>();
          const Eigen::Vector3f d = Eigen::Vector3f(static_cast<float>(target.x()), static_cast<float>(target.y()), 0.12f) - o;
          RayHit hit;
          if (!renderer.Intersect(o, d, 1e-3f, 1.01f, &hit) || renderer.surface(hit.geometry).label != 1) continue;
        }
        sensor.Capture(renderer, T, DeriveSeed(fseed, "capture", view_try), &depth, &labels);
        if (item.positive) {
          if (CountLabelled(depth, labels, 1) < 200) continue;
          const int id = next_id++;
          for (auto& l : labels.data) l = l == 1 ? static_cast<uint16_t>(id) : 0;
          people.push_back({id, scene.people[0].x, scene.people[0].y});
          description << absl::StrFormat("frame %d person %d %s height %.2f girth %.2f %s\n", k, id,
                                         BodyPoseName(item.spec.pose), item.spec.shape.height_m,
                                         item.spec.shape.girth, EnvironmentName(env));
        } else {
          description << absl::StrFormat("frame %d negative %s\n", k, EnvironmentName(env));
        }
        FW_RETURN_IF_ERROR(writer.AddFrame(k * st.frame_interval_s(), depth, &labels, &T));
        if (preview && k < 6) {
          FW_RETURN_IF_ERROR(WritePreviewFrame(dir, static_cast<int>(k), depth, labels, options.noise().max_range_m()));
        }
        done = true;
      }
    }
    if (!done) return absl::InternalError(absl::StrCat(dir, ": could not place a view for static frame ", k));
    if (progress) progress->Step();
  }
  writer.SetPeople(people);
  FW_RETURN_IF_ERROR(writer.Finish());
  return WriteStringToFile(dir + "/scene.txt", description.str());
}

v1::SimOptions PresetOptions(const SimRequest& req) {
  v1::SimOptions o = req.options;
  // The demo tilts the sensor down a little (unless the configuration sets
  // a pitch) so that the floor is in view in the small room.
  if (req.preset == "demo" && !o.sensor().has_pitch_deg()) o.mutable_sensor()->set_pitch_deg(-8.0);
  return o;
}

absl::Status RunPreset(const SimRequest& req, std::ostream* out, bool progress_tty) {
  const std::vector<std::string> names = PresetNames();
  if (std::find(names.begin(), names.end(), req.preset) == names.end()) {
    return absl::InvalidArgumentError(absl::StrCat("unknown preset '", req.preset, "' (one of ",
                                                   absl::StrJoin(names, ", "), ")"));
  }
  if (req.out.empty()) return absl::InvalidArgumentError("--out is required");
  FW_RETURN_IF_ERROR(ValidateOptions(req.options));
  FW_ASSIGN_OR_RETURN(std::string mesh_dir, FindMeshDir(req.options));
  FW_ASSIGN_OR_RETURN(BodyModel body, BodyModel::Load(mesh_dir));
  const v1::SimOptions& o = req.options;
  if (req.preset == "demo") {
    const int frames = req.frames > 0 ? req.frames : 150;
    Progress p(out, frames, progress_tty);
    const v1::SimOptions demo = PresetOptions(req);
    FW_RETURN_IF_ERROR(GeneratePatrol(EnvironmentKind::kLabB, DeriveSeed(req.seed, "demo"), frames, req.out,
                                      "demo_lab_b_patrol", demo, body, req.preview, &p));
    p.Done();
    return absl::OkStatus();
  }
  if (req.preset == "part1") {
    const int per = o.static_frames().paper_poses_only() ? 12 : 15;
    const int base = o.static_frames().subjects() * per * o.static_frames().views();
    const int frames = req.frames > 0 ? req.frames
                                      : base + static_cast<int>(std::lround(base * o.static_frames().negative_fraction()));
    Progress p(out, frames, progress_tty);
    FW_RETURN_IF_ERROR(GenerateStatic(DeriveSeed(req.seed, "part1"), req.frames, req.out, "part1_static", o, body,
                                      req.preview, &p));
    p.Done();
    return absl::OkStatus();
  }
  EnvironmentKind kind = EnvironmentKind::kLabA;
  int sequences = 4, frames = 1000;
  std::string stem = "lab_a_patrol";
  if (req.preset == "lab-b") {
    kind = EnvironmentKind::kLabB;
    frames = 600;
    stem = "lab_b_patrol";
  } else if (req.preset == "apartments") {
    kind = EnvironmentKind::kApartment;
    sequences = 6;
    frames = 600;
    stem = "apartment";
  }
  if (req.sequences > 0) sequences = req.sequences;
  if (req.frames > 0) frames = req.frames;
  Progress p(out, sequences * frames, progress_tty);
  for (int i = 0; i < sequences; ++i) {
    const std::string name = absl::StrCat(stem, "_", i + 1);
    FW_RETURN_IF_ERROR(GeneratePatrol(kind, DeriveSeed(req.seed, req.preset, i), frames, req.out + "/" + name, name, o,
                                      body, req.preview, &p));
  }
  p.Done();
  return absl::OkStatus();
}

}  // namespace floorwatch::sim

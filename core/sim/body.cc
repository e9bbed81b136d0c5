#include "core/sim/body.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

#include <yaml-cpp/yaml.h>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace floorwatch::sim {
namespace {

constexpr float kDeg = static_cast<float>(M_PI / 180.0);
constexpr float kBaseHeightM = 1.67f;  // crown y 8.4, feet y -8.3 decimetres
constexpr double kRestElbowFlexDeg = 46.0;  // forearm of the A-pose, forward

Eigen::Matrix3f Rx(double deg) { return Eigen::AngleAxisf(deg * kDeg, Eigen::Vector3f::UnitX()).matrix(); }
Eigen::Matrix3f Ry(double deg) { return Eigen::AngleAxisf(deg * kDeg, Eigen::Vector3f::UnitY()).matrix(); }
Eigen::Matrix3f Rz(double deg) { return Eigen::AngleAxisf(deg * kDeg, Eigen::Vector3f::UnitZ()).matrix(); }

// Model frame (y up, z forward, x = body's left) to the map frame, head
// or face towards +x.
Eigen::Matrix3f Orientation(BodyOrientation o) {
  Eigen::Matrix3f R;
  switch (o) {
    case BodyOrientation::kSupine:  // x->-Y, y->X, z->Z
      R << 0, 1, 0, -1, 0, 0, 0, 0, 1;
      break;
    case BodyOrientation::kProne:  // x->Y, y->X, z->-Z
      R << 0, 1, 0, 1, 0, 0, 0, 0, -1;
      break;
    case BodyOrientation::kSide:  // x->-Z (left side down), y->X, z->-Y
      R << 0, 1, 0, 0, 0, -1, -1, 0, 0;
      break;
    case BodyOrientation::kUpright:  // x->Y, y->Z, z->X
    default:
      R << 0, 0, 1, 1, 0, 0, 0, 1, 0;
      break;
  }
  return R;
}

absl::StatusOr<YAML::Node> LoadYaml(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return absl::NotFoundError(absl::StrCat(path, ": cannot open"));
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": ", e.what()));
  }
}

}  // namespace

const char* BodyPoseName(BodyPose pose) {
  static const char* kNames[kNumBodyPoses] = {
      "supine_straight", "supine_knee_bent", "supine_arms_up", "supine_arms_by_side",
      "supine_curled",   "supine_sprawled",  "prone_straight", "prone_knee_bent",
      "prone_arms_up",   "prone_arms_by_side", "prone_curled", "prone_sprawled",
      "on_side",         "foetal",           "half_sitting",   "standing",
      "sitting"};
  return kNames[static_cast<int>(pose)];
}

bool IsOnFloor(BodyPose pose) { return pose != BodyPose::kStanding && pose != BodyPose::kSitting; }

std::vector<BodyPose> PaperLyingPoses() {
  std::vector<BodyPose> v;
  for (int i = 0; i < 12; ++i) v.push_back(static_cast<BodyPose>(i));
  return v;
}

std::vector<BodyPose> FloorPoses() {
  std::vector<BodyPose> v;
  for (int i = 0; i < 15; ++i) v.push_back(static_cast<BodyPose>(i));
  return v;
}

JointAngles NominalAngles(BodyPose pose) {
  JointAngles a;
  auto both = [](double* arr, double l, double r) {
    arr[0] = l;
    arr[1] = r;
  };
  switch (pose) {
    case BodyPose::kSupineStraight:
    case BodyPose::kProneStraight:
      both(a.shoulder_abd, 15, 15);
      break;
    case BodyPose::kSupineKneeBent:
      both(a.shoulder_abd, 20, 25);
      both(a.hip_flex, 50, 0);
      both(a.knee_flex, 100, 0);
      break;
    case BodyPose::kProneKneeBent:
      both(a.shoulder_abd, 30, 60);
      both(a.elbow_lat, 0, 60);
      both(a.hip_abd, 55, 0);
      both(a.knee_lat, -90, 0);
      break;
    case BodyPose::kSupineArmsUp:
    case BodyPose::kProneArmsUp:
      both(a.shoulder_abd, 165, 165);
      break;
    case BodyPose::kSupineArmsBySide:
    case BodyPose::kProneArmsBySide:
      both(a.shoulder_abd, 4, 4);
      both(a.hip_abd, -4, -4);
      break;
    case BodyPose::kSupineCurled:
      both(a.hip_flex, 75, 65);
      both(a.knee_flex, 110, 100);
      both(a.shoulder_abd, 20, 20);
      both(a.shoulder_flex, 45, 45);
      both(a.elbow_flex, 90, 90);
      a.spine_flex = 25;
      a.neck_flex = 20;
      a.body_roll = 20;
      break;
    case BodyPose::kProneCurled:
      both(a.hip_abd, 50, 45);
      both(a.knee_lat, -80, -85);
      both(a.shoulder_abd, 120, 110);
      both(a.elbow_lat, -100, -90);
      a.spine_lat = 15;
      a.body_roll = -12;
      break;
    case BodyPose::kSupineSprawled:
    case BodyPose::kProneSprawled:
      both(a.shoulder_abd, 100, 125);
      both(a.elbow_lat, 20, -15);
      both(a.hip_abd, 30, 22);
      both(a.knee_lat, -10, 5);
      a.spine_lat = 8;
      break;
    case BodyPose::kOnSide:  // left side down: the left arm lies in front, the right on top
      a.orientation = BodyOrientation::kSide;
      both(a.hip_flex, 25, 50);
      both(a.knee_flex, 35, 70);
      both(a.shoulder_abd, 5, 8);
      both(a.shoulder_flex, 85, 45);
      both(a.elbow_flex, 60, 40);
      break;
    case BodyPose::kFoetal:
      a.orientation = BodyOrientation::kSide;
      both(a.hip_flex, 95, 90);
      both(a.knee_flex, 120, 115);
      both(a.shoulder_abd, 5, 8);
      both(a.shoulder_flex, 85, 75);
      both(a.elbow_flex, 110, 100);
      a.spine_flex = 35;
      a.neck_flex = 25;
      break;
    case BodyPose::kHalfSitting:
      a.orientation = BodyOrientation::kUpright;
      a.body_pitch = 25;
      both(a.hip_flex, 90 - 25, 90 - 25);
      both(a.knee_flex, 15, 40);
      both(a.shoulder_abd, 15, 20);
      both(a.elbow_flex, 20, 30);
      a.spine_flex = 10;
      a.neck_flex = 15;
      break;
    case BodyPose::kStanding:
      a.orientation = BodyOrientation::kUpright;
      both(a.shoulder_abd, 12, 12);
      both(a.elbow_flex, 10, 10);
      break;
    case BodyPose::kSitting:
      a.orientation = BodyOrientation::kUpright;
      both(a.hip_flex, 90, 90);
      both(a.knee_flex, 90, 90);
      both(a.shoulder_abd, 15, 15);
      both(a.shoulder_flex, 30, 30);
      both(a.elbow_flex, 50, 50);
      break;
  }
  return a;
}

JointAngles PerturbAngles(const JointAngles& in, double sigma, Rng* rng) {
  JointAngles a = in;
  auto jitter = [&](double* v, double scale) { *v += rng->Normal() * sigma * scale; };
  for (int s = 0; s < 2; ++s) {
    jitter(&a.hip_flex[s], 1.0);
    jitter(&a.hip_abd[s], 0.6);
    jitter(&a.knee_flex[s], 1.0);
    jitter(&a.knee_lat[s], 0.6);
    jitter(&a.shoulder_abd[s], 1.5);
    jitter(&a.shoulder_flex[s], 1.0);
    jitter(&a.elbow_flex[s], 1.5);
    jitter(&a.elbow_lat[s], 1.0);
    // No hyper-extension of knees and elbows.
    a.knee_flex[s] = std::max(0.0, a.knee_flex[s]);
    a.elbow_flex[s] = std::max(0.0, a.elbow_flex[s]);
    a.hip_abd[s] = std::max(-8.0, a.hip_abd[s]);
  }
  jitter(&a.spine_flex, 0.6);
  jitter(&a.spine_lat, 0.6);
  jitter(&a.neck_flex, 1.0);
  jitter(&a.body_roll, 1.0);
  return a;
}

absl::StatusOr<BodyModel> BodyModel::Load(const std::string& dir) {
  BodyModel m;
  std::vector<int> orig;
  std::vector<Eigen::Vector3f> all;
  auto mesh = ReadObjGroup(dir + "/base.obj", "body", 0.1f, &orig, &all);
  if (!mesh.ok()) return mesh.status();
  m.rest_ = std::move(*mesh);

  auto skel = LoadYaml(dir + "/default.mhskel");
  if (!skel.ok()) return skel.status();
  auto weights = LoadYaml(dir + "/default_weights.mhw");
  if (!weights.ok()) return weights.status();
  try {
    const YAML::Node bones = (*skel)["bones"];
    const YAML::Node joints = (*skel)["joints"];
    if (!bones || !bones.IsMap() || !joints || !joints.IsMap()) {
      return absl::InvalidArgumentError(dir + "/default.mhskel: no `bones` or `joints` map");
    }
    std::map<std::string, std::pair<std::string, std::string>> info;  // name -> (parent, head)
    for (const auto& kv : bones) {
      const std::string name = kv.first.as<std::string>();
      const YAML::Node p = kv.second["parent"];
      info[name] = {p && !p.IsNull() ? p.as<std::string>() : std::string(),
                    kv.second["head"].as<std::string>()};
    }
    // Breadth-first from the roots, children in name order: parents first.
    std::map<std::string, std::vector<std::string>> children;
    for (const auto& [name, pi] : info) children[pi.first].push_back(name);
    std::deque<std::pair<std::string, int>> queue;
    for (const auto& r : children[""]) queue.emplace_back(r, -1);
    while (!queue.empty()) {
      auto [name, parent] = queue.front();
      queue.pop_front();
      Bone b;
      b.name = name;
      b.parent = parent;
      const YAML::Node jv = joints[info[name].second];
      if (!jv || !jv.IsSequence() || jv.size() == 0) {
        return absl::InvalidArgumentError(
            absl::StrCat(dir, "/default.mhskel: joint '", info[name].second, "' has no vertices"));
      }
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (const auto& idx : jv) {
        const int i = idx.as<int>();
        if (i < 0 || i >= static_cast<int>(all.size())) {
          return absl::InvalidArgumentError(
              absl::StrCat(dir, "/default.mhskel: vertex index ", i, " out of range"));
        }
        sum += all[i];
      }
      b.head = sum / static_cast<float>(jv.size());
      const int self = static_cast<int>(m.bones_.size());
      m.bones_.push_back(b);
      for (const auto& c : children[name]) queue.emplace_back(c, self);
    }
    if (m.bones_.empty()) return absl::InvalidArgumentError(dir + "/default.mhskel: no bones");

    std::vector<int> body_index(all.size(), -1);
    for (size_t i = 0; i < orig.size(); ++i) body_index[orig[i]] = static_cast<int>(i);
    m.influences_.assign(m.rest_.vertices.size(), {});
    const YAML::Node w = (*weights)["weights"];
    if (!w || !w.IsMap()) return absl::InvalidArgumentError(dir + "/default_weights.mhw: no `weights`");
    for (const auto& kv : w) {
      const int bone = m.BoneIndex(kv.first.as<std::string>());
      if (bone < 0) continue;
      for (const auto& pair : kv.second) {
        const int vi = pair[0].as<int>();
        const float wt = pair[1].as<float>();
        if (vi < 0 || vi >= static_cast<int>(all.size()) || body_index[vi] < 0 || wt <= 0) continue;
        m.influences_[body_index[vi]].push_back({bone, wt});
      }
    }
  } catch (const YAML::Exception& e) {
    return absl::InvalidArgumentError(absl::StrCat(dir, ": skeleton or weights: ", e.what()));
  }
  for (auto& inf : m.influences_) {
    float total = 0;
    for (const auto& x : inf) total += x.weight;
    if (total <= 0) {
      inf = {{0, 1.0f}};
      continue;
    }
    for (auto& x : inf) x.weight /= total;
  }
  // Area-weighted vertex normals of the rest mesh (CCW = outward).
  m.rest_normals_.assign(m.rest_.vertices.size(), Eigen::Vector3f::Zero());
  for (const auto& t : m.rest_.triangles) {
    const Eigen::Vector3f n = (m.rest_.vertices[t[1]] - m.rest_.vertices[t[0]])
                                  .cross(m.rest_.vertices[t[2]] - m.rest_.vertices[t[0]]);
    for (int k = 0; k < 3; ++k) m.rest_normals_[t[k]] += n;
  }
  for (auto& n : m.rest_normals_) {
    const float len = n.norm();
    n = len > 0 ? Eigen::Vector3f(n / len) : Eigen::Vector3f::UnitZ();
  }
  return m;
}

int BodyModel::BoneIndex(const std::string& name) const {
  for (size_t i = 0; i < bones_.size(); ++i) {
    if (bones_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

TriangleMesh BodyModel::Posed(const BodyShape& shape, const JointAngles& a) const {
  const float hs = static_cast<float>(shape.height_m) / kBaseHeightM;
  const Eigen::Vector3f scale(hs * static_cast<float>(shape.girth), hs,
                              hs * static_cast<float>(shape.girth));
  // Local rotations (model frame, about each bone's head).
  std::vector<Eigen::Matrix3f> local(bones_.size(), Eigen::Matrix3f::Identity());
  auto set = [&](const std::string& name, const Eigen::Matrix3f& R) {
    const int b = BoneIndex(name);
    if (b >= 0) local[b] = R;
  };
  for (int s = 0; s < 2; ++s) {
    const std::string side = s == 0 ? ".L" : ".R";
    const double m = s == 0 ? 1.0 : -1.0;
    set("upperleg01" + side, Rz(m * a.hip_abd[s]) * Rx(-a.hip_flex[s]));
    set("lowerleg01" + side, Rz(m * a.knee_lat[s]) * Rx(a.knee_flex[s]));
    set("upperarm01" + side, Rx(-a.shoulder_flex[s]) * Rz(m * (a.shoulder_abd[s] - 40.0)));
    // The rest A-pose has the forearm bent forward by about 46 degrees;
    // elbow_flex is anatomical (0 = straight arm).
    // Flexion turns the forearm forward about the axis normal to the upper
    // arm in the body's frontal plane (u x z).
    const int sh = BoneIndex("upperarm01" + side), el = BoneIndex("lowerarm01" + side);
    Eigen::Vector3f axis = Eigen::Vector3f::UnitX();
    if (sh >= 0 && el >= 0) {
      const Eigen::Vector3f u = (bones_[el].head - bones_[sh].head).cwiseProduct(scale);
      const Eigen::Vector3f c = u.cross(Eigen::Vector3f::UnitZ());
      if (c.norm() > 1e-6f) axis = c.normalized();
    }
    set("lowerarm01" + side,
        Rz(m * a.elbow_lat[s]) *
            Eigen::AngleAxisf(static_cast<float>((a.elbow_flex[s] - kRestElbowFlexDeg) * kDeg), axis)
                .matrix());
  }
  for (const char* sp : {"spine05", "spine04", "spine03", "spine02", "spine01"}) {
    set(sp, Rz(a.spine_lat / 5.0) * Rx(a.spine_flex / 5.0));
  }
  set("neck01", Rx(a.neck_flex));

  std::vector<Eigen::Affine3f> global(bones_.size());
  for (size_t b = 0; b < bones_.size(); ++b) {
    const Eigen::Vector3f h = bones_[b].head.cwiseProduct(scale);
    Eigen::Affine3f L = Eigen::Translation3f(h) * local[b] * Eigen::Translation3f(-h);
    global[b] = bones_[b].parent >= 0 ? global[bones_[b].parent] * L : L;
  }
  Eigen::Matrix3f M = Orientation(a.orientation) * Ry(a.body_roll);
  if (a.orientation == BodyOrientation::kUpright) M = M * Rx(-a.body_pitch);

  TriangleMesh out;
  out.triangles = rest_.triangles;
  out.vertices.resize(rest_.vertices.size());
  // Build and clothes: offsets along the scaled rest mesh's normals.
  const bool offsets = shape.padding_m != 0 || shape.belly_m != 0 || shape.bulge_m != 0;
  Eigen::Vector3f wave_k[6];
  float wave_phase[6];
  if (shape.bulge_m != 0) {
    Rng rng(shape.bulge_seed);
    for (int w = 0; w < 6; ++w) {
      Eigen::Vector3f d(static_cast<float>(rng.Normal()), static_cast<float>(rng.Normal()),
                        static_cast<float>(rng.Normal()));
      if (d.norm() < 1e-6f) d = Eigen::Vector3f::UnitX();
      const double wavelength = rng.Uniform(0.15, 0.5);
      wave_k[w] = d.normalized() * static_cast<float>(2.0 * M_PI / wavelength);
      wave_phase[w] = static_cast<float>(rng.Uniform(0.0, 2.0 * M_PI));
    }
  }
  const float belly_y = 0.12f * hs;  // above the pelvis (the model's origin)
  for (size_t i = 0; i < rest_.vertices.size(); ++i) {
    Eigen::Vector3f v = rest_.vertices[i].cwiseProduct(scale);
    if (offsets) {
      // The normal of a scaled surface scales by the inverse.
      const Eigen::Vector3f n = rest_normals_[i].cwiseQuotient(scale).normalized();
      float d = static_cast<float>(shape.padding_m);
      if (shape.belly_m != 0 && n.z() > 0) {
        const float dy = (v.y() - belly_y) / 0.2f, dx = v.x() / 0.18f;
        d += static_cast<float>(shape.belly_m) * n.z() * std::exp(-dy * dy - dx * dx);
      }
      if (shape.bulge_m != 0) {
        float sum = 0;
        for (int w = 0; w < 6; ++w) sum += std::sin(wave_k[w].dot(v) + wave_phase[w]);
        d += static_cast<float>(shape.bulge_m) * std::tanh(sum / std::sqrt(3.0f));
      }
      v += d * n;
    }
    Eigen::Vector3f p = Eigen::Vector3f::Zero();
    for (const auto& inf : influences_[i]) p += inf.weight * (global[inf.bone] * v);
    out.vertices[i] = M * p;
  }
  Eigen::Vector3f lo = out.vertices[0];
  double sx = 0, sy = 0;
  for (const auto& v : out.vertices) {
    lo = lo.cwiseMin(v);
    sx += v.x();
    sy += v.y();
  }
  const float n = static_cast<float>(out.vertices.size());
  const Eigen::Vector3f shift(-static_cast<float>(sx) / n, -static_cast<float>(sy) / n, -lo.z());
  for (auto& v : out.vertices) v += shift;
  return out;
}

}  // namespace floorwatch::sim

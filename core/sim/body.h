// The MakeHuman body (CC0, ../shared/data/meshes/makehuman) posed by linear
// blend skinning, for simulated fallen people and upright hard negatives.
//
// Only the `g body` group of base.obj is used (decimetres -> metres). The
// skeleton is default.mhskel (joint positions = mean of the helper vertices
// listed in `joints`), the weights default_weights.mhw normalised per
// vertex. A pose is a set of anatomical joint angles (JointAngles) applied
// as local rotations in the rest (A-pose) frame; the whole body is then
// oriented (on the back, on the front, on the side, upright) in the map
// frame.
//
//   FW_ASSIGN_OR_RETURN(BodyModel body, BodyModel::Load(dir));
//   Rng rng(7);
//   JointAngles a = PerturbAngles(NominalAngles(BodyPose::kSupineArmsUp), 8.0, &rng);
//   TriangleMesh m = body.Posed({1.72, 1.1}, a);   // map frame, see Posed()
#ifndef FLOORWATCH_CORE_SIM_BODY_H_
#define FLOORWATCH_CORE_SIM_BODY_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/sim/mesh.h"
#include "core/sim/random.h"

namespace floorwatch::sim {

enum class BodyPose {
  // The paper's 12 lying poses: 6 on the back (supine), 6 on the front (prone).
  kSupineStraight, kSupineKneeBent, kSupineArmsUp, kSupineArmsBySide, kSupineCurled,
  kSupineSprawled,
  kProneStraight, kProneKneeBent, kProneArmsUp, kProneArmsBySide, kProneCurled, kProneSprawled,
  // Further poses on the floor.
  kOnSide, kFoetal, kHalfSitting,
  // Hard negatives (never labelled).
  kStanding, kSitting,
};
inline constexpr int kNumBodyPoses = 17;

const char* BodyPoseName(BodyPose pose);
// True for the poses of a fallen person (all but standing and sitting).
bool IsOnFloor(BodyPose pose);
// The paper's 12 lying poses, in enum order.
std::vector<BodyPose> PaperLyingPoses();
// All 15 poses on the floor.
std::vector<BodyPose> FloorPoses();

enum class BodyOrientation { kSupine, kProne, kSide, kUpright };

// Anatomical angles, degrees; index 0 = left, 1 = right.
struct JointAngles {
  BodyOrientation orientation = BodyOrientation::kSupine;
  double hip_flex[2] = {0, 0};      // thigh forward
  double hip_abd[2] = {0, 0};       // thigh outward
  double knee_flex[2] = {0, 0};     // shin backward (sagittal)
  double knee_lat[2] = {0, 0};      // shin bent in the frontal plane (+ = outward)
  double shoulder_abd[2] = {40, 40};  // 0 = arm by the side, 90 = T, 180 = overhead
  double shoulder_flex[2] = {0, 0};   // arm forward
  double elbow_flex[2] = {0, 0};      // forearm forward
  double elbow_lat[2] = {0, 0};       // forearm bent in the frontal plane (+ = upward)
  double spine_flex = 0;             // forward curl of the whole spine
  double spine_lat = 0;              // sideways bend
  double neck_flex = 0;
  double body_roll = 0;              // roll about the body's long axis
  double body_pitch = 0;             // upright only: + leans back
};

JointAngles NominalAngles(BodyPose pose);
// Adds Gaussian noise of `sigma_deg` to every angle (scaled per joint).
JointAngles PerturbAngles(const JointAngles& a, double sigma_deg, Rng* rng);

struct BodyShape {
  double height_m = 1.67;  // standing height
  double girth = 1.0;      // x/z scale relative to the base mesh
  // Offsets along the rest mesh's vertex normals, metres, after scaling
  // (SimBodyOptions::max_padding_m etc.): all over; on the front of the
  // torso, fading over 0.2 m; a smooth random field of amplitude bulge_m
  // (6 plane waves of 0.15-0.5 m wavelength drawn from bulge_seed; a
  // vertex moves by at most bulge_m). All 0 = the base mesh.
  double padding_m = 0.0;
  double belly_m = 0.0;
  double bulge_m = 0.0;
  uint64_t bulge_seed = 0;
};

class BodyModel {
 public:
  // Reads base.obj, default.mhskel and default_weights.mhw from `dir`.
  // NOT_FOUND for a missing file, INVALID_ARGUMENT for malformed content.
  static absl::StatusOr<BodyModel> Load(const std::string& dir);

  // The posed body in the map frame: facing +x before any yaw (the head
  // towards +x for lying poses), horizontally centred on the origin (the
  // centroid of its vertices projected on the floor at x = y = 0), resting
  // on the floor (lowest vertex at z = 0).
  TriangleMesh Posed(const BodyShape& shape, const JointAngles& angles) const;

  size_t num_vertices() const { return rest_.vertices.size(); }
  size_t num_bones() const { return bones_.size(); }

 private:
  struct Bone {
    std::string name;
    int parent = -1;
    Eigen::Vector3f head = Eigen::Vector3f::Zero();  // rest position, metres
  };
  struct Influence {
    int bone;
    float weight;
  };
  int BoneIndex(const std::string& name) const;

  TriangleMesh rest_;                       // metres, model frame (y up, z forward)
  std::vector<Eigen::Vector3f> rest_normals_;  // per vertex, unit, area-weighted
  std::vector<Bone> bones_;                 // parents before children
  std::vector<std::vector<Influence>> influences_;  // per vertex, normalised
};

}  // namespace floorwatch::sim

#endif  // FLOORWATCH_CORE_SIM_BODY_H_

// Translation between the API messages (floorwatch/v1/detector.proto) and
// core types, and absl::Status -> grpc::Status: the one implementation of
// the wire format of frames, used by the server (decoding) and by the
// `floorwatch` client and the tests (encoding). Library
// floorwatch::server_convert (no server code in it). Nothing here runs a
// detector.
//
//   // client
//   v1::PatrolRequest req;
//   FrameToProto(frame, req.mutable_frame());       // pose, depth or XYZ bytes
//   // server
//   FW_ASSIGN_OR_RETURN(CameraIntrinsics k, IntrinsicsFromProto(start.intrinsics()));
//   FW_ASSIGN_OR_RETURN(Frame f, FrameFromProto(request.frame(), k, 0.001, /*require_pose=*/true));
//   DetectionToProto(result.detections[0], response.add_kept());
//   return ToGrpcStatus(status);
//
// Units and frames are those of core/geometry/types.h: metres, camera
// optical frame for clouds, T_map_camera for poses; depth bytes are
// little-endian uint16 (value * depth_scale metres), cloud bytes
// little-endian float32 x, y, z.
#ifndef FLOORWATCH_SERVER_CONVERT_H_
#define FLOORWATCH_SERVER_CONVERT_H_

#include <string>

#include <grpcpp/support/status.h>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/detect/detection.h"
#include "core/geometry/types.h"
#include "floorwatch/v1/detector.pb.h"

namespace floorwatch::server {

// INVALID_ARGUMENT ("intrinsics: ...") unless CameraIntrinsics::Validate passes.
absl::StatusOr<CameraIntrinsics> IntrinsicsFromProto(const v1::CameraIntrinsics& k);
void IntrinsicsToProto(const CameraIntrinsics& k, v1::CameraIntrinsics* out);

// INVALID_ARGUMENT for a NaN/infinite translation or quaternion component,
// or |q| differing from 1 by more than 1e-3 ("frame.pose: ...").
absl::StatusOr<Pose> PoseFromProto(const v1::Pose& pose);
void PoseToProto(const Pose& pose, v1::Pose* out);

// The core frame of a request frame. INVALID_ARGUMENT: no depth or cloud;
// depth bytes != 2 * width * height of the intrinsics ("truncated" or
// "oversized" in the message); cloud bytes != 12 * width * height; an
// organised cloud whose size differs from the intrinsics; a non-finite
// timestamp; a bad pose; a missing pose when `require_pose`. depth_scale 0
// means 0.001 m; negative or non-finite is INVALID_ARGUMENT.
absl::StatusOr<Frame> FrameFromProto(const v1::Frame& frame, const CameraIntrinsics& intrinsics,
                                     double depth_scale, bool require_pose);

// Encodes a depth image as the API's little-endian bytes (client side).
std::string EncodeDepth(const DepthImage& depth);
// Encodes an XYZ cloud as the API's little-endian float32 triplets.
std::string EncodeCloud(const PointCloud& cloud);
// The API frame of a core frame (client side): timestamp_s, the pose when
// T_map_camera is set, and the depth image or, without one, the cloud
// (width/height kept). FrameFromProto(FrameToProto(f)) gives f back.
// want_patches is left unset.
void FrameToProto(const Frame& frame, v1::Frame* out);

void DetectionToProto(const Detection& d, v1::Detection* out);
// Detections split into kept / map_rejected, patches (when `patches`),
// timings, diagnostics and point counts.
void DetectionResultToProto(const DetectionResult& r, bool patches, v1::FrameResult* out);

grpc::Status ToGrpcStatus(const absl::Status& status);

// A client's id for an error message: quoted, control and non-ASCII bytes
// escaped, cut to its first 64 bytes with its length when longer (a status
// message travels as a header, and a whole 10 kB id would push it past the
// client's 8 kB metadata limit, turning NOT_FOUND into RESOURCE_EXHAUSTED).
std::string QuoteId(const std::string& id);

// A byte below 0x20 or 0x7f: refused in ids the log stores (a NUL would cut
// an id short in tools that read C strings; a newline would forge a line in
// logs that print it).
bool HasControlByte(const std::string& s);

}  // namespace floorwatch::server

#endif  // FLOORWATCH_SERVER_CONVERT_H_

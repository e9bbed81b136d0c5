// One handler per RPC of floorwatch.v1.FallDetector (Cartographer's
// cloud/internal/handlers layout). Each creates the call's reactor; the
// reactor deletes itself when the call is done.
#ifndef FLOORWATCH_SERVER_HANDLERS_HANDLERS_H_
#define FLOORWATCH_SERVER_HANDLERS_HANDLERS_H_

#include <grpcpp/grpcpp.h>

#include "floorwatch/v1/detector.grpc.pb.h"
#include "server/service.h"

namespace floorwatch::server {

// Patrol: session start, then frames processed one at a time on the pool.
// Patrol's messages are serialised (a raw method, server/service.h).
grpc::ServerBidiReactor<grpc::ByteBuffer, grpc::ByteBuffer>* NewPatrolHandler(
    ServiceState* state, grpc::CallbackServerContext* ctx);
// DetectFrame: one frame on the pool, no session.
grpc::ServerUnaryReactor* HandleDetectFrame(ServiceState* state, grpc::CallbackServerContext* ctx,
                                            const v1::DetectFrameRequest* request,
                                            v1::DetectFrameResponse* response);
// WatchAlerts: the log after a sequence, then live events.
grpc::ServerWriteReactor<v1::AlertEvent>* NewWatchAlertsHandler(
    ServiceState* state, grpc::CallbackServerContext* ctx, const v1::WatchAlertsRequest* request);
grpc::ServerUnaryReactor* HandleListAlerts(ServiceState* state, grpc::CallbackServerContext* ctx,
                                           const v1::ListAlertsRequest* request,
                                           v1::ListAlertsResponse* response);
// ResolveAlert: an operator's resolution, logged and applied to the fusion.
grpc::ServerUnaryReactor* HandleResolveAlert(ServiceState* state, grpc::CallbackServerContext* ctx,
                                             const v1::ResolveAlertRequest* request,
                                             v1::ResolveAlertResponse* response);
grpc::ServerUnaryReactor* HandleGetServerInfo(ServiceState* state,
                                              grpc::CallbackServerContext* ctx,
                                              const v1::GetServerInfoRequest* request,
                                              v1::ServerInfo* response);

// A reactor that finishes at once with `status` (for refused calls).
template <typename Request, typename Response>
class RefusedBidiReactor final : public grpc::ServerBidiReactor<Request, Response> {
 public:
  explicit RefusedBidiReactor(const grpc::Status& status) { this->Finish(status); }
  void OnDone() override { delete this; }
};

}  // namespace floorwatch::server

#endif  // FLOORWATCH_SERVER_HANDLERS_HANDLERS_H_

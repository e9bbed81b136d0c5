// ListAlerts: active alerts and recently cleared ones, from the log.
#include <cmath>

#include "server/convert.h"
#include "server/handlers/handlers.h"

namespace floorwatch::server {

grpc::ServerUnaryReactor* HandleListAlerts(ServiceState* state, grpc::CallbackServerContext* ctx,
                                           const v1::ListAlertsRequest* request,
                                           v1::ListAlertsResponse* response) {
  grpc::ServerUnaryReactor* reactor = ctx->DefaultReactor();
  grpc::Status auth = state->CheckAuth(ctx);
  if (!auth.ok()) {
    reactor->Finish(auth);
    return reactor;
  }
  if (!std::isfinite(request->recent_s()) || request->recent_s() < 0) {
    reactor->Finish(grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "recent_s must be >= 0"));
    return reactor;
  }
  const int64_t since =
      request->recent_s() > 0 ? NowUnixMs() - static_cast<int64_t>(request->recent_s() * 1000.0)
                              : INT64_MAX;
  auto alerts = state->alert_log->ListAlerts(request->site_id(), since);
  if (!alerts.ok()) {
    reactor->Finish(ToGrpcStatus(alerts.status()));
    return reactor;
  }
  for (v1::Alert& a : *alerts) *response->add_alerts() = std::move(a);
  response->set_last_sequence(state->alert_log->LastSequence());
  reactor->Finish(grpc::Status::OK);
  return reactor;
}

}  // namespace floorwatch::server

// ListAlerts: active alerts and recently cleared ones, from the log.
#include <cmath>

#include "absl/strings/str_cat.h"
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
  const double recent_s = request->only_active()      ? 0.0
                          : request->recent_s() == 0.0 ? state->config.recent_alerts_s()
                                                       : request->recent_s();
  if (!std::isfinite(recent_s) || recent_s < 0) {
    reactor->Finish(grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, "recent_s must be >= 0"));
    return reactor;
  }
  if (!request->site_id().empty() && state->sites.find(request->site_id()) == state->sites.end()) {
    reactor->Finish(grpc::Status(grpc::StatusCode::NOT_FOUND,
                                 absl::StrCat("unknown site/map id ", QuoteId(request->site_id()))));
    return reactor;
  }
  // recent_s beyond the Unix epoch's age (or any huge value) lists everything.
  const double now_ms = static_cast<double>(NowUnixMs());
  const double window_ms = recent_s * 1000.0;
  const int64_t since = recent_s <= 0 ? INT64_MAX
                        : window_ms >= now_ms   ? 0
                                                : NowUnixMs() - static_cast<int64_t>(window_ms);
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

// ResolveAlert: an operator marks an alert as handled (proto/ has the
// contract). The alert's state is read and the CLEARED event appended under
// the site's lock, so the resolution is ordered with the fusion's own events
// of that alert; then the site's fusion forgets the person. It runs on the
// gRPC callback thread: one SQLite read and one durable append, as rare as
// an operator's click.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "server/convert.h"
#include "server/handlers/handlers.h"

namespace floorwatch::server {

namespace {

constexpr size_t kMaxResolvedByBytes = 128;

std::string HowCleared(const v1::Alert& a) {
  if (!a.merged_into().empty()) return absl::StrCat("merged into ", a.merged_into());
  return "its place was seen empty";
}

}  // namespace

grpc::ServerUnaryReactor* HandleResolveAlert(ServiceState* state, grpc::CallbackServerContext* ctx,
                                             const v1::ResolveAlertRequest* request,
                                             v1::ResolveAlertResponse* response) {
  grpc::ServerUnaryReactor* reactor = ctx->DefaultReactor();
  auto finish = [reactor](grpc::StatusCode code, const std::string& msg) {
    reactor->Finish(grpc::Status(code, msg));
    return reactor;
  };
  grpc::Status auth = state->CheckAuth(ctx);
  if (!auth.ok()) {
    reactor->Finish(auth);
    return reactor;
  }
  if (request->alert_id().empty()) {
    return finish(grpc::StatusCode::INVALID_ARGUMENT, "alert_id is required");
  }
  if (HasControlByte(request->alert_id()) || HasControlByte(request->resolved_by())) {
    return finish(grpc::StatusCode::INVALID_ARGUMENT,
                  "alert_id and resolved_by must not hold control characters");
  }
  if (request->resolved_by().empty() || request->resolved_by().size() > kMaxResolvedByBytes) {
    return finish(grpc::StatusCode::INVALID_ARGUMENT,
                  absl::StrCat("resolved_by must name who resolves the alert (1..", kMaxResolvedByBytes,
                               " bytes, got ", request->resolved_by().size(), ")"));
  }
  auto found = state->alert_log->GetAlert(request->alert_id());
  if (!found.ok()) {
    reactor->Finish(ToGrpcStatus(found.status()));
    return reactor;
  }
  if (!found->has_value()) {
    return finish(grpc::StatusCode::NOT_FOUND,
                  absl::StrCat("no alert ", QuoteId(request->alert_id()), " in the alert log"));
  }
  const std::string alert_id = request->alert_id();
  const std::string site_id = (*found)->site_id();
  const std::string resolved_event_id = absl::StrCat(alert_id, "/RESOLVED");

  // Checks the alert again and appends the resolution (under the site's
  // lock when the site is configured in this run).
  auto log = [&]() -> absl::Status {
    // Events of the site the log refused earlier go first: one of them may
    // be this alert's UPDATED or CLEARED.
    if (state->sites.count(site_id) != 0) {
      auto flushed = state->PublishEvents(site_id, {});
      if (!flushed.ok()) return flushed.status();
    }
    auto now = state->alert_log->GetAlert(alert_id);
    if (!now.ok()) return now.status();
    if (!now->has_value()) return absl::NotFoundError(absl::StrCat("no alert ", QuoteId(alert_id)));
    const v1::Alert& a = **now;
    if (!a.active()) {
      if (a.resolved_by().empty()) {
        return absl::FailedPreconditionError(
            absl::StrCat("alert '", alert_id, "' was already cleared by the fusion (", HowCleared(a),
                         ") at ", a.cleared_unix_ms(), " ms"));
      }
      // Already resolved: the first resolution stands (a retried call).
      auto first = state->alert_log->FindEvent(resolved_event_id);
      if (!first.ok()) return first.status();
      if (first->has_value()) *response->mutable_event() = **first;
      *response->mutable_alert() = a;
      return absl::OkStatus();
    }
    v1::AlertEvent e;
    e.set_event_id(resolved_event_id);
    e.set_type(v1::AlertEvent::CLEARED);
    e.set_alert_id(alert_id);
    e.set_site_id(a.site_id());
    *e.mutable_position() = a.position();
    e.set_num_detections(a.num_detections());
    e.set_resolved_by(request->resolved_by());
    size_t appended = 0;
    auto stored = state->hub->Publish({e}, &appended);
    state->counters.alerts_logged.fetch_add(appended);
    if (!stored.ok()) return stored.status();
    *response->mutable_event() = stored->at(0);
    auto after = state->alert_log->GetAlert(alert_id);
    if (!after.ok()) return after.status();
    if (after->has_value()) *response->mutable_alert() = **after;
    return absl::OkStatus();
  };

  absl::Status s;
  auto site = state->sites.find(site_id);
  if (site == state->sites.end()) {
    s = log();  // a site no longer configured: the log only
  } else {
    s = site->second->Resolve(state->PersonOf(site_id, alert_id), log).status();
  }
  reactor->Finish(ToGrpcStatus(s));
  return reactor;
}

}  // namespace floorwatch::server

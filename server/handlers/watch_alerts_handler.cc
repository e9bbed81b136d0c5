// WatchAlerts: replays the durable log after the subscriber's sequence,
// then follows it live. Events are always read back from the log (never
// from memory), so what a subscriber receives is exactly the log's order
// and a reconnect with the last sequence it saw misses nothing.
#include <deque>
#include <mutex>

#include "absl/strings/str_cat.h"
#include "server/convert.h"
#include "server/handlers/handlers.h"

namespace floorwatch::server {
namespace {

constexpr int kBatch = 64;

class WatchAlertsReactor final : public grpc::ServerWriteReactor<v1::AlertEvent> {
 public:
  WatchAlertsReactor(ServiceState* state, grpc::CallbackServerContext* ctx,
                     const v1::WatchAlertsRequest* request)
      : state_(state), last_sent_(request->after_sequence()), site_id_(request->site_id()) {
    grpc::Status auth = state_->CheckAuth(ctx);
    // A new subscription while the server drains is refused at once, as new
    // Patrol and DetectFrame calls are: the log is durable, so the
    // subscriber resumes from the same after_sequence on the next server and
    // misses nothing. Subscribers already following get what is logged, then
    // UNAVAILABLE (PumpLocked).
    if (auth.ok() && state_->draining.load()) {
      auth = grpc::Status(grpc::StatusCode::UNAVAILABLE, "server is shutting down");
    }
    if (auth.ok() && !site_id_.empty() && state_->sites.count(site_id_) == 0) {
      auth = grpc::Status(grpc::StatusCode::NOT_FOUND,
                          "site_id: unknown site/map id " + QuoteId(site_id_));
    }
    // A sequence this log never reached: the subscriber resumes from
    // another (or a reset) log, and would silently get nothing until this
    // one caught up. It is told, and chooses where to start again.
    if (const uint64_t last = state_->hub->log()->LastSequence();
        auth.ok() && request->after_sequence() > last) {
      auth = grpc::Status(grpc::StatusCode::OUT_OF_RANGE,
                          absl::StrCat("after_sequence ", request->after_sequence(),
                                       " is beyond the last event of this server's log (", last,
                                       "): the log was reset or replaced; resume from 0 to get "
                                       "every event it holds"));
    }
    if (!auth.ok()) {
      std::lock_guard<std::mutex> lock(mu_);
      FinishLocked(auth);
      return;
    }
    // Not under mu_: the hub calls Pump() under its own lock (lock order hub -> reactor).
    // Until ready_ is set nothing finishes the call, so OnDone cannot run
    // (and delete this) while the constructor is still using the object.
    const uint64_t id = state_->hub->Subscribe([this] { Pump(); });
    std::lock_guard<std::mutex> lock(mu_);
    subscription_ = id;
    subscribed_ = true;
    ready_ = true;
    PumpLocked();
  }

  void OnWriteDone(bool ok) override {
    std::lock_guard<std::mutex> lock(mu_);
    writing_ = false;
    if (!ok) {
      FinishLocked(grpc::Status(grpc::StatusCode::CANCELLED, "stream closed"));
      return;
    }
    last_sent_ = pending_.front().sequence();
    pending_.pop_front();
    PumpLocked();
  }

  void OnCancel() override {
    std::lock_guard<std::mutex> lock(mu_);
    cancelled_ = true;
    if (ready_ && !writing_) FinishLocked(grpc::Status(grpc::StatusCode::CANCELLED, "cancelled"));
  }

  void OnDone() override {
    if (subscribed_) state_->hub->Unsubscribe(subscription_);
    delete this;
  }

 private:
  void Pump() {
    std::lock_guard<std::mutex> lock(mu_);
    PumpLocked();
  }

  void PumpLocked() {
    if (!ready_ || finished_ || writing_) return;
    if (cancelled_) {
      FinishLocked(grpc::Status(grpc::StatusCode::CANCELLED, "cancelled"));
      return;
    }
    if (pending_.empty()) {
      auto events = state_->hub->log()->ReadAfter(last_sent_, site_id_, kBatch);
      if (!events.ok()) {
        FinishLocked(ToGrpcStatus(events.status()));
        return;
      }
      for (v1::AlertEvent& e : *events) pending_.push_back(std::move(e));
    }
    if (pending_.empty()) {
      if (state_->draining.load()) {
        FinishLocked(grpc::Status(grpc::StatusCode::UNAVAILABLE, "server is shutting down"));
      }
      return;  // idle until the hub notifies
    }
    writing_ = true;
    StartWrite(&pending_.front());
  }

  void FinishLocked(const grpc::Status& status) {
    if (finished_) return;
    finished_ = true;
    Finish(status);
  }

  ServiceState* const state_;
  std::mutex mu_;
  uint64_t last_sent_;
  const std::string site_id_;
  std::deque<v1::AlertEvent> pending_;
  bool writing_ = false;
  bool finished_ = false;
  bool cancelled_ = false;
  bool subscribed_ = false;
  bool ready_ = false;
  uint64_t subscription_ = 0;
};

}  // namespace

grpc::ServerWriteReactor<v1::AlertEvent>* NewWatchAlertsHandler(
    ServiceState* state, grpc::CallbackServerContext* ctx, const v1::WatchAlertsRequest* request) {
  return new WatchAlertsReactor(state, ctx, request);
}

}  // namespace floorwatch::server

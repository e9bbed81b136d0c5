// GetServerInfo: version, detector and models, sites, sessions, counters.
#include "server/handlers/handlers.h"

#include "core/common/version.h"

namespace floorwatch::server {

grpc::ServerUnaryReactor* HandleGetServerInfo(ServiceState* state,
                                              grpc::CallbackServerContext* ctx,
                                              const v1::GetServerInfoRequest* request,
                                              v1::ServerInfo* response) {
  grpc::ServerUnaryReactor* reactor = ctx->DefaultReactor();
  grpc::Status auth = state->CheckAuth(ctx);
  if (!auth.ok()) {
    reactor->Finish(auth);
    return reactor;
  }
  response->set_version(FLOORWATCH_VERSION);
  response->set_git_revision(GitRevision());
  response->set_detector(state->detector_name);
  for (const v1::ModelInfo& m : state->models) *response->add_models() = m;
  for (const auto& [id, site] : state->sites) {
    v1::SiteInfo* s = response->add_sites();
    s->set_site_id(id);
    s->set_map_path(site->map_path());
    s->set_width(site->map().width);
    s->set_height(site->map().height);
    s->set_resolution_m(site->map().resolution);
    s->set_active_sessions(site->active_sessions().load());
    s->set_validated_people(static_cast<int>(site->People().size()));
  }
  response->set_active_sessions(state->active_sessions.load());
  v1::Counters* c = response->mutable_counters();
  c->set_sessions_created(state->counters.sessions_created.load());
  c->set_sessions_destroyed(state->counters.sessions_destroyed.load());
  c->set_sessions_idle_expired(state->counters.sessions_idle_expired.load());
  c->set_frames_processed(state->counters.frames_processed.load());
  c->set_frames_rejected(state->counters.frames_rejected.load());
  c->set_detect_frame_calls(state->counters.detect_frame_calls.load());
  c->set_alerts_logged(state->counters.alerts_logged.load());
  c->set_alerts_unlogged(state->UnloggedCount());
  c->set_alerts_adopted(state->adopted_alerts);
  c->set_watchers(state->hub->subscribers());
  response->set_serving(state->loaded.load() && !state->draining.load());
  response->set_workers(state->pool->size());
  response->set_max_sessions(state->config.max_sessions());
  response->set_max_frame_bytes(state->config.max_frame_bytes());
  response->set_max_fps(state->config.max_fps());
  response->set_started_unix_ms(state->started_unix_ms);
  response->set_resident_bytes(ResidentBytes());
  reactor->Finish(grpc::Status::OK);
  return reactor;
}

}  // namespace floorwatch::server

// The service client commands of `floorwatch`:
//
//   floorwatch stream SEQUENCE --server ADDR [--site ID] [--robot ID] [--rate recorded|max]
//       Streams a sequence (dataset format, with poses) as one Patrol
//       session; shows a progress bar, prints each frame's detections and
//       the site's validated people, and a latency summary.
//   floorwatch watch --server ADDR [--after SEQ] [--site ID] [--state-file F] [--count N]
//       Subscribes to alerts and prints one line per event; reconnects with
//       backoff after a failure and resumes after the last sequence seen
//       (kept in --state-file across runs when given).
//   floorwatch status --server ADDR [--health]
//       Server version, detector, sites, sessions, counters and alerts; with
//       --health only the standard health check (exit 0 when SERVING).
//   floorwatch loadtest --server ADDR --robots N --seconds S --fps F [--sequence DIR]
//       N concurrent Patrol streams on a loopback server; prints frames/s,
//       p50/p99 frame latency (nearest rank, core/common/percentile.h) and
//       server memory per session. Each robot is a
//       camera at F fps: a frame due while the previous one is still in
//       flight is skipped (counted), never sent late in a burst.
//
// Common options: --token (or FLOORWATCH_TOKEN) sends `authorization:
// Bearer <token>`; --tls-ca enables TLS with that CA, --tls-cert/--tls-key
// present a client certificate (mTLS).
#include <algorithm>
#include <atomic>
#include <csignal>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <future>
#include <iostream>
#include <iterator>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "client/cli_checks.h"
#include "client/commands.h"
#include "client/connection.h"
#include "client/patrol_png.h"
#include "core/common/percentile.h"
#include "core/io/sequence.h"
#include "core/io/text_formats.h"
#include "floorwatch/v1/detector.grpc.pb.h"
#include "server/convert.h"
#include "server/health_check.h"

namespace floorwatch::cli {
namespace {

using Clock = std::chrono::steady_clock;

// What to do about the failures people meet first (docs/service.md, "When
// the server misbehaves"); empty when there is nothing to add.
std::string StatusHint(const grpc::Status& s) {
  const std::string& m = s.error_message();
  switch (s.error_code()) {
    case grpc::StatusCode::UNAUTHENTICATED:
      return " (the server wants a bearer token: --token TOKEN or $FLOORWATCH_TOKEN)";
    case grpc::StatusCode::NOT_FOUND:
      if (absl::StrContains(m, "unknown site/map id")) {
        return " (--site ID names one of the server's sites; `floorwatch status` lists them)";
      }
      return "";
    case grpc::StatusCode::UNAVAILABLE:
      if (absl::StrContains(m, "keepalive watchdog timeout")) {
        return " (the server stopped answering: frozen, or the network to it is down)";
      }
      if (absl::StrContains(m, "Ssl handshake failed") || absl::StrContains(m, "wrong version number")) {
        return " (TLS failed: the server may be plaintext (drop --tls-*), or --tls-ca is not its CA)";
      }
      if (absl::StrContains(m, "Socket closed")) {
        return " (the server closed the connection: if it uses TLS, pass --tls-ca)";
      }
      if (absl::StrContains(m, "Connection refused")) return " (is floorwatch-server running at --server?)";
      return "";
    default:
      return "";
  }
}

std::string StatusText(const grpc::Status& s) {
  static const char* kNames[] = {"OK", "CANCELLED", "UNKNOWN", "INVALID_ARGUMENT",
                                 "DEADLINE_EXCEEDED", "NOT_FOUND", "ALREADY_EXISTS",
                                 "PERMISSION_DENIED", "RESOURCE_EXHAUSTED", "FAILED_PRECONDITION",
                                 "ABORTED", "OUT_OF_RANGE", "UNIMPLEMENTED", "INTERNAL",
                                 "UNAVAILABLE", "DATA_LOSS", "UNAUTHENTICATED"};
  const int code = static_cast<int>(s.error_code());
  const char* name = code >= 0 && code <= 16 ? kNames[code] : "?";
  return absl::StrFormat("%s: %s%s", name, s.error_message(), StatusHint(s));
}

const char* TypeName(v1::AlertEvent::Type t) {
  switch (t) {
    case v1::AlertEvent::CONFIRMED: return "CONFIRMED";
    case v1::AlertEvent::UPDATED: return "UPDATED";
    case v1::AlertEvent::CLEARED: return "CLEARED";
    default: return "UNSPECIFIED";
  }
}

// " merged into <alert>" for an alert cleared by a merge, " resolved by
// <who>" for one an operator resolved, else "".
std::string ClearedNote(const std::string& merged_into, const std::string& resolved_by) {
  if (!merged_into.empty()) return " merged into " + merged_into;
  if (!resolved_by.empty()) return " resolved by " + resolved_by;
  return "";
}

// The next message of a server-streaming call. A message that does not
// parse (protobuf refuses, among others, a string field that is not UTF-8)
// makes Read return false just as the end of the stream does, and gRPC's
// Finish then waits for the messages after it, which nobody reads: the
// call would hang for good (found by tests/fuzz client_replies). A stream
// that has ended answers every Read with false at once, so after a false
// up to kMaxUnreadable more Reads tell the two apart: a message after the
// false means the false was one that did not parse, counted in
// *unreadable. (Only for streams whose server goes on writing without
// being asked, as WatchAlerts does: on Patrol the next answer waits for
// the next frame.)
constexpr int kMaxUnreadable = 64;
template <typename Reader, typename Message>
bool ReadNext(Reader* reader, Message* m, int* unreadable) {
  if (reader->Read(m)) return true;
  for (int k = 1; k <= kMaxUnreadable; ++k) {
    if (reader->Read(m)) {
      *unreadable += k;
      return true;
    }
  }
  return false;
}

// ---------------------------------------------------------------- frames

v1::SessionStart MakeStart(const std::string& robot, const std::string& site,
                           const CameraIntrinsics& k, double depth_scale) {
  v1::SessionStart s;
  s.set_robot_id(robot);
  s.set_site_id(site);
  server::IntrinsicsToProto(k, s.mutable_intrinsics());
  s.set_depth_scale(depth_scale);
  return s;
}

void ProgressBar(size_t done, size_t total, double fps) {
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] "
            << done << "/" << total << absl::StrFormat("  %.1f fps ", fps) << std::flush;
}

// ---------------------------------------------------------------- stream

struct StreamArgs {
  Connection conn;
  std::string sequence;
  std::string site;
  std::string robot = "robot-1";
  std::string rate = "recorded";
  bool quiet = false;
  std::string png;  // picture of the patrol (needs the sequence's map)
};

// Set by the first SIGINT or SIGTERM during `stream`: the patrol then ends
// as if the sequence had, so the summary is printed and the server runs its
// end-of-patrol validation; the handler restores the default, so a second
// signal ends the program at once.
std::atomic<int> g_stream_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void OnStreamSignal(int sig) {
  g_stream_signal.store(sig);
  std::signal(sig, SIG_DFL);
}

// A server note with its numbers taken out ("robot r1 already sent a frame
// at 12.5 s ..." and "... at 12.6 s ..." are one kind): stream reports each
// kind once when it first comes, and how many frames carried it at the end.
std::string NoteKind(const std::string& note) {
  std::string kind;
  for (size_t i = 0; i < note.size();) {
    if (absl::ascii_isdigit(static_cast<unsigned char>(note[i]))) {
      while (i < note.size() && (absl::ascii_isdigit(static_cast<unsigned char>(note[i])) ||
                                 (note[i] == '.' && i + 1 < note.size() &&
                                  absl::ascii_isdigit(static_cast<unsigned char>(note[i + 1]))))) {
        ++i;
      }
      kind += '#';
    } else {
      kind += note[i++];
    }
  }
  return kind;
}

int RunStream(const StreamArgs& a) {
  auto seq = Sequence::Open(a.sequence);
  if (!seq.ok()) {
    std::cerr << "floorwatch stream: " << seq.status().message() << "\n";
    return 1;
  }
  if (a.rate != "recorded" && a.rate != "max") {
    std::cerr << "floorwatch stream: --rate must be recorded or max\n";
    return 2;
  }
  const std::string site = a.site.empty() ? seq->info().name : a.site;
  std::string error;
  auto channel = a.conn.Channel(&error);
  if (!channel) {
    std::cerr << "floorwatch stream: " << error << "\n";
    return 1;
  }
  auto stub = v1::FallDetector::NewStub(channel);
  grpc::ClientContext ctx;
  a.conn.Prepare(&ctx);
  auto stream = stub->Patrol(&ctx);
  v1::PatrolRequest req;
  *req.mutable_start() = MakeStart(a.robot, site, seq->info().camera, seq->info().depth_scale);
  v1::PatrolResponse resp;
  if (!stream->Write(req) || !stream->Read(&resp) || !resp.has_started()) {
    stream->WritesDone();
    const grpc::Status status = stream->Finish();
    std::cerr << "floorwatch stream: "
              << (status.ok() ? std::string("the server did not answer the session start with "
                                            "`started` (is it a floorwatch-server?)")
                              : StatusText(status))
              << "\n";
    return 1;
  }
  // The server's frame-rate limit: 0 (none) or 0.001..10000 fps, a frame
  // at least every 1000 s (its config allows up to 10000). Anything else
  // (NaN, negative, a rate whose period overflows the clock; found by
  // tests/fuzz client_replies) is not a limit this client can keep: it says
  // so and sends as fast as the server answers, as --rate max does without
  // a limit.
  double max_fps = resp.started().max_fps();
  if (max_fps != 0 && !(max_fps >= 0.001 && max_fps <= 10000)) {
    std::cerr << absl::StrFormat(
        "floorwatch stream: the server's max_fps %g is not a frame rate this client can keep "
        "(0.001..10000); frames are sent as fast as it answers\n",
        max_fps);
    max_fps = 0;
  }
  std::cerr << absl::StrFormat("session %s on site %s, detector %s, %zu frames\n",
                               resp.started().session_id(), site, resp.started().detector(),
                               seq->size());
  std::vector<double> latencies;
  PatrolPicture picture;
  v1::FrameResult last;
  size_t alerts = 0;
  // The server's notes by kind (NoteKind): frames that carried it, and the
  // first text, in the order first seen.
  std::vector<std::pair<std::string, size_t>> notes;
  std::map<std::string, size_t> note_index;
  const auto begin = Clock::now();
  const double t0 = seq->size() ? seq->frames()[0].timestamp : 0.0;
  auto next_send = Clock::now();
  // The stream ended before the sequence did, by the server (a status) or by
  // an answer that does not parse.
  bool cut_short = false;
  g_stream_signal.store(0);
  std::signal(SIGINT, OnStreamSignal);
  std::signal(SIGTERM, OnStreamSignal);
  // The next frame is read, decoded and put into its request on a second
  // thread while the server works on the current one, so the stream's rate
  // is the server's round trip, not the round trip plus the file's decoding
  // (the demo patrol, 512x424 PNGs: docs/service.md, "stream").
  struct Prepared {
    absl::StatusOr<Frame> frame;
    v1::PatrolRequest request;
  };
  const auto prepare = [&seq](size_t j) {
    Prepared p{seq->LoadFrame(j), {}};
    if (p.frame.ok()) server::FrameToProto(*p.frame, p.request.mutable_frame());
    return p;
  };
  // async | deferred: where no thread can be started, libstdc++ runs the
  // load at get() instead of throwing.
  constexpr auto kPolicy = std::launch::async | std::launch::deferred;
  std::future<Prepared> next;
  if (seq->size() > 0) next = std::async(kPolicy, prepare, 0);
  for (size_t i = 0; i < seq->size() && g_stream_signal.load() == 0; ++i) {
    Prepared current = next.get();
    if (current.frame.ok() && i + 1 < seq->size()) next = std::async(kPolicy, prepare, i + 1);
    const absl::StatusOr<Frame>& frame = current.frame;
    if (!frame.ok()) {
      std::cerr << "\nfloorwatch stream: " << frame.status().message() << "\n";
      break;
    }
    if (a.rate == "recorded") {
      std::this_thread::sleep_until(
          begin + std::chrono::duration_cast<Clock::duration>(
                      std::chrono::duration<double>(frame->timestamp - t0)));
    } else if (max_fps > 0) {  // as fast as the server's frame-rate limit allows
      std::this_thread::sleep_until(next_send);
      next_send = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(1.0 / max_fps));
    }
    if (g_stream_signal.load() != 0) break;
    const auto sent = Clock::now();
    if (!stream->Write(current.request) || !stream->Read(&resp)) {
      cut_short = true;
      break;
    }
    latencies.push_back(std::chrono::duration<double, std::milli>(Clock::now() - sent).count());
    last = resp.frame();
    if (frame->T_map_camera) picture.path.push_back(frame->T_map_camera->translation().head<2>());
    for (const v1::Detection& d : last.kept()) picture.kept.emplace_back(d.centroid().x(), d.centroid().y());
    for (const v1::Detection& d : last.map_rejected()) {
      picture.rejected.emplace_back(d.centroid().x(), d.centroid().y());
    }
    std::set<size_t> noted;  // a kind counts once a frame
    for (const std::string& note : last.diagnostics()) {
      const std::string kind = NoteKind(note);
      auto [it, first] = note_index.emplace(kind, notes.size());
      if (first) {
        notes.emplace_back(note, 0);
        if (!a.quiet) std::cerr << "\r" << std::string(60, ' ') << "\r";
        std::cerr << absl::StrFormat("frame %zu: server note: %s\n", i, note);
      }
      if (noted.insert(it->second).second) ++notes[it->second].second;
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - begin).count();
    if (!a.quiet) ProgressBar(i + 1, seq->size(), elapsed > 0 ? (i + 1) / elapsed : 0.0);
    if (last.kept_size() + last.map_rejected_size() + last.alerts_size() > 0) {
      if (!a.quiet) std::cerr << "\r" << std::string(60, ' ') << "\r";
      std::cout << absl::StrFormat("frame %zu t=%.3f:", i, last.timestamp_s());
      for (const v1::Detection& d : last.kept()) {
        std::cout << absl::StrFormat(" person (%.2f, %.2f) score %.2f;", d.centroid().x(),
                                     d.centroid().y(), d.score());
      }
      for (const v1::Detection& d : last.map_rejected()) {
        std::cout << absl::StrFormat(" map-rejected (%.2f, %.2f) %s;", d.centroid().x(),
                                     d.centroid().y(), d.map_reason());
      }
      for (const v1::AlertEvent& e : last.alerts()) {
        ++alerts;
        std::cout << absl::StrFormat(" ALERT %s %s at (%.2f, %.2f) #%d%s;", TypeName(e.type()),
                                     e.alert_id(), e.position().x(), e.position().y(),
                                     e.sequence(), ClearedNote(e.merged_into(), e.resolved_by()));
      }
      std::cout << "\n";
    }
  }
  stream->WritesDone();
  grpc::Status status = stream->Finish();
  const int interrupted = g_stream_signal.load();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!a.quiet) std::cerr << "\n";
  if (interrupted != 0) {
    std::cerr << absl::StrFormat("floorwatch stream: %s after %zu of %zu frames; the patrol was ended\n",
                                 interrupted == SIGINT ? "interrupted (SIGINT)" : "terminated (SIGTERM)",
                                 latencies.size(), seq->size());
  }
  const double secs = std::chrono::duration<double>(Clock::now() - begin).count();
  std::cout << absl::StrFormat(
      "streamed %zu/%zu frames in %.1f s (%.1f fps); latency p50 %.1f ms, p99 %.1f ms; %zu alert "
      "events\n",
      latencies.size(), seq->size(), secs, secs > 0 ? latencies.size() / secs : 0.0,
      NearestRankPercentile(latencies, 0.5), NearestRankPercentile(latencies, 0.99), alerts);
  for (const auto& [note, frames] : notes) {
    std::cerr << absl::StrFormat("server note in %zu of %zu frames: %s%s\n", frames, latencies.size(),
                                 note, frames > 1 ? " (the first; the others alike)" : "");
  }
  // The server runs the site's pending validation when the patrol ends
  // (docs/service.md): the site's active alerts after it are the result.
  std::vector<Eigen::Vector2d> validated;
  bool listed = false;
  if (status.ok()) {
    grpc::ClientContext list_ctx;
    a.conn.Prepare(&list_ctx);
    list_ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
    v1::ListAlertsRequest list_req;
    list_req.set_site_id(site);
    v1::ListAlertsResponse list;
    if (stub->ListAlerts(&list_ctx, list_req, &list).ok()) {
      listed = true;
      int active = 0;
      for (const v1::Alert& p : list.alerts()) active += p.active();
      std::cout << "validated people: " << active << "\n";
      for (const v1::Alert& p : list.alerts()) {
        if (!p.active()) continue;
        std::cout << absl::StrFormat("  %s at (%.2f, %.2f) m, %d detections\n", p.alert_id(),
                                     p.position().x(), p.position().y(), p.num_detections());
        validated.emplace_back(p.position().x(), p.position().y());
      }
      std::cout << absl::StrFormat(
          "(%d at the last frame; the rest from the end-of-patrol validation or earlier patrols)\n",
          last.people_size());
    }
  }
  if (!listed) {
    std::cout << "validated people (at the last frame): " << last.people_size() << "\n";
    for (const v1::ValidatedPerson& p : last.people()) {
      std::cout << absl::StrFormat("  %s at (%.2f, %.2f) m, %d detections, seen %.1f..%.1f s\n",
                                   p.alert_id(), p.position().x(), p.position().y(),
                                   p.num_detections(), p.first_seen_s(), p.last_seen_s());
      validated.emplace_back(p.position().x(), p.position().y());
    }
  }
  bool png_failed = false;  // the stream ran; the exit code still says the picture is missing
  if (!a.png.empty()) {
    if (!seq->map()) {
      std::cerr << "floorwatch stream: --png needs a sequence with a map\n";
      png_failed = true;
    } else {
      picture.validated = validated;
      picture.truth = seq->people();
      const absl::Status written = WritePatrolPng(a.png, *seq->map(), picture);
      if (!written.ok()) {
        std::cerr << "floorwatch stream: " << written.message() << "\n";
        png_failed = true;
      } else {
        std::cout << "picture written to " << a.png << "\n";
      }
    }
  }
  if (!status.ok()) {
    std::cerr << "floorwatch stream: " << StatusText(status) << "\n";
    return 1;
  }
  if (cut_short && interrupted == 0) {
    std::cerr << absl::StrFormat(
        "floorwatch stream: the stream ended after %zu of %zu frames with the server's OK: it "
        "stopped answering, or sent an answer that is not a valid PatrolResponse\n",
        latencies.size(), seq->size());
  }
  if (interrupted != 0) return 128 + interrupted;  // as the shell reports a signal
  return latencies.size() == seq->size() && !png_failed ? 0 : 1;
}

// ---------------------------------------------------------------- watch

struct WatchArgs {
  Connection conn;
  uint64_t after = 0;
  std::string site;
  std::string state_file;
  int count = 0;       // stop after this many events (0 = never)
  double give_up_s = 0;  // stop after this long without a connection (0 = never)
};

int RunWatch(const WatchArgs& a) {
  uint64_t last = a.after;
  if (!a.state_file.empty()) {
    // Missing: start from --after (the file is made). Present: one
    // sequence number, else an error, never overwritten (it may be another
    // file given by mistake).
    std::ifstream in(a.state_file);
    if (in) {
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      uint64_t saved = 0;
      const std::string trimmed(absl::StripAsciiWhitespace(text));
      if (!trimmed.empty() && !absl::SimpleAtoi(trimmed, &saved)) {
        std::cerr << "floorwatch watch: --state-file " << a.state_file
                  << " does not hold a sequence number (one integer); not overwriting it\n";
        return 2;
      }
      last = std::max(last, saved);
    }
  }
  std::string error;
  auto channel = a.conn.Channel(&error);
  if (!channel) {
    std::cerr << "floorwatch watch: " << error << "\n";
    return 1;
  }
  auto stub = v1::FallDetector::NewStub(channel);
  int received = 0;
  bool state_warned = false;
  double backoff = 0.25;
  auto disconnected_since = Clock::now();
  for (;;) {
    grpc::ClientContext ctx;
    a.conn.Prepare(&ctx);
    if (a.give_up_s > 0) {
      // A port that accepts TCP but never answers holds a call in
      // CONNECTING for gRPC's 20 s connect timeout, past --give-up: the
      // connection is awaited here, up to the give-up time. READY, or a
      // failure (refused, no route: the call below then fails at once with
      // its reason), goes on to the call.
      const auto give_up_at =
          disconnected_since +
          std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(a.give_up_s));
      for (;;) {
        const grpc_connectivity_state state = channel->GetState(/*try_to_connect=*/true);
        if (state != GRPC_CHANNEL_IDLE && state != GRPC_CHANNEL_CONNECTING) break;
        if (Clock::now() >= give_up_at) {
          std::cerr << absl::StrFormat(
              "floorwatch watch: giving up: no connection to %s within --give-up %g s (the port "
              "accepts no gRPC connection)\n",
              a.conn.server, a.give_up_s);
          return 1;
        }
        const auto wait = std::min<Clock::duration>(give_up_at - Clock::now(), std::chrono::seconds(1));
        channel->WaitForStateChange(state, std::chrono::system_clock::now() + wait);
      }
    }
    v1::WatchAlertsRequest req;
    req.set_after_sequence(last);
    req.set_site_id(a.site);
    auto reader = stub->WatchAlerts(&ctx, req);
    // The request has been sent when WatchAlerts returns: READY now means it
    // went out on a connection, so the server was reached (even if it sends
    // no event before the connection drops).
    const bool reached = channel->GetState(false) == GRPC_CHANNEL_READY;
    v1::AlertEvent e;
    bool got_any = false;
    int unreadable = 0;
    while (ReadNext(reader.get(), &e, &unreadable)) {
      if (unreadable > 0) {
        std::cerr << absl::StrFormat(
            "floorwatch watch: skipped %d message(s) from the server that are not valid alert "
            "events (broken bytes, or a string field that is not UTF-8)\n",
            unreadable);
        unreadable = 0;
      }
      got_any = true;
      backoff = 0.25;
      if (e.sequence() <= last) continue;  // at-least-once: drop a redelivery
      last = e.sequence();
      std::cout << absl::StrFormat("#%d %s %s site=%s robot=%s at (%.2f, %.2f) m detections=%d "
                                   "t=%.3f event=%s%s\n",
                                   e.sequence(), TypeName(e.type()), e.alert_id(), e.site_id(),
                                   e.robot_id(), e.position().x(), e.position().y(),
                                   e.num_detections(), e.sensor_time_s(), e.event_id(),
                                   (e.merged_into().empty() ? "" : " merged_into=" + e.merged_into()) +
                                       (e.resolved_by().empty() ? "" : " resolved_by=" + e.resolved_by()))
                << std::flush;
      if (!a.state_file.empty()) {
        absl::Status w = WriteStringToFile(a.state_file, std::to_string(last));
        if (!w.ok() && !state_warned) {  // said once; the events still print
          std::cerr << "floorwatch watch: cannot save the position to --state-file: " << w.message()
                    << "\n";
          state_warned = true;
        }
      }
      if (a.count > 0 && ++received >= a.count) {
        ctx.TryCancel();
        reader->Finish();
        return 0;
      }
    }
    grpc::Status s = reader->Finish();
    if (s.error_code() == grpc::StatusCode::OUT_OF_RANGE && last > 0) {
      // The server's log does not reach our position: it was reset or
      // replaced. Missing an alert is worse than seeing one twice.
      std::cerr << "floorwatch watch: " << StatusText(s) << "; replaying its log from the start\n";
      last = 0;
      continue;
    }
    if (s.error_code() == grpc::StatusCode::UNAUTHENTICATED ||
        s.error_code() == grpc::StatusCode::PERMISSION_DENIED ||
        s.error_code() == grpc::StatusCode::INVALID_ARGUMENT ||
        s.error_code() == grpc::StatusCode::NOT_FOUND ||
        s.error_code() == grpc::StatusCode::UNIMPLEMENTED ||
        s.error_code() == grpc::StatusCode::OUT_OF_RANGE) {
      std::cerr << "floorwatch watch: " << StatusText(s) << "\n";
      return 1;
    }
    // --give-up counts the time without a connection: from the end of a
    // call that reached the server (it used to be from the last event, so a
    // watch quiet for longer than --give-up gave up at the first drop).
    if (reached || got_any) disconnected_since = Clock::now();
    if (a.give_up_s > 0 &&
        std::chrono::duration<double>(Clock::now() - disconnected_since).count() > a.give_up_s) {
      std::cerr << "floorwatch watch: giving up: " << StatusText(s) << "\n";
      return 1;
    }
    double pause = backoff;
    if (a.give_up_s > 0) {  // no sleeping past the give-up time
      const double left =
          a.give_up_s - std::chrono::duration<double>(Clock::now() - disconnected_since).count();
      pause = std::clamp(left + 0.05, 0.0, backoff);
    }
    std::cerr << absl::StrFormat("floorwatch watch: %s; reconnecting in %.2f s after #%d\n",
                                 StatusText(s), pause, last);
    std::this_thread::sleep_for(std::chrono::duration<double>(pause));
    backoff = std::min(5.0, backoff * 2);
  }
}

// ---------------------------------------------------------------- status

int RunStatus(const Connection& conn) {
  std::string error;
  auto channel = conn.Channel(&error);
  if (!channel) {
    std::cerr << "floorwatch status: " << error << "\n";
    return 1;
  }
  auto stub = v1::FallDetector::NewStub(channel);
  v1::ServerInfo info;
  {
    grpc::ClientContext ctx;
    conn.Prepare(&ctx);
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
    grpc::Status s = stub->GetServerInfo(&ctx, {}, &info);
    if (!s.ok()) {
      std::cerr << "floorwatch status: " << StatusText(s) << "\n";
      return 1;
    }
  }
  std::cout << absl::StrFormat("floorwatch-server %s (%s) %s\n", info.version(),
                               info.git_revision(), info.serving() ? "SERVING" : "NOT SERVING");
  std::cout << absl::StrFormat("detector: %s; workers %d; limits: %d sessions, %d bytes/frame, "
                               "%.1f fps\n",
                               info.detector(), info.workers(), info.max_sessions(),
                               info.max_frame_bytes(), info.max_fps());
  for (const v1::ModelInfo& m : info.models()) {
    std::cout << "model " << m.name() << ": " << m.path() << "\n";
  }
  for (const v1::SiteInfo& s : info.sites()) {
    std::cout << absl::StrFormat("site %s: map %s (%dx%d @ %.3f m), %d sessions, %d validated\n",
                                 s.site_id(), s.map_path(), s.width(), s.height(),
                                 s.resolution_m(), s.active_sessions(), s.validated_people());
  }
  const v1::Counters& c = info.counters();
  std::cout << absl::StrFormat(
      "sessions: %d active, %d created, %d destroyed; frames: %d processed, %d rejected; "
      "DetectFrame calls %d; alerts logged %d; watchers %d; resident %.1f MiB\n",
      info.active_sessions(), c.sessions_created(), c.sessions_destroyed(), c.frames_processed(),
      c.frames_rejected(), c.detect_frame_calls(), c.alerts_logged(), c.watchers(),
      info.resident_bytes() / 1048576.0);
  if (c.alerts_adopted() > 0) {
    std::cout << absl::StrFormat(
        "alerts taken over from an earlier server run (still active in the log at start): %d\n",
        c.alerts_adopted());
  }
  if (c.alerts_unlogged() > 0) {
    std::cout << absl::StrFormat(
        "WARNING: %d alert event(s) the alert log refused are held in memory (check the "
        "alert database's disk); they are logged before their site's next events\n",
        c.alerts_unlogged());
  }
  grpc::ClientContext ctx;
  conn.Prepare(&ctx);
  v1::ListAlertsRequest req;
  req.set_recent_s(3600);
  v1::ListAlertsResponse alerts;
  grpc::Status s = stub->ListAlerts(&ctx, req, &alerts);
  if (!s.ok()) {
    std::cerr << "floorwatch status: " << StatusText(s) << "\n";
    return 1;
  }
  std::cout << "alerts (active and cleared in the last hour), log at #" << alerts.last_sequence()
            << ":\n";
  for (const v1::Alert& a : alerts.alerts()) {
    std::cout << absl::StrFormat("  %s %s at (%.2f, %.2f) m, %d detections%s\n", a.alert_id(),
                                 a.active() ? "ACTIVE" : "cleared", a.position().x(),
                                 a.position().y(), a.num_detections(),
                                 ClearedNote(a.merged_into(), a.resolved_by()));
  }
  return 0;
}

// ---------------------------------------------------------------- resolve

int RunResolve(const Connection& conn, const std::string& alert_id, const std::string& by) {
  std::string error;
  auto channel = conn.Channel(&error);
  if (!channel) {
    std::cerr << "floorwatch resolve: " << error << "\n";
    return 1;
  }
  auto stub = v1::FallDetector::NewStub(channel);
  grpc::ClientContext ctx;
  conn.Prepare(&ctx);
  ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
  v1::ResolveAlertRequest req;
  req.set_alert_id(alert_id);
  req.set_resolved_by(by);
  v1::ResolveAlertResponse resp;
  grpc::Status s = stub->ResolveAlert(&ctx, req, &resp);
  if (!s.ok()) {
    std::cerr << "floorwatch resolve: " << StatusText(s) << "\n";
    // Bad arguments exit 2 like the other commands' usage errors.
    return s.error_code() == grpc::StatusCode::INVALID_ARGUMENT ? 2 : 1;
  }
  std::cout << absl::StrFormat("%s resolved by %s (event #%d) at (%.2f, %.2f) m\n",
                               resp.alert().alert_id(), resp.alert().resolved_by(),
                               resp.event().sequence(), resp.alert().position().x(),
                               resp.alert().position().y());
  return 0;
}

// ---------------------------------------------------------------- loadtest

struct LoadArgs {
  Connection conn;
  int robots = 2;
  double seconds = 60;
  double fps = 15;
  std::string sequence;
  std::string site;
};

bool IsLoopback(const std::string& a) {
  return absl::StartsWith(a, "127.") || absl::StartsWith(a, "localhost:") ||
         absl::StartsWith(a, "[::1]:") || absl::StartsWith(a, "unix:");
}

// A synthetic Kinect v2 frame of an empty floor: camera 1 m up, pitched
// 30 degrees down, looking along map +x (enough for a load figure; a
// sequence with people gives the real per-frame work).
Frame SyntheticFloorFrame() {
  Frame f;
  DepthImage d;
  d.intrinsics = CameraIntrinsics::KinectV2();
  d.depth_scale = 0.001;
  d.data.assign(static_cast<size_t>(d.width()) * d.height(), 0);
  const double pitch = 30.0 * M_PI / 180.0, h = 1.0;
  Eigen::Matrix3d base;  // optical z -> map x, optical x -> map -y, optical y -> map -z
  base << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix() * base;
  for (int v = 0; v < d.height(); ++v) {
    for (int u = 0; u < d.width(); ++u) {
      const Eigen::Vector3d ray((u - d.intrinsics.cx) / d.intrinsics.fx,
                                (v - d.intrinsics.cy) / d.intrinsics.fy, 1.0);
      const Eigen::Vector3d dir = R * ray;
      if (dir.z() >= -1e-6) continue;
      const double s = h / -dir.z();  // ray scale reaching the floor; z_optical = s
      if (s > 4.5) continue;
      d.data[static_cast<size_t>(v) * d.width() + u] = static_cast<uint16_t>(s * 1000.0);
    }
  }
  Pose pose = Pose::Identity();
  pose.linear() = R;
  pose.translation() = Eigen::Vector3d(0.5, 1.0, h);
  f.depth = std::move(d);
  f.T_map_camera = pose;
  return f;
}

int RunLoadtest(const LoadArgs& a) {
  if (!IsLoopback(a.conn.server)) {
    std::cerr << "floorwatch loadtest: only a loopback server (127.x, localhost, [::1])\n";
    return 2;
  }
  // Written so that NaN fails too.
  if (a.robots < 1 || a.robots > 64 || !(a.seconds > 0 && a.seconds <= 600) ||
      !(a.fps > 0 && a.fps <= 120)) {
    std::cerr << "floorwatch loadtest: robots 1..64, seconds (0, 600], fps (0, 120]\n";
    return 2;
  }
  std::vector<Frame> frames;
  CameraIntrinsics camera = CameraIntrinsics::KinectV2();
  double depth_scale = 0.001;
  std::string site = a.site;
  if (!a.sequence.empty()) {
    auto seq = Sequence::Open(a.sequence);
    if (!seq.ok()) {
      std::cerr << "floorwatch loadtest: " << seq.status().message() << "\n";
      return 1;
    }
    camera = seq->info().camera;
    depth_scale = seq->info().depth_scale;
    if (site.empty()) site = seq->info().name;
    for (size_t i = 0; i < seq->size() && i < 300; ++i) {
      auto f = seq->LoadFrame(i);
      if (f.ok() && f->T_map_camera) frames.push_back(std::move(*f));
    }
  } else {
    frames.push_back(SyntheticFloorFrame());
  }
  if (frames.empty()) {
    std::cerr << "floorwatch loadtest: no frames with poses\n";
    return 1;
  }
  std::string error;
  auto channel = a.conn.Channel(&error);
  if (!channel) {
    std::cerr << "floorwatch loadtest: " << error << "\n";
    return 1;
  }
  auto stub = v1::FallDetector::NewStub(channel);
  auto info = [&](v1::ServerInfo* out) {
    grpc::ClientContext ctx;
    a.conn.Prepare(&ctx);
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(10));
    return stub->GetServerInfo(&ctx, {}, out);
  };
  v1::ServerInfo before;
  grpc::Status s = info(&before);
  if (!s.ok()) {
    std::cerr << "floorwatch loadtest: " << StatusText(s) << "\n";
    return 1;
  }
  if (site.empty() && before.sites_size() > 0) site = before.sites(0).site_id();
  // Encode each frame once.
  std::vector<v1::PatrolRequest> encoded(frames.size());
  for (size_t i = 0; i < frames.size(); ++i) server::FrameToProto(frames[i], encoded[i].mutable_frame());

  std::mutex mu;
  std::vector<double> latencies;
  std::atomic<int> open_sessions{0};
  std::atomic<uint64_t> failures{0};
  std::atomic<uint64_t> skipped{0};
  std::string first_error;
  // Robot ids unique per run: a site's fusion keeps each robot's clock.
  const long long run_id = std::chrono::duration_cast<std::chrono::seconds>(
                               std::chrono::system_clock::now().time_since_epoch())
                               .count();
  const auto begin = Clock::now();
  const auto end = begin + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(a.seconds));
  std::vector<std::thread> threads;
  for (int r = 0; r < a.robots; ++r) {
    threads.emplace_back([&, r] {
      grpc::ClientContext ctx;
      a.conn.Prepare(&ctx);
      auto stream = stub->Patrol(&ctx);
      v1::PatrolRequest req;
      *req.mutable_start() =
          MakeStart(absl::StrFormat("load-%d-robot-%d", run_id, r), site, camera, depth_scale);
      v1::PatrolResponse resp;
      std::vector<double> mine;
      if (stream->Write(req) && stream->Read(&resp)) {
        open_sessions.fetch_add(1);
        const auto period = std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(1.0 / a.fps));
        auto next = Clock::now();
        for (uint64_t i = 0; Clock::now() < end; ++i) {
          v1::PatrolRequest& frame = encoded[i % encoded.size()];
          v1::PatrolRequest copy = frame;
          copy.mutable_frame()->set_timestamp_s(1.0 + static_cast<double>(i) / a.fps);
          const auto sent = Clock::now();
          if (!stream->Write(copy) || !stream->Read(&resp)) break;
          mine.push_back(std::chrono::duration<double, std::milli>(Clock::now() - sent).count());
          // A camera at `fps`: frames that came while this one was in flight
          // are skipped (sent late in a burst they would only queue up).
          next += period;
          const auto now = Clock::now();
          if (now > next) {
            const auto behind = (now - next) / period + 1;
            skipped.fetch_add(static_cast<uint64_t>(behind));
            next += behind * period;
          }
          std::this_thread::sleep_until(next);
        }
      }
      stream->WritesDone();
      grpc::Status st = stream->Finish();
      std::lock_guard<std::mutex> lock(mu);
      if (!st.ok()) {
        failures.fetch_add(1);
        if (first_error.empty()) first_error = StatusText(st);
      }
      latencies.insert(latencies.end(), mine.begin(), mine.end());
    });
  }
  // Server memory while every session is open (sampled mid-run).
  std::this_thread::sleep_for(std::chrono::duration<double>(a.seconds / 2));
  v1::ServerInfo during;
  info(&during).ok();
  for (std::thread& t : threads) t.join();
  const double secs = std::chrono::duration<double>(Clock::now() - begin).count();
  const double per_session =
      (static_cast<double>(during.resident_bytes()) - static_cast<double>(before.resident_bytes())) /
      std::max(1, during.active_sessions());
  std::cout << absl::StrFormat(
      "| robots | target fps/robot | seconds | frames | frames/s | p50 ms | p99 ms | max ms | "
      "server RSS idle MiB | RSS under load MiB | per session MiB | skipped frames | failed "
      "streams |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
      "| %d | %.0f | %.0f | %zu | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.2f | %d | %d |\n",
      a.robots, a.fps, secs, latencies.size(), latencies.size() / secs,
      NearestRankPercentile(latencies, 0.5), NearestRankPercentile(latencies, 0.99),
      latencies.empty() ? 0.0 : *std::max_element(latencies.begin(), latencies.end()),
      before.resident_bytes() / 1048576.0, during.resident_bytes() / 1048576.0,
      per_session / 1048576.0, skipped.load(), failures.load());
  std::cout << absl::StrFormat("detector %s, %d server workers, %s frames\n", before.detector(),
                               before.workers(),
                               a.sequence.empty() ? "synthetic empty-floor 512x424" : a.sequence);
  if (!first_error.empty()) std::cerr << "first stream error: " << first_error << "\n";
  return failures.load() == 0 ? 0 : 1;
}

}  // namespace

void RegisterServiceCommands(CLI::App& app, int* exit_code) {
  {
    auto args = std::make_shared<StreamArgs>();
    CLI::App* sub = app.add_subcommand("stream", "stream a sequence to a floorwatch-server");
    sub->add_option("sequence", args->sequence, "sequence folder (with poses)")->required();
    args->conn.AddOptions(sub);
    sub->add_option("--site", args->site, "site/map id on the server (default: sequence name)");
    sub->add_option("--robot", args->robot, "robot id")->capture_default_str();
    sub->add_option("--rate", args->rate, "recorded (sensor timestamps) or max")
        ->capture_default_str();
    sub->add_flag("--quiet", args->quiet, "no progress bar");
    sub->add_option("--png", args->png,
                     "write a picture of the patrol: map, path, detections, validated people");
    sub->callback([args, exit_code] { *exit_code = RunStream(*args); });
  }
  {
    auto args = std::make_shared<WatchArgs>();
    CLI::App* sub = app.add_subcommand("watch", "subscribe to alerts (resumes after reconnects)");
    args->conn.AddOptions(sub);
    sub->add_option("--after", args->after, "start after this sequence number");
    sub->add_option("--site", args->site, "only this site");
    sub->add_option("--state-file", args->state_file, "keep the last sequence seen here");
    sub->add_option("--give-up", args->give_up_s, "exit after this many seconds disconnected (0 = never)")
        ->check(FiniteRange(0.0, 1e9));
    sub->add_option("--count", args->count, "exit after this many events (0 = never)")
        ->check(CLI::NonNegativeNumber);
    sub->callback([args, exit_code] { *exit_code = RunWatch(*args); });
  }
  {
    auto conn = std::make_shared<Connection>();
    auto health = std::make_shared<bool>(false);
    auto timeout = std::make_shared<double>(5.0);
    CLI::App* sub = app.add_subcommand("status", "server info, sessions, counters, alerts");
    conn->AddOptions(sub);
    sub->add_flag("--health", *health,
                  "only the standard health check: print SERVING/NOT_SERVING, exit 0 if SERVING "
                  "(no token needed; for container and systemd health checks)");
    sub->add_option("--timeout", *timeout, "--health: seconds to wait for the answer")
        ->check(FiniteRange(0.001, 3600.0))
        ->capture_default_str();
    sub->callback([conn, health, timeout, exit_code] {
      *exit_code = *health ? RunHealthCheck(*conn, *timeout, "floorwatch status") : RunStatus(*conn);
    });
  }
  {
    auto conn = std::make_shared<Connection>();
    auto alert_id = std::make_shared<std::string>();
    auto by = std::make_shared<std::string>();
    CLI::App* sub = app.add_subcommand(
        "resolve", "mark an alert as handled (the person was helped, or it was not a person)");
    sub->add_option("alert_id", *alert_id, "alert id, as `status` and `watch` print it")->required();
    conn->AddOptions(sub);
    sub->add_option("--by", *by, "who resolves it (1..128 bytes), kept in the alert log")->required();
    sub->callback([conn, alert_id, by, exit_code] { *exit_code = RunResolve(*conn, *alert_id, *by); });
  }
  {
    auto args = std::make_shared<LoadArgs>();
    CLI::App* sub =
        app.add_subcommand("loadtest", "N concurrent Patrol streams against a loopback server");
    args->conn.AddOptions(sub);
    sub->add_option("--robots", args->robots, "concurrent streams")->capture_default_str();
    sub->add_option("--seconds", args->seconds, "duration")->capture_default_str();
    sub->add_option("--fps", args->fps, "frames per second per robot")->capture_default_str();
    sub->add_option("--sequence", args->sequence, "frames to send (default: synthetic floor)");
    sub->add_option("--site", args->site, "site id (default: the server's first site)");
    sub->callback([args, exit_code] { *exit_code = RunLoadtest(*args); });
  }
}

}  // namespace floorwatch::cli

#include "core/eval/evaluation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/common/status_macros.h"
#include "core/classify/spatial.h"
#include "core/detect/detector.h"
#include "core/eval/training.h"
#include "core/common/percentile.h"
#include "core/fusion/fusion.h"
#include "core/map/map_verification.h"

namespace floorwatch {
namespace {

struct Scored {
  Eigen::Vector2d xy;
  double score;
};

// What evaluation keeps of one frame.
struct FrameOutcome {
  std::vector<Eigen::Vector2d> people;   // visible people, map x, y
  std::vector<int> people_pixels;        // their visible pixels
  std::vector<int> people_ids;
  std::vector<ImageBox> people_boxes;     // only with keep_frame_records
  std::vector<PersonTrace> people_trace;  // where single view lost each
  std::vector<int> sv_match;              // per single-view detection: person index or -1
  std::vector<double> sv_person_share;    // per single-view detection
  Eigen::Vector2d camera_xy = Eigen::Vector2d::Zero();
  std::string sequence, source;
  double timestamp = 0;
  std::vector<Detection> sv;             // single-view detections
  std::vector<Scored> sv_clusters;       // every classified cluster, for the PR sweep
  std::vector<Detection> baseline;
  std::vector<Scored> baseline_clusters;
  std::vector<double> cluster_decisions;
  std::vector<int> cluster_labels;
  CvMetrics patch;                       // patch classifier on this frame
  bool patch_labelled = false;
  StageTimings timings;
};

std::vector<Eigen::Vector2d> XY(const std::vector<Detection>& ds) {
  std::vector<Eigen::Vector2d> out;
  for (const Detection& d : ds) out.push_back(d.centroid.head<2>());
  return out;
}

// The PR curve over the cluster threshold. `merge_radius` > 0 applies the
// detector's suppression of near detections (SuppressNearDetections) to the
// clusters above each threshold, as the detector does at its own.
std::vector<PrPoint> Sweep(const std::vector<FrameOutcome>& frames, bool baseline,
                           double max_distance, double merge_radius) {
  std::vector<double> scores;
  for (const FrameOutcome& f : frames) {
    for (const Scored& s : baseline ? f.baseline_clusters : f.sv_clusters) scores.push_back(s.score);
  }
  std::sort(scores.begin(), scores.end());
  scores.erase(std::unique(scores.begin(), scores.end()), scores.end());
  std::vector<double> thresholds;
  const size_t kMax = 60;
  if (scores.size() <= kMax) {
    thresholds = scores;
  } else {
    for (size_t i = 0; i < kMax; ++i) thresholds.push_back(scores[i * (scores.size() - 1) / (kMax - 1)]);
  }
  std::vector<PrPoint> out;
  for (double t : thresholds) {
    DetectionMetrics m;
    for (const FrameOutcome& f : frames) {
      std::vector<Eigen::Vector2d> dets;
      std::vector<double> det_scores;
      for (const Scored& s : baseline ? f.baseline_clusters : f.sv_clusters) {
        if (s.score >= t) {
          dets.push_back(s.xy);
          det_scores.push_back(s.score);
        }
      }
      if (merge_radius > 0.0 && dets.size() > 1) {
        std::vector<Eigen::Vector2d> distinct;
        for (int i : SuppressNearDetections(dets, det_scores, merge_radius)) distinct.push_back(dets[i]);
        dets = std::move(distinct);
      }
      ScoreFrame(dets, f.people, max_distance, &m);
    }
    out.push_back({t, m.precision, m.recall});
  }
  return out;
}

double Percentile(const std::vector<double>& v, double q) { return NearestRankPercentile(v, q); }

nlohmann::json MetricsJson(const CvMetrics& m, bool counts) {
  nlohmann::json j = {{"accuracy", m.accuracy}, {"precision", m.precision}, {"recall", m.recall},
                      {"f05", m.f05}};
  if (counts) {
    j["tp"] = m.tp;
    j["fp"] = m.fp;
    j["fn"] = m.fn;
    j["tn"] = m.tn;
  }
  return j;
}

}  // namespace

const char* SingleViewStageName(SingleViewStage stage) {
  switch (stage) {
    case SingleViewStage::kFound: return "found";
    case SingleViewStage::kNoPatches: return "no_patches";
    case SingleViewStage::kPatchSvm: return "patch_svm";
    case SingleViewStage::kNeighbourFilter: return "neighbour_filter";
    case SingleViewStage::kClustering: return "clustering";
    case SingleViewStage::kClusterSvm: return "cluster_svm";
    case SingleViewStage::kMatching: return "matching";
  }
  return "unknown";
}

PersonTrace TracePerson(const DetectionResult& result, int id, bool matched,
                        double patch_positive_fraction) {
  PersonTrace t;
  bool in_cluster = false, in_positive_cluster = false;
  int best = -1;  // the cluster of the best score
  for (const PatchResult& p : result.patches) {
    if (id == 0 || p.label != static_cast<uint32_t>(id) || p.label_fraction < patch_positive_fraction) continue;
    ++t.patches;
    t.positive += p.positive;
    t.kept += p.kept;
    if (p.cluster < 0 || p.cluster >= static_cast<int>(result.clusters.size())) continue;
    const Detection& c = result.clusters[p.cluster];
    in_cluster = true;
    in_positive_cluster = in_positive_cluster || c.positive;
    if (!t.best_cluster_score || c.score > *t.best_cluster_score ||
        (c.score == *t.best_cluster_score && p.cluster < best)) {
      t.best_cluster_score = c.score;
      best = p.cluster;
    }
  }
  if (best >= 0) {
    int own = 0;
    for (const PatchResult& p : result.patches) {
      if (p.cluster != best) continue;
      ++t.cluster_patches;
      own += p.label == static_cast<uint32_t>(id) && p.label_fraction >= patch_positive_fraction;
    }
    t.cluster_own_share = t.cluster_patches > 0 ? static_cast<double>(own) / t.cluster_patches : 0.0;
  }
  if (matched) {
    t.stage = SingleViewStage::kFound;
  } else if (t.patches == 0) {
    t.stage = SingleViewStage::kNoPatches;
  } else if (t.positive == 0) {
    t.stage = SingleViewStage::kPatchSvm;
  } else if (t.kept == 0) {
    t.stage = SingleViewStage::kNeighbourFilter;
  } else if (!in_cluster) {
    t.stage = SingleViewStage::kClustering;
  } else if (!in_positive_cluster) {
    t.stage = SingleViewStage::kClusterSvm;
  } else {
    t.stage = SingleViewStage::kMatching;
  }
  return t;
}

void RecordValidated(const std::vector<AlertEvent>& events, std::map<uint64_t, Eigen::Vector2d>* ever) {
  for (const AlertEvent& e : events) {
    if (e.type == AlertEventType::kCleared) {
      if (e.merged_into != 0) ever->erase(e.person.id);
      continue;
    }
    (*ever)[e.person.id] = e.person.location.head<2>();
  }
}

absl::StatusOr<EvaluationReport> Evaluate(const EvaluationOptions& options, const ModelSet& models,
                                          const ProgressFn& progress) {
  if (!models.has_patch() || !models.has_cluster()) {
    return absl::FailedPreconditionError(
        absl::StrCat("eval: the models in '", models.source, "' lack the patch or cluster SVM"));
  }
  EvaluationReport report;
  report.models = options.models_name.empty() ? models.source : options.models_name;
  const double merge_radius =
      EffectiveDetectorOptions(options.detector, models).classifier().detection_merge_radius_m();
  std::vector<std::vector<double>> stage_ms(8);
  const char* kStages[] = {"preprocess",       "supervoxels", "patch_features", "patch_svm",
                           "clustering",       "cluster_features", "cluster_svm", "total"};
  for (const std::string& dataset : options.datasets) {
    FW_ASSIGN_OR_RETURN(auto seqs, OpenDatasets({dataset}));
    const std::vector<FrameRef> refs =
        ListFrames(seqs, options.frame_stride, options.max_frames_per_sequence);
    if (refs.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat(dataset, ": no frames to evaluate (empty depth.txt?)"));
    }
    const int threads = std::max(1, options.threads);
    std::vector<std::unique_ptr<DetectorInterface>> sv, base;
    for (int t = 0; t < threads; ++t) {
      sv.push_back(options.reference_detector ? CreateReferenceDetector(options.detector, models)
                                              : CreateSupervoxelDetector(options.detector, models));
      base.push_back(CreateBaselineDetector(options.detector));
    }
    std::vector<FrameOutcome> outcomes(refs.size());
    DetectRequest request;
    request.keep_patches = true;
    FW_RETURN_IF_ERROR(ForEachFrame(
        seqs, refs, threads,
        [&](int thread, size_t i, const OpenedSequence& seq, const Frame& frame) -> absl::Status {
          FrameOutcome& o = outcomes[i];
          FW_RETURN_IF_ERROR(CheckGroundTruth(seq.sequence, frame, options.visibility));
          // Who is visible comes from the labels: a sequence with people in
          // people.txt and a frame without labels cannot be scored (every
          // detection would count as false). One without people is all
          // negatives, labels or not (the real captures).
          const bool labelled =
              frame.labels.has_value() || (frame.cloud.has_value() && frame.cloud->has_labels());
          if (!labelled && !seq.sequence.people().empty()) {
            return absl::FailedPreconditionError(absl::StrCat(
                frame.source, ": no person labels (labels/ or the PCD's label field) in a sequence whose "
                "people.txt lists people: eval scores against the labels (use `floorwatch detect` for "
                "unlabelled data)"));
          }
          o.people = VisiblePeopleXY(seq.sequence, frame, options.visibility, &o.people_pixels,
                                     &o.people_ids,
                                     options.keep_frame_records ? &o.people_boxes : nullptr);
          auto r = sv[thread]->Detect(frame, request);
          if (!r.ok()) return Annotate(r.status(), frame.source);
          o.sv = r->detections;
          MatchOneToOne(XY(o.sv), o.people, options.match_distance_m, &o.sv_match);
          {
            std::vector<bool> matched(o.people.size(), false);
            for (int m : o.sv_match) {
              if (m >= 0) matched[m] = true;
            }
            for (size_t p = 0; p < o.people.size(); ++p) {
              o.people_trace.push_back(
                  TracePerson(*r, o.people_ids[p], matched[p], options.patch_positive_fraction));
            }
          }
          if (options.keep_frame_records) {
            o.sequence = seq.sequence.info().name.empty() ? seq.sequence.dir() : seq.sequence.info().name;
            o.source = frame.source;
            o.timestamp = frame.timestamp;
            if (frame.T_map_camera) o.camera_xy = frame.T_map_camera->translation().head<2>();
            // Each detection's cluster (detections are copies of positive
            // clusters) and the share of its patches that are a person's.
            for (const Detection& d : o.sv) {
              int cluster = -1;
              for (size_t c = 0; c < r->clusters.size() && cluster < 0; ++c) {
                if (r->clusters[c].positive && r->clusters[c].centroid == d.centroid) cluster = static_cast<int>(c);
              }
              int n = 0, person = 0;
              for (const PatchResult& p : r->patches) {
                if (cluster < 0 || p.cluster != cluster) continue;
                ++n;
                person += p.label != 0 && p.label_fraction >= options.patch_positive_fraction;
              }
              o.sv_person_share.push_back(n > 0 ? static_cast<double>(person) / n : 0.0);
            }
          }
          o.timings = r->timings;
          for (const Detection& c : r->clusters) o.sv_clusters.push_back({c.centroid.head<2>(), c.score});
          // Table II: patches by their labels, clusters by matching.
          for (const PatchResult& p : r->patches) {
            const float person = p.label != 0 ? p.label_fraction : 0.0f;
            int label = 0;
            if (person >= options.patch_positive_fraction) label = 1;
            if (person <= options.patch_negative_fraction) label = -1;
            if (label == 0) continue;
            const bool predicted = p.positive;
            if (predicted && label == 1) ++o.patch.tp;
            if (predicted && label == -1) ++o.patch.fp;
            if (!predicted && label == 1) ++o.patch.fn;
            if (!predicted && label == -1) ++o.patch.tn;
          }
          o.patch_labelled = frame.labels.has_value() ||
                             (frame.cloud.has_value() && frame.cloud->has_labels());
          std::vector<int> match;
          MatchOneToOne(XY(r->clusters), o.people, options.match_distance_m, &match);
          for (size_t c = 0; c < r->clusters.size(); ++c) {
            o.cluster_decisions.push_back(r->clusters[c].score);
            o.cluster_labels.push_back(match[c] >= 0 ? 1 : -1);
          }
          auto b = base[thread]->Detect(frame, DetectRequest{false, false});
          if (!b.ok()) return Annotate(b.status(), frame.source);
          o.baseline = b->detections;
          const auto& cand = b->clusters.empty() ? b->detections : b->clusters;
          for (const Detection& c : cand) o.baseline_clusters.push_back({c.centroid.head<2>(), c.score});
          return absl::OkStatus();
        },
        progress, absl::StrCat("eval ", dataset)));

    DatasetReport dr;
    dr.name = seqs.empty() ? dataset : seqs[0]->dataset;
    dr.frames = refs.size();
    // Map verification per sequence.
    std::vector<std::optional<MapVerifier>> verifiers(seqs.size());
    for (size_t s = 0; s < seqs.size(); ++s) {
      if (seqs[s]->sequence.map()) {
        FW_ASSIGN_OR_RETURN(MapVerifier v, MapVerifier::Create(*seqs[s]->sequence.map(), options.map));
        verifiers[s] = std::move(v);
      }
    }
    std::vector<double> cd;
    std::vector<int> cl;
    for (size_t i = 0; i < refs.size(); ++i) {
      FrameOutcome& o = outcomes[i];
      if (!o.people.empty()) ++dr.frames_with_people;
      ScoreFrame(XY(o.baseline), o.people, options.match_distance_m, &dr.baseline);
      ScoreFrame(XY(o.sv), o.people, options.match_distance_m, &dr.single_view);
      std::vector<bool> found(o.people.size(), false);
      for (int m : o.sv_match) {
        if (m >= 0) found[m] = true;
      }
      for (size_t p = 0; p < o.people.size() && p < o.people_pixels.size(); ++p) {
        const int n = o.people_pixels[p];
        const int b = n < 1000 ? 0 : n < 3000 ? 1 : n < 10000 ? 2 : 3;
        ++dr.bucket_people[b];
        dr.bucket_found[b] += found[p];
      }
      for (const PersonTrace& t : o.people_trace) ++dr.stage_people[static_cast<int>(t.stage)];
      std::vector<Detection> verified = o.sv;
      if (verifiers[refs[i].sequence]) verifiers[refs[i].sequence]->VerifyAll(&verified);
      std::vector<Detection> kept;
      for (const Detection& d : verified) {
        if (d.map_ok) kept.push_back(d);
      }
      ScoreFrame(XY(kept), o.people, options.match_distance_m, &dr.single_view_map);
      std::vector<int> map_match;
      MatchOneToOne(XY(kept), o.people, options.match_distance_m, &map_match);
      std::vector<bool> map_found(o.people.size(), false);
      for (int m : map_match) {
        if (m >= 0) map_found[m] = true;
      }
      for (size_t p = 0; p < o.people.size(); ++p) dr.map_rejected_people += found[p] && !map_found[p];
      if (options.keep_frame_records) {
        FrameRecord fr;
        fr.dataset = dr.name;
        fr.sequence = o.sequence;
        fr.source = o.source;
        fr.frame = refs[i].frame;
        fr.timestamp = o.timestamp;
        std::vector<int> base_match;
        MatchOneToOne(XY(o.baseline), o.people, options.match_distance_m, &base_match);
        std::vector<bool> base_found(o.people.size(), false);
        for (int m : base_match) {
          if (m >= 0) base_found[m] = true;
        }
        for (size_t p = 0; p < o.people.size(); ++p) {
          PersonRecord pr;
          pr.id = o.people_ids[p];
          pr.xy = o.people[p];
          pr.pixels = p < o.people_pixels.size() ? o.people_pixels[p] : 0;
          pr.distance_m = (o.people[p] - o.camera_xy).norm();
          if (p < o.people_boxes.size()) pr.image_box = o.people_boxes[p];
          pr.single_view = o.people_trace[p];
          pr.baseline_found = base_found[p];
          pr.map_found = map_found[p];
          for (size_t d = 0; d < verified.size(); ++d) {
            if (o.sv_match[d] == static_cast<int>(p) && !verified[d].map_ok) pr.map_reason = verified[d].map_reason;
          }
          fr.people.push_back(std::move(pr));
        }
        const std::vector<PersonLocation>& everyone = seqs[refs[i].sequence]->sequence.people();
        for (size_t d = 0; d < verified.size(); ++d) {
          if (o.sv_match[d] >= 0) continue;
          FalseDetectionRecord f;
          f.centroid = verified[d].centroid;
          f.score = verified[d].score;
          f.num_patches = verified[d].num_patches;
          f.person_share = d < o.sv_person_share.size() ? o.sv_person_share[d] : 0.0;
          for (const PersonLocation& q : everyone) {
            const double dist = (Eigen::Vector2d(q.x, q.y) - f.centroid.head<2>()).norm();
            if (f.nearest_person_m < 0 || dist < f.nearest_person_m) f.nearest_person_m = dist;
          }
          f.map_ok = verified[d].map_ok;
          f.map_reason = verified[d].map_reason;
          fr.false_detections.push_back(std::move(f));
        }
        report.frames.push_back(std::move(fr));
      }
      if (o.patch_labelled) {
        report.has_patch_labels = true;
        report.patch.tp += o.patch.tp;
        report.patch.fp += o.patch.fp;
        report.patch.fn += o.patch.fn;
        report.patch.tn += o.patch.tn;
        cd.insert(cd.end(), o.cluster_decisions.begin(), o.cluster_decisions.end());
        cl.insert(cl.end(), o.cluster_labels.begin(), o.cluster_labels.end());
      }
      const StageTimings& t = o.timings;
      const double v[] = {t.preprocess_ms,     t.supervoxels_ms, t.patch_features_ms, t.patch_svm_ms,
                          t.clustering_ms,     t.cluster_features_ms, t.cluster_svm_ms, t.total_ms};
      for (int k = 0; k < 8; ++k) stage_ms[k].push_back(v[k]);
    }
    const CvMetrics cluster_part = ScoreDecisions(cd, cl, 0.0);
    report.cluster.tp += cluster_part.tp;
    report.cluster.fp += cluster_part.fp;
    report.cluster.fn += cluster_part.fn;
    report.cluster.tn += cluster_part.tn;
    dr.pr_single_view = Sweep(outcomes, false, options.match_distance_m, merge_radius);
    dr.pr_baseline = Sweep(outcomes, true, options.match_distance_m, 0.0);

    // Multi-view: each patrol through its own site fusion, frames in order.
    for (size_t s = 0; s < seqs.size(); ++s) {
      const Sequence& seq = seqs[s]->sequence;
      if (seq.info().kind != SequenceKind::kPatrol) continue;
      FW_ASSIGN_OR_RETURN(auto fusion, SiteFusion::Create(options.fusion, options.map, seq.map()));
      // Algorithm 1's set of validated people only grows (P <- P u loc_i):
      // a person the alert lifecycle later clears by looking at an empty
      // place still counts, at its last location; one merged into an older
      // alert was that alert's body and is dropped (docs/fusion.md).
      std::map<uint64_t, Eigen::Vector2d> ever;
      for (size_t i = 0; i < refs.size(); ++i) {
        if (refs[i].sequence != s) continue;
        FW_ASSIGN_OR_RETURN(Frame frame, seq.LoadFrame(refs[i].frame));
        FrameObservation obs;
        obs.timestamp = frame.timestamp;
        obs.in_map_frame = frame.T_map_camera.has_value();
        obs.detections = outcomes[i].sv;
        auto view = MakeCameraView(frame, seq.info().camera);
        if (view.ok()) obs.view = *view;
        auto fused = fusion->AddFrame("robot", obs);
        if (!fused.ok()) return Annotate(fused.status(), frame.source);
        RecordValidated(*fused, &ever);
      }
      // "After the whole patrol": the validation that follows the last
      // frame runs too (as the server does when a patrol ends).
      auto last = fusion->AdvanceTo(fusion->Snapshot().next_validation, "robot");
      if (!last.ok()) return last.status();
      RecordValidated(*last, &ever);
      std::vector<Eigen::Vector2d> validated;
      for (const auto& [id, xy] : ever) validated.push_back(xy);
      // Frames in which each person of people.txt was visible (the frames'
      // visible people are people.txt's map-frame locations).
      std::vector<int> frames_visible(seq.people().size(), 0);
      for (size_t i = 0; i < refs.size(); ++i) {
        if (refs[i].sequence != s) continue;
        for (const Eigen::Vector2d& v : outcomes[i].people) {
          for (size_t k = 0; k < seq.people().size(); ++k) {
            const PersonLocation& p = seq.people()[k];
            if (std::abs(p.x - v.x()) < 1e-9 && std::abs(p.y - v.y()) < 1e-9) ++frames_visible[k];
          }
        }
      }
      dr.multi_view.push_back({seq.info().name.empty() ? seq.dir() : seq.info().name,
                               ScorePatrol(validated, seq.people(), options.match_distance_m,
                                           &frames_visible, options.fusion.min_detections())});
    }
    report.datasets.push_back(std::move(dr));
  }
  report.patch.Finish();
  report.cluster.Finish();
  for (int k = 0; k < 8; ++k) {
    StageStats st;
    st.stage = kStages[k];
    st.median_ms = Percentile(stage_ms[k], 0.5);
    st.p99_ms = Percentile(stage_ms[k], 0.99);
    double sum = 0;
    for (double v : stage_ms[k]) sum += v;
    st.mean_ms = stage_ms[k].empty() ? 0 : sum / stage_ms[k].size();
    report.runtime.push_back(st);
  }
  report.fps = report.runtime.back().mean_ms > 0 ? 1000.0 / report.runtime.back().mean_ms : 0;
  return report;
}

std::string ReportTables(const EvaluationReport& r) {
  std::string out;
  auto row = [](const std::string& name, const CvMetrics& m) {
    return absl::StrFormat("  %-30s %8.2f %9.2f %6.2f %6.2f   tp=%d fp=%d fn=%d tn=%d\n", name,
                           m.accuracy, m.precision, m.recall, m.f05, m.tp, m.fp, m.fn, m.tn);
  };
  const std::string header = absl::StrFormat("  %-30s %8s %9s %6s %6s\n", "Method", "Accuracy",
                                             "Precision", "Recall", "F0.5");
  if (r.has_patch_labels) {
    absl::StrAppend(&out, "Table II: the classifiers on their test sets\n", header,
                    row("Classifier 1 (patch)", r.patch), row("Classifier 2 (cluster)", r.cluster), "\n");
  }
  for (const DatasetReport& d : r.datasets) {
    absl::StrAppendFormat(&out, "Dataset %s: %d frames, %d with a visible person\n", d.name, d.frames,
                          d.frames_with_people);
    absl::StrAppend(&out, header, row("Baseline (B)", d.baseline), row("Single-view (SV)", d.single_view),
                    row("SV + Map verification (MV)", d.single_view_map));
    if (!d.multi_view.empty()) {
      absl::StrAppend(&out, "  Multi-view, after the whole patrol:\n");
      for (const MultiViewRow& m : d.multi_view) {
        absl::StrAppendFormat(&out, "    %-30s TP/P %d/%d  FP %d   (seen: %d/%d)\n", m.sequence,
                              m.score.tp, m.score.p, m.score.fp, m.score.tp_seen, m.score.p_seen);
      }
    }
    const char* kBucket[] = {"200-1k px", "1k-3k px", "3k-10k px", ">=10k px"};
    absl::StrAppend(&out, "  Single-view recall by visible pixels of the person:");
    for (int b = 0; b < DatasetReport::kPixelBuckets; ++b) {
      absl::StrAppendFormat(&out, "  %s %d/%d", kBucket[b], d.bucket_found[b], d.bucket_people[b]);
    }
    absl::StrAppend(&out, "\n");
    absl::StrAppend(&out, "  Visible people by the single-view stage that lost them:");
    for (int k = 0; k < kSingleViewStages; ++k) {
      absl::StrAppendFormat(&out, " %s %d", SingleViewStageName(static_cast<SingleViewStage>(k)),
                            d.stage_people[k]);
    }
    absl::StrAppendFormat(&out, "; then map verification %d\n", d.map_rejected_people);
    absl::StrAppend(&out, "\n");
  }
  absl::StrAppend(&out, "Runtime of the single-view detector (one thread per frame)\n");
  for (const StageStats& s : r.runtime) {
    absl::StrAppendFormat(&out, "  %-18s median %7.2f ms  mean %7.2f ms  p99 %7.2f ms\n", s.stage,
                          s.median_ms, s.mean_ms, s.p99_ms);
  }
  absl::StrAppendFormat(&out, "  %.1f fps\n", r.fps);
  return out;
}

std::string ReportJson(const EvaluationReport& r) {
  nlohmann::json j;
  j["models"] = r.models;
  j["datasets"] = nlohmann::json::array();
  for (const DatasetReport& d : r.datasets) {
    nlohmann::json dj;
    dj["name"] = d.name;
    dj["frames"] = d.frames;
    dj["frames_with_people"] = d.frames_with_people;
    dj["methods"] = {{"baseline", MetricsJson(d.baseline, true)},
                     {"single_view", MetricsJson(d.single_view, true)},
                     {"single_view_map", MetricsJson(d.single_view_map, true)}};
    dj["recall_by_visible_pixels"] = nlohmann::json::array();
    const int kLow[] = {200, 1000, 3000, 10000};
    for (int b = 0; b < DatasetReport::kPixelBuckets; ++b) {
      dj["recall_by_visible_pixels"].push_back(
          {{"min_pixels", kLow[b]}, {"people", d.bucket_people[b]}, {"found", d.bucket_found[b]}});
    }
    nlohmann::json stages = nlohmann::json::object();
    for (int k = 0; k < kSingleViewStages; ++k) {
      stages[SingleViewStageName(static_cast<SingleViewStage>(k))] = d.stage_people[k];
    }
    dj["single_view_stages"] = stages;
    dj["map_rejected_people"] = d.map_rejected_people;
    dj["multi_view"] = nlohmann::json::array();
    for (const MultiViewRow& m : d.multi_view) {
      dj["multi_view"].push_back({{"sequence", m.sequence}, {"p", m.score.p}, {"tp", m.score.tp},
                                  {"fp", m.score.fp}, {"p_seen", m.score.p_seen},
                                  {"tp_seen", m.score.tp_seen}});
    }
    for (const auto& [key, curve] : {std::pair{"single_view", &d.pr_single_view},
                                     std::pair{"baseline", &d.pr_baseline}}) {
      nlohmann::json pts = nlohmann::json::array();
      for (const PrPoint& p : *curve) {
        pts.push_back({{"threshold", p.threshold}, {"precision", p.precision}, {"recall", p.recall}});
      }
      dj["pr_curve"][key] = pts;
    }
    j["datasets"].push_back(dj);
  }
  if (r.has_patch_labels) {
    j["classifiers"] = {{"patch", MetricsJson(r.patch, true)}, {"cluster", MetricsJson(r.cluster, true)}};
  }
  nlohmann::json rt;
  for (const StageStats& s : r.runtime) {
    rt["stages"][s.stage] = {{"median_ms", s.median_ms}, {"mean_ms", s.mean_ms}, {"p99_ms", s.p99_ms}};
  }
  rt["fps"] = r.fps;
  j["runtime"] = rt;
  return j.dump(2) + "\n";
}

std::string ReportMarkdown(const EvaluationReport& r) {
  std::string out;
  auto row = [](const std::string& name, const CvMetrics& m) {
    return absl::StrFormat("| %s | %.2f | %.2f | %.2f | %.2f | %d | %d | %d | %d |\n", name, m.accuracy,
                           m.precision, m.recall, m.f05, m.tp, m.fp, m.fn, m.tn);
  };
  const std::string header =
      "| Method | Accuracy | Precision | Recall | F0.5 | TP | FP | FN | TN |\n|---|---|---|---|---|---|---|---|---|\n";
  absl::StrAppend(&out, "Models: `", r.models, "`\n\n");
  if (r.has_patch_labels) {
    absl::StrAppend(&out, "### Classifiers (Table II)\n\n", header, row("Classifier 1 (patch)", r.patch),
                    row("Classifier 2 (cluster)", r.cluster), "\n");
  }
  for (const DatasetReport& d : r.datasets) {
    absl::StrAppendFormat(&out, "### %s (%d frames, %d with a visible person)\n\n", d.name, d.frames,
                          d.frames_with_people);
    absl::StrAppend(&out, header, row("Baseline (B)", d.baseline), row("Single-view (SV)", d.single_view),
                    row("SV + Map verification (MV)", d.single_view_map), "\n");
    if (!d.multi_view.empty()) {
      absl::StrAppend(&out, "| Sequence | TP/P | FP | TP/P of the people seen |\n|---|---|---|---|\n");
      for (const MultiViewRow& m : d.multi_view) {
        absl::StrAppendFormat(&out, "| %s | %d/%d | %d | %d/%d |\n", m.sequence, m.score.tp, m.score.p,
                              m.score.fp, m.score.tp_seen, m.score.p_seen);
      }
      absl::StrAppend(&out, "\n");
    }
    absl::StrAppend(&out, "| Visible people | ");
    for (int k = 0; k < kSingleViewStages; ++k) {
      absl::StrAppend(&out, SingleViewStageName(static_cast<SingleViewStage>(k)), " | ");
    }
    absl::StrAppend(&out, "map rejected |\n|---|");
    for (int k = 0; k <= kSingleViewStages; ++k) absl::StrAppend(&out, "---|");
    absl::StrAppend(&out, "\n| single view | ");
    for (int k = 0; k < kSingleViewStages; ++k) absl::StrAppend(&out, d.stage_people[k], " | ");
    absl::StrAppend(&out, d.map_rejected_people, " |\n\n");
  }
  absl::StrAppend(&out, "### Runtime (single-view, one thread per frame)\n\n| Stage | median ms | mean ms | p99 ms |\n|---|---|---|---|\n");
  for (const StageStats& s : r.runtime) {
    absl::StrAppendFormat(&out, "| %s | %.2f | %.2f | %.2f |\n", s.stage, s.median_ms, s.mean_ms, s.p99_ms);
  }
  absl::StrAppendFormat(&out, "\n%.1f fps\n", r.fps);
  return out;
}

std::string FrameRecordsJsonl(const EvaluationReport& r) {
  std::string out;
  auto round3 = [](double v) { return std::round(v * 1000.0) / 1000.0; };
  for (const FrameRecord& f : r.frames) {
    nlohmann::json j;
    j["dataset"] = f.dataset;
    j["sequence"] = f.sequence;
    j["frame"] = f.frame;
    j["source"] = f.source;
    j["timestamp"] = f.timestamp;
    j["people"] = nlohmann::json::array();
    for (const PersonRecord& p : f.people) {
      nlohmann::json pj = {{"id", p.id},
                           {"x", round3(p.xy.x())},
                           {"y", round3(p.xy.y())},
                           {"pixels", p.pixels},
                           {"distance_m", round3(p.distance_m)},
                           {"image_box", nullptr},
                           {"single_view", SingleViewStageName(p.single_view.stage)},
                           {"patches", p.single_view.patches},
                           {"positive_patches", p.single_view.positive},
                           {"kept_patches", p.single_view.kept},
                           {"best_cluster_score", nullptr},
                           {"baseline", p.baseline_found},
                           {"single_view_map", p.map_found}};
      if (p.single_view.best_cluster_score) {
        pj["best_cluster_score"] = round3(*p.single_view.best_cluster_score);
        pj["cluster_patches"] = p.single_view.cluster_patches;
        pj["cluster_own_share"] = round3(p.single_view.cluster_own_share);
      }
      if (!p.map_reason.empty()) pj["map_reason"] = p.map_reason;
      const ImageBox& b = p.image_box;
      if (b.u0 >= 0) {
        pj["image_box"] = {b.u0, b.v0, b.u1, b.v1};
        nlohmann::json edges = nlohmann::json::array();
        if (b.left) edges.push_back("left");
        if (b.right) edges.push_back("right");
        if (b.top) edges.push_back("top");
        if (b.bottom) edges.push_back("bottom");
        pj["image_edges"] = edges;
      }
      j["people"].push_back(pj);
    }
    j["false_detections"] = nlohmann::json::array();
    for (const FalseDetectionRecord& d : f.false_detections) {
      nlohmann::json dj = {{"x", round3(d.centroid.x())},
                           {"y", round3(d.centroid.y())},
                           {"z", round3(d.centroid.z())},
                           {"score", round3(d.score)},
                           {"patches", d.num_patches},
                           {"person_share", round3(d.person_share)},
                           {"nearest_person_m", nullptr},
                           {"map_ok", d.map_ok}};
      if (d.nearest_person_m >= 0) dj["nearest_person_m"] = round3(d.nearest_person_m);
      if (!d.map_reason.empty()) dj["map_reason"] = d.map_reason;
      j["false_detections"].push_back(dj);
    }
    out += j.dump() + "\n";
  }
  return out;
}

}  // namespace floorwatch

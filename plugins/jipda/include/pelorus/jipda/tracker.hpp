// JIPDA multi-target tracker: joint integrated probabilistic data association
// (Musicki & Evans 2004), the successor of the paper's parallel IPDAs.
//
// Tracks whose gates share a plot form a cluster; within a cluster every joint
// association event (each track takes at most one plot, each plot at most one
// track) is enumerated exactly and weighted, so two close or crossing targets
// cannot both take the same echo as the parallel IPDAs do. Each track's
// existence (and visibility) posterior follows from the marginals of those
// events as in IPDA. A track alone in its cluster gets exactly the IPDA update.
//
// Everything but the association step -- NCV prediction, polar noise, gating,
// the existence Markov chain, initiation, merging, clutter map, online P_D and
// the parameter set -- is the IPDA core's (plugins/ipda, models in
// libs/tracking), so the two trackers differ only where the algorithm does.
//
// Bounded cost: a cluster with more than max_cluster_tracks tracks, or whose
// event count exceeds max_joint_events, falls back to the parallel IPDA update
// for its tracks (counted in JipdaStats::clusters_approximated).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "pelorus/ipda/params.hpp"
#include "pelorus/ipda/tracker.hpp"

namespace pelorus::jipda {

// The parameters JIPDA adds to the IPDA set.
struct JipdaParams {
  double max_cluster_tracks = 8;    // tracks a cluster may have for exact enumeration
  double max_joint_events = 20000;  // feasible joint events a cluster may have
};

// Schema of the JIPDA-only parameters (same form as ipda::tracker_param_table()).
const std::vector<ipda::ParamInfo>& jipda_param_table();
// Parses one JIPDA-only parameter; empty on success, else a message naming the field.
std::string set_jipda_param(JipdaParams& p, std::string_view name, std::string_view value);
// Range checks of a struct filled in code; empty if fine, else a message naming the field.
std::string validate_jipda_params(const JipdaParams& p);

// --- The joint association of one cluster (public so that it is testable alone) ---

struct ClusterTrack {
  double p_visible = 0.0;    // predicted P(exists, visible)
  double p_invisible = 0.0;  // predicted P(exists, invisible)
  // Gated plots (cluster-wide plot ids) and P_D l / lambda of each.
  std::vector<uint32_t> plots;
  std::vector<double> ratios;
};

struct TrackPosterior {
  double p_visible = 0.0, p_invisible = 0.0;
  double p_detected = 0.0;   // P(exists, took a plot) = sum of the plot marginals
  double beta0 = 0.0;        // P(no plot), unconditional
  std::vector<double> beta;  // P(took plots[k]), unconditional
  // Mixture weights conditional on existence (what the PDA state update uses).
  double b0 = 1.0;
  std::vector<double> b;
};

struct JointEvent {
  std::vector<int> choice;  // per track: -1 = no plot, else index k into its plots
  double probability = 0.0;
};

struct JointResult {
  std::vector<TrackPosterior> tracks;
  size_t events = 0;
};

// Exact enumeration of the feasible joint events of `tracks`. Event weight:
// prod over tracks without a plot of (1 - P_D P_G p_v), times prod over tracks
// with plot j of p_v P_D l_j / lambda_j. If `events` is given, each event and
// its normalised probability is recorded (tests, small clusters).
JointResult joint_association(const std::vector<ClusterTrack>& tracks, double pd, double pg,
                              std::vector<JointEvent>* events = nullptr);

// Number of feasible joint events, counted up to `cap` (returns cap + 1 if more).
size_t count_joint_events(const std::vector<ClusterTrack>& tracks, size_t cap);

// Clusters: tracks connected through shared gated plots. gated_plots[i] are
// track i's plots; returns clusters of track indices, each ascending, ordered
// by their first track.
std::vector<std::vector<size_t>> make_clusters(
    const std::vector<std::vector<uint32_t>>& gated_plots, size_t plot_count);

struct JipdaStats {
  size_t clusters = 0;               // clusters of this scan with at least one gated plot
  size_t joint_clusters = 0;         // of them, with more than one track
  size_t clusters_approximated = 0;  // of those, over the caps (parallel IPDA update)
  size_t largest_cluster = 0;        // tracks
  size_t events = 0;                 // joint events enumerated
};

class Tracker : public ipda::Tracker {
 public:
  // Throws std::invalid_argument naming the field if a parameter is bad.
  Tracker(const ipda::TrackerParams& params, const JipdaParams& jipda = {});

  const JipdaParams& jipda_params() const { return jp_; }
  // Cluster statistics of the last processed scan.
  const JipdaStats& last_stats() const { return stats_; }

 protected:
  void associate(std::vector<std::vector<Gated>>& gated, const ScanContext& ctx) override;

 private:
  JipdaParams jp_;
  JipdaStats stats_;
};

}  // namespace pelorus::jipda

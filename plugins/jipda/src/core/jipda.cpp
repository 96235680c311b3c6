#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <stdexcept>

#include "pelorus/jipda/tracker.hpp"

namespace pelorus::jipda {
namespace {

struct Entry {
  ipda::ParamInfo info;
  double JipdaParams::*field;
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> kEntries = {
      {{"max_cluster_tracks", ipda::ParamType::kInt, "8", 1, 64, "",
        "tracks a cluster may have for exact joint enumeration (more: parallel IPDA update)",
        nullptr},
       &JipdaParams::max_cluster_tracks},
      {{"max_joint_events", ipda::ParamType::kInt, "20000", 1, 1e7, "",
        "feasible joint association events a cluster may have (more: parallel IPDA update)",
        nullptr},
       &JipdaParams::max_joint_events},
  };
  return kEntries;
}

std::string trim(std::string_view v) {
  size_t a = 0, b = v.size();
  while (a < b && (v[a] == ' ' || v[a] == '\t' || v[a] == '"' || v[a] == '\'')) ++a;
  while (b > a && (v[b - 1] == ' ' || v[b - 1] == '\t' || v[b - 1] == '"' || v[b - 1] == '\'')) --b;
  return std::string(v.substr(a, b - a));
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Depth-first walk over the feasible events: track t takes no plot or one of
// its gated plots not taken by an earlier track.
class Enumerator {
 public:
  Enumerator(const std::vector<ClusterTrack>& tracks, double pd, double pg, size_t plots)
      : tracks_(tracks), used_(plots, 0), choice_(tracks.size(), -1) {
    w0_.reserve(tracks.size());
    for (const ClusterTrack& t : tracks) w0_.push_back(1.0 - pd * pg * t.p_visible);
  }
  // f(choice, weight) for every event.
  template <class F>
  void run(F&& f) {
    walk(0, 1.0, f);
  }
  // Counts events, stopping after cap + 1.
  size_t count(size_t cap) {
    size_t n = 0;
    count_walk(0, cap, n);
    return n;
  }

 private:
  template <class F>
  void walk(size_t t, double w, F& f) {
    if (t == tracks_.size()) {
      f(choice_, w);
      return;
    }
    const ClusterTrack& tr = tracks_[t];
    choice_[t] = -1;
    walk(t + 1, w * w0_[t], f);
    for (size_t k = 0; k < tr.plots.size(); ++k) {
      const uint32_t j = tr.plots[k];
      if (used_[j]) continue;
      used_[j] = 1;
      choice_[t] = static_cast<int>(k);
      walk(t + 1, w * tr.p_visible * tr.ratios[k], f);
      used_[j] = 0;
    }
    choice_[t] = -1;
  }
  void count_walk(size_t t, size_t cap, size_t& n) {
    if (n > cap) return;
    if (t == tracks_.size()) {
      ++n;
      return;
    }
    count_walk(t + 1, cap, n);
    const ClusterTrack& tr = tracks_[t];
    for (size_t k = 0; k < tr.plots.size() && n <= cap; ++k) {
      const uint32_t j = tr.plots[k];
      if (used_[j]) continue;
      used_[j] = 1;
      count_walk(t + 1, cap, n);
      used_[j] = 0;
    }
  }

  const std::vector<ClusterTrack>& tracks_;
  std::vector<uint8_t> used_;
  std::vector<int> choice_;
  std::vector<double> w0_;
};

size_t plot_span(const std::vector<ClusterTrack>& tracks) {
  size_t n = 0;
  for (const ClusterTrack& t : tracks) {
    if (t.plots.size() != t.ratios.size()) {
      throw std::invalid_argument("ClusterTrack: plots and ratios differ in length");
    }
    for (uint32_t j : t.plots) n = std::max(n, static_cast<size_t>(j) + 1);
  }
  return n;
}

}  // namespace

const std::vector<ipda::ParamInfo>& jipda_param_table() {
  static const std::vector<ipda::ParamInfo> kTable = [] {
    std::vector<ipda::ParamInfo> t;
    for (const Entry& e : entries()) t.push_back(e.info);
    return t;
  }();
  return kTable;
}

std::string set_jipda_param(JipdaParams& p, std::string_view name, std::string_view value) {
  for (const Entry& e : entries()) {
    if (name != e.info.name) continue;
    const std::string v = trim(value);
    const std::string field = "parameter '" + std::string(name) + "'";
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(d)) {
      return field + ": '" + v + "' is not a finite number";
    }
    if (d != std::floor(d)) return field + ": '" + v + "' is not an integer";
    if (d < e.info.min || d > e.info.max) {
      char buf[160];
      std::snprintf(buf, sizeof buf, ": %g is outside [%g, %g]", d, e.info.min, e.info.max);
      return field + buf;
    }
    p.*(e.field) = d;
    return {};
  }
  return "unknown JIPDA parameter '" + std::string(name) + "'";
}

std::string validate_jipda_params(const JipdaParams& p) {
  for (const Entry& e : entries()) {
    JipdaParams scratch = p;
    const std::string err = set_jipda_param(scratch, e.info.name, num(p.*(e.field)));
    if (!err.empty()) return err;
  }
  return {};
}

size_t count_joint_events(const std::vector<ClusterTrack>& tracks, size_t cap) {
  Enumerator en(tracks, 0.0, 0.0, plot_span(tracks));
  return en.count(cap);
}

JointResult joint_association(const std::vector<ClusterTrack>& tracks, double pd, double pg,
                              std::vector<JointEvent>* events) {
  JointResult out;
  const size_t n = tracks.size();
  out.tracks.resize(n);
  for (size_t t = 0; t < n; ++t) out.tracks[t].beta.assign(tracks[t].plots.size(), 0.0);
  Enumerator en(tracks, pd, pg, plot_span(tracks));
  double total = 0.0;
  en.run([&](const std::vector<int>& choice, double w) {
    ++out.events;
    total += w;
    for (size_t t = 0; t < n; ++t) {
      if (choice[t] < 0) {
        out.tracks[t].beta0 += w;
      } else {
        out.tracks[t].beta[static_cast<size_t>(choice[t])] += w;
      }
    }
    if (events) events->push_back({choice, w});
  });
  if (events) {
    for (JointEvent& e : *events) e.probability /= total;
  }
  const double pdpg = pd * pg;
  for (size_t t = 0; t < n; ++t) {
    TrackPosterior& p = out.tracks[t];
    const ClusterTrack& tr = tracks[t];
    p.beta0 /= total;
    for (double& b : p.beta) b /= total;
    p.p_detected = std::accumulate(p.beta.begin(), p.beta.end(), 0.0);
    // Given no plot, Bayes on the track's own chain: P(no plot | state) is
    // 1 - P_D P_G when visible, 1 when invisible or non-existent.
    const double den = 1.0 - pdpg * tr.p_visible;
    const double v0 = tr.p_visible * (1.0 - pdpg) / den;
    const double i0 = tr.p_invisible / den;
    p.p_visible = p.beta0 * v0 + p.p_detected;
    p.p_invisible = p.beta0 * i0;
    const double r = p.p_visible + p.p_invisible;
    p.b.assign(p.beta.size(), 0.0);
    if (r > 0.0) {
      p.b0 = p.beta0 * (v0 + i0) / r;
      for (size_t k = 0; k < p.beta.size(); ++k) p.b[k] = p.beta[k] / r;
    } else {
      p.b0 = 1.0;
    }
  }
  return out;
}

std::vector<std::vector<size_t>> make_clusters(
    const std::vector<std::vector<uint32_t>>& gated_plots, size_t plot_count) {
  const size_t n = gated_plots.size();
  std::vector<size_t> parent(n);
  std::iota(parent.begin(), parent.end(), size_t{0});
  auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  constexpr size_t kNone = static_cast<size_t>(-1);
  std::vector<size_t> owner(plot_count, kNone);
  for (size_t t = 0; t < n; ++t) {
    for (uint32_t j : gated_plots[t]) {
      if (j >= plot_count) throw std::invalid_argument("make_clusters: plot index out of range");
      if (owner[j] == kNone) {
        owner[j] = t;
      } else {
        const size_t a = root(owner[j]), b = root(t);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    }
  }
  // Roots are the smallest index of their cluster (unions keep the smaller),
  // so walking the tracks in order lists each cluster in ascending order.
  std::vector<size_t> slot(n, kNone);
  std::vector<std::vector<size_t>> out;
  for (size_t t = 0; t < n; ++t) {
    const size_t r = root(t);
    if (slot[r] == kNone) {
      slot[r] = out.size();
      out.emplace_back();
    }
    out[slot[r]].push_back(t);
  }
  return out;
}

Tracker::Tracker(const ipda::TrackerParams& params, const JipdaParams& jipda)
    : ipda::Tracker(params), jp_(jipda) {
  const std::string err = validate_jipda_params(jp_);
  if (!err.empty()) throw std::invalid_argument(err);
}

void Tracker::associate(std::vector<std::vector<Gated>>& gated, const ScanContext& ctx) {
  stats_ = {};
  const size_t n = tracks_.size();
  std::vector<std::vector<uint32_t>> plots_of(n);
  size_t plot_count = 0;
  for (size_t i = 0; i < n; ++i) {
    for (const Gated& g : gated[i]) {
      plots_of[i].push_back(g.plot);
      plot_count = std::max(plot_count, static_cast<size_t>(g.plot) + 1);
    }
  }
  const auto max_tracks = static_cast<size_t>(jp_.max_cluster_tracks);
  const auto max_events = static_cast<size_t>(jp_.max_joint_events);
  std::vector<ClusterTrack> ct;
  std::vector<uint32_t> local(plot_count, 0);
  std::vector<uint8_t> mark(plot_count, 0);
  std::vector<uint32_t> seen;
  for (const std::vector<size_t>& cluster : make_clusters(plots_of, plot_count)) {
    if (cluster.size() == 1) {
      // Alone: the joint events are the track's own hypotheses, i.e. IPDA.
      if (!gated[cluster[0]].empty()) ++stats_.clusters;
      ipda_update(tracks_[cluster[0]], gated[cluster[0]], ctx);
      continue;
    }
    ++stats_.clusters;
    ++stats_.joint_clusters;
    stats_.largest_cluster = std::max(stats_.largest_cluster, cluster.size());
    if (cluster.size() > max_tracks) {
      ++stats_.clusters_approximated;
      for (size_t i : cluster) ipda_update(tracks_[i], gated[i], ctx);
      continue;
    }
    // Cluster-local plot ids keep the enumerator's bookkeeping small.
    ct.assign(cluster.size(), {});
    uint32_t next = 0;
    seen.clear();
    for (size_t c = 0; c < cluster.size(); ++c) {
      const Track& t = tracks_[cluster[c]];
      ct[c].p_visible = t.p_visible;
      ct[c].p_invisible = t.p_invisible;
      for (const Gated& g : gated[cluster[c]]) {
        if (!mark[g.plot]) {
          mark[g.plot] = 1;
          seen.push_back(g.plot);
          local[g.plot] = next++;
        }
        ct[c].plots.push_back(local[g.plot]);
        ct[c].ratios.push_back(g.ratio);
      }
    }
    for (uint32_t j : seen) mark[j] = 0;
    bool exact = true;
    double bound = 1.0;  // prod (m_t + 1) >= feasible events
    for (const ClusterTrack& t : ct) bound *= static_cast<double>(t.plots.size() + 1);
    if (bound > static_cast<double>(max_events)) {
      exact = count_joint_events(ct, max_events) <= max_events;
    }
    if (!exact) {
      ++stats_.clusters_approximated;
      for (size_t i : cluster) ipda_update(tracks_[i], gated[i], ctx);
      continue;
    }
    const JointResult jr = joint_association(ct, ctx.pd, ctx.pg);
    stats_.events += jr.events;
    for (size_t c = 0; c < cluster.size(); ++c) {
      const TrackPosterior& p = jr.tracks[c];
      const std::vector<Gated>& g = gated[cluster[c]];
      const bool update_state = !g.empty() && p.p_visible + p.p_invisible > 0.0;
      apply_posterior(tracks_[cluster[c]], g, p.p_visible, p.p_invisible, p.p_detected,
                      update_state, p.b0, p.b, ctx);
    }
  }
}

}  // namespace pelorus::jipda

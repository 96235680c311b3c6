// Leave-one-scenario-out evaluation of the tracker's parameter search.
//
// A parameter set found by searching on the scenarios it is then scored on
// says how well the tracker can fit those scenarios, not how it does on a
// harbour it has not seen. Here the documented search (random sampling, then
// a coordinate search, on a fixed objective) is run on all scenarios but one,
// and the set it finds is scored on the one left out; every scenario is left
// out once. The held-out scores are the honest figure; the search on all
// scenarios gives the set to commit and its (in-sample) score.
//
// The search and the folds are written against an evaluation callback so
// that the split logic is testable without data; `autoferry_cv` wires them to
// the direct replay of Autoferry scenarios (same numbers as track-eval
// through the host).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pelorus/ipda/autoferry.hpp"
#include "pelorus/ipda/evaluation.hpp"
#include "pelorus/ipda/params.hpp"

namespace pelorus::ipda {

// What a candidate fixes: the tracker parameters and the plots' declared
// noise (the radar's error model, read by the tracker with use_plot_sigmas).
struct Candidate {
  TrackerParams tracker;
  PlotNoise noise;
};

// One free parameter: a tracker parameter name, or "source.sigma_range_m" /
// "source.sigma_bearing_deg" for the radar's declared noise.
struct SearchDim {
  std::string name;
  double lo = 0.0, hi = 1.0;
  bool log_scale = false;
};

// The documented search space (README "Leave-one-scenario-out"). Parameters
// that an online estimate replaces are not in it (detection_probability with
// detection_probability_online; clutter_density unless the clutter model is
// parametric without map; the tracker sigmas with use_plot_sigmas, where the
// source's declared noise is searched instead).
std::vector<SearchDim> default_search_space(const TrackerParams& p);

// "a,b,c": the named dimensions of the default space (or of the full table of
// known dimensions); an unknown name is an error naming it.
bool select_search_space(const std::string& names, const TrackerParams& p,
                         std::vector<SearchDim>* out, std::string* error);

// Value of a dimension in / into a candidate (false if the name is unknown
// or the value out of the parameter's range).
bool set_dimension(Candidate* c, const std::string& name, double v);
double get_dimension(const Candidate& c, const std::string& name);

struct SearchOptions {
  int random_samples = 300;     // after the start point
  int local_evaluations = 300;  // coordinate search budget
  uint64_t seed = 1;
  // Weight of (1 - mean coverage) in the objective: 50, the committed procedure's (a missed
  // vessel costs a collision-avoidance chain more than a false track; README "Which procedure
  // is committed"). 20 was the weight before; it asks for fewer false tracks.
  double coverage_weight = 50.0;
};

// The objective minimised by the search (lower is better), from the per
// scenario results of the tuning scenarios:
//   mean GOSPA + w (1 - mean coverage) + 0.5 false tracks/scenario + 2 breaks/scenario,
// w = coverage_weight (SearchOptions; 50 by default).
double tuning_objective(const std::vector<EvalResult>& per_scenario, double coverage_weight = 50.0);

struct SearchResult {
  Candidate best;
  double objective = 0.0;
  int evaluations = 0;
};

// Minimises `score` over `dims` starting from `start` (also the first point
// evaluated). `score` returns +inf for an invalid candidate.
SearchResult search_parameters(const Candidate& start, const std::vector<SearchDim>& dims,
                               const SearchOptions& opt,
                               const std::function<double(const Candidate&)>& score);

// Scenario index -> its result under a candidate.
using ScenarioEval = std::function<EvalResult(const Candidate&, size_t scenario)>;

struct CvFold {
  size_t held_out = 0;
  std::vector<size_t> tuned_on;
  SearchResult search;
  EvalResult held_out_result;
};

// The folds: scenario k held out, all others tuned on.
std::vector<CvFold> leave_one_out_splits(size_t scenarios);

// Runs every fold: the search sees only the fold's tuning scenarios, then the
// held-out scenario is scored once with the found candidate.
std::vector<CvFold> leave_one_out(size_t scenarios, const Candidate& start,
                                  const std::vector<SearchDim>& dims, const SearchOptions& opt,
                                  const ScenarioEval& eval);

// `c` with every free dimension at its parameter default (TrackerParams{} /
// PlotNoise{}, clamped to the dimension's range): where every search starts,
// so that no fold starts from values tuned on its held-out scenario.
Candidate neutral_start(const Candidate& c, const std::vector<SearchDim>& dims);

// The whole Autoferry procedure: folds, then the search on all scenarios,
// each from neutral_start(given). Prints one JSON object (README): held_out
// (the folds' held-out scores), in_sample (the all-scenario search's set on
// the same scenarios), in_sample_params, start, config (`given` as it is).
std::string autoferry_cv_json(const std::vector<AutoferryScenario>& scenarios,
                              const Candidate& start, const std::vector<SearchDim>& dims,
                              const SearchOptions& opt, const EvalParams& scoring,
                              const TrackerFactory& make = {});

}  // namespace pelorus::ipda

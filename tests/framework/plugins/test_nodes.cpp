// Small plugins that exercise the host: a periodic source, a triggered relay,
// a sink that reports what it saw, a node that fails on purpose, and a node
// with one parameter of every type. Built only for the framework tests.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <optional>
#include <pelorus/sdk/plugin.hpp>
#include <thread>

// The benchmark builds this same file with its own id prefix (bench/CMakeLists.txt).
#ifndef PEL_TEST_ID_PREFIX
#define PEL_TEST_ID_PREFIX "org.pelorus.test."
#endif

namespace {

class Counter : public pelorus::Node {
 public:
  static pelorus::PluginSpec spec() {
    return pelorus::PluginSpec(PEL_TEST_ID_PREFIX "counter", PEL_KIND_SIMULATOR)
        .description("publishes NavState with north_m = step count")
        .output<pel_nav_state_t>("out")
        .output<pel_tracks_t>("tracks")
        .param_int("stop_after", 0, 0, 1000000000, "request stop after this many steps (0 = never)")
        .param_int("tracks", 0, 0, 10000, "number of tracks to publish per step");
  }
  using Node::Node;
  void configure() override {
    stop_after_ = param_int("stop_after");
    ntracks_ = param_int("tracks");
    rng_ = seed();
  }
  void step(int64_t now) override {
    ++count_;
    auto m = pelorus::make_message<pel_nav_state_t>(now);
    m.north_m = double(count_);
    rng_ = rng_ * 6364136223846793005ull + 1442695040888963407ull;
    m.east_m = double(rng_ >> 40);
    publish(0, m);
    if (ntracks_ > 0) {
      std::vector<pel_track_t> tr(static_cast<size_t>(ntracks_));
      for (size_t i = 0; i < tr.size(); ++i) {
        tr[i].id = i + 1;
        tr[i].status = PEL_TRACK_CONFIRMED;
        tr[i].state[0] = double(count_) + double(i);
        tr[i].existence = 0.99;
      }
      auto t = pelorus::make_message<pel_tracks_t>(now);
      t.scan = uint32_t(count_);
      t.tracks = pelorus::make_span(tr);
      publish(1, t);
    }
    if (stop_after_ > 0 && count_ >= stop_after_) request_stop("counted enough");
  }

 private:
  int64_t count_ = 0, stop_after_ = 0, ntracks_ = 0;
  uint64_t rng_ = 0;
};

class Relay : public pelorus::Node {
 public:
  static pelorus::PluginSpec spec() {
    return pelorus::PluginSpec(PEL_TEST_ID_PREFIX "relay", PEL_KIND_OTHER)
        .input<pel_nav_state_t>("in", PEL_PORT_REQUIRED)
        .output<pel_nav_state_t>("out")
        .param_double("add", 1.0, -1e9, 1e9, "m", "added to north_m");
  }
  using Node::Node;
  void configure() override { add_ = param_double("add"); }
  void on_input(uint32_t, const void* msg) override {
    last_ = *static_cast<const pel_nav_state_t*>(msg);
    have_ = true;
  }
  void step(int64_t now) override {
    if (!have_) return;
    auto m = last_;
    m.header.stamp_ns = now;
    m.north_m += add_;
    publish(0, m);
  }

 private:
  pel_nav_state_t last_{};
  bool have_ = false;
  double add_ = 1;
};

class Sink : public pelorus::Node {
 public:
  static pelorus::PluginSpec spec() {
    return pelorus::PluginSpec(PEL_TEST_ID_PREFIX "sink", PEL_KIND_EVALUATION)
        .input<pel_nav_state_t>("in", PEL_PORT_MULTIPLE)
        .input<pel_tracks_t>("tracks")
        .param_path("out_file", false, "where to write 'count last_north tracks' at deactivate");
  }
  using Node::Node;
  void configure() override { out_ = param_string("out_file"); }
  void on_input(uint32_t port, const void* msg) override {
    if (port == 0) {
      ++count_;
      last_ = static_cast<const pel_nav_state_t*>(msg)->north_m;
    } else {
      auto* t = static_cast<const pel_tracks_t*>(msg);
      for (auto tr : pelorus::Span<pel_track_t>(t->tracks)) track_sum_ += tr.state[0];
      tracks_ += pelorus::Span<pel_track_t>(t->tracks).size();
    }
  }
  void deactivate() override {
    if (out_.empty()) return;
    std::ofstream f(out_);
    f << count_ << " " << last_ << " " << tracks_ << " " << track_sum_ << "\n";
  }

 private:
  std::string out_;
  int64_t count_ = 0;
  double last_ = 0;
  uint64_t tracks_ = 0;
  double track_sum_ = 0;
};

class Faulty : public pelorus::Node {
 public:
  static pelorus::PluginSpec spec() {
    return pelorus::PluginSpec(PEL_TEST_ID_PREFIX "faulty", PEL_KIND_OTHER)
        .output<pel_tracks_t>("out")
        .output<pel_nav_state_t>("nav")
        .param_string("mode", "throw",
                      "throw | error | malformed | fatal | configure | hang | stubborn | nan")
        .param_string("marker", "",
                      "hang: file created when the step starts to hang; stubborn: hangs only "
                      "while this file does not exist yet (creates it), so that a retry runs");
  }
  using Node::Node;
  void configure() override {
    mode_ = param_string("mode");
    marker_ = param_string("marker");
    if (mode_ == "configure") throw pelorus::ConfigError("configure refused on purpose");
  }
  void step(int64_t now) override {
    if (mode_ == "throw") throw std::runtime_error("step threw on purpose");
    if (mode_ == "error") throw pelorus::Error("step failed on purpose");
    if (mode_ == "fatal") throw pelorus::Error("fatal on purpose", PEL_ERR_FATAL);
    if (mode_ == "hang") {
      if (!marker_.empty()) std::ofstream(marker_) << "hanging\n";
      for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    }
    if (mode_ == "stubborn") {  // a plugin that takes SIGTERM away from the host, then hangs
      std::error_code ec;
      if (!marker_.empty() && std::filesystem::exists(marker_, ec)) return;
      std::signal(SIGTERM, SIG_IGN);
      if (!marker_.empty()) std::ofstream(marker_) << "hanging, ignoring SIGTERM\n";
      for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
    }
    if (mode_ == "nan") {  // a state that blew up, after one good step
      auto m = pelorus::make_message<pel_nav_state_t>(now);
      m.valid = PEL_NAV_VALID_POSITION;
      m.north_m = steps_++ ? std::nan("") : 0.0;
      publish(1, m);
    }
    if (mode_ == "malformed") {
      auto t = pelorus::make_message<pel_tracks_t>(now);
      t.tracks.count = 5;  // but no data: the host must refuse it
      t.tracks.stride = sizeof(pel_track_t);
      publish(0, t);
    }
  }

 private:
  std::string mode_, marker_;
  int steps_ = 0;
};

class Params : public pelorus::Node {
 public:
  static pelorus::PluginSpec spec() {
    return pelorus::PluginSpec(PEL_TEST_ID_PREFIX "params", PEL_KIND_OTHER)
        .input<pel_nav_state_t>("in", PEL_PORT_REQUIRED)
        .param_double("gain", 1.0, 0.0, 10.0, "", "a bounded number")
        .param_int("count", 3, 1, 5, "a bounded integer")
        .param_bool("flag", false, "a switch")
        .param_string("label", "x", "a string")
        .param_array("weights", {1.0, 2.0}, 0.0, 100.0, "", "numbers")
        .required_double("needed", -1.0, 1.0, "", "must be given");
  }
  using Node::Node;
};

// The SDK's declarative style: typed port handles, parameters bound to a config
// struct, an optional parameter and a choice. Each input is answered on `out` with
// north = in.north * gain (at most `limit` if set), east = 1 for mode `scale`.
class Bound : public pelorus::Node {
 public:
  enum class Mode { kCopy, kScale };
  struct Config {
    double gain = 2.0;
    std::optional<double> limit;
    Mode mode = Mode::kCopy;
    std::string label = "x";
    std::optional<bool> flag;
    int64_t count = 3;
    std::vector<double> weights{1.0, 2.0};
  };
  static constexpr pelorus::Input<pel_nav_state_t> in{"in", PEL_PORT_REQUIRED, "state"};
  static constexpr pelorus::Output<pel_nav_state_t> unused{"unused", "never published"};
  static constexpr pelorus::Output<pel_nav_state_t> out{"out", "scaled state"};
  static pelorus::PluginSpec spec() {
    return pelorus::PluginSpec(PEL_TEST_ID_PREFIX "bound", PEL_KIND_OTHER)
        .input(in, &Bound::on_state)
        .output(unused)
        .output(out)
        .param("gain", &Config::gain, 0.0, 10.0, "", "a bounded number")
        .param("limit", &Config::limit, 0.0, 100.0, "m", "a bound on north (absent: none)")
        .choice("mode", &Config::mode, {{"copy", Mode::kCopy}, {"scale", Mode::kScale}},
                "what to do")
        .choice("label", &Config::label, {"x", "y"}, "a string of two")
        .param("flag", &Config::flag, "a switch that may be absent")
        .param("count", &Config::count, 1, 5, "", "a bounded integer")
        .param("weights", &Config::weights, 0.0, 100.0, "", "numbers");
  }
  using Node::Node;
  void configure() override {
    cfg_ = params<Config>();
    log_info("gain " + std::to_string(cfg_.gain) + " limit " +
             (cfg_.limit ? std::to_string(*cfg_.limit) : "absent") + " mode " +
             (cfg_.mode == Mode::kScale ? "scale" : "copy") + " label " + cfg_.label + " flag " +
             (cfg_.flag ? (*cfg_.flag ? "true" : "false") : "absent") + " count " +
             std::to_string(cfg_.count) + " weights " + std::to_string(cfg_.weights.size()));
  }
  void on_state(const pel_nav_state_t& m) {
    pel_nav_state_t r = m;
    r.north_m = m.north_m * cfg_.gain;
    if (cfg_.limit) r.north_m = std::min(r.north_m, *cfg_.limit);
    r.east_m = cfg_.mode == Mode::kScale ? 1.0 : 0.0;
    publish(out, r);
  }

 private:
  Config cfg_;
};

}  // namespace

PEL_REGISTER_NODE(Counter);
PEL_REGISTER_NODE(Relay);
PEL_REGISTER_NODE(Sink);
PEL_REGISTER_NODE(Faulty);
PEL_REGISTER_NODE(Params);
PEL_REGISTER_NODE(Bound);
PEL_PLUGIN_LIBRARY();

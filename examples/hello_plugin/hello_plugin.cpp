// A third-party plugin written with the installed Pelorus SDK and libs/marine
// (pelorus::marine): it watches the own ship's NavState and publishes a
// GuidanceReference that holds one course at a configured speed ("course
// keeper"), never above the vessel's nominal maximum speed.
//
// It implements the SDK's Guidance role (ports nav -> guidance), so it can
// replace any other guidance plugin by changing the graph's `plugin:` line.
// Its parameters are the members of Config: the initial values are the
// defaults, a std::optional is a parameter that may be absent, and a choice is
// an enumeration the host checks (`pelorus validate`).
#include <algorithm>
#include <optional>
#include <pelorus/marine/angles.hpp>
#include <pelorus/marine/vessel_params.hpp>
#include <pelorus/sdk/kinds.hpp>

namespace {

class CourseKeeper : public pelorus::Guidance {
 public:
  enum class Hold { kFirstHeading, kFirstCourse };
  struct Config {
    double speed_mps = 5.0;
    std::optional<double> course_deg;  // absent: take it from the first nav
    Hold hold = Hold::kFirstHeading;
  };

  static pelorus::PluginSpec spec() {
    return base_spec("com.example.course_keeper")  // ports: nav -> guidance
        .name("Course keeper")
        .vendor("Example Marine Ltd")
        .version("1.1.0")
        .description("holds one course at a fixed speed")
        .param("speed_mps", &Config::speed_mps, 0.0, 30.0, "m/s", "speed to hold")
        .param("course_deg", &Config::course_deg, -180.0, 360.0, "deg",
               "course to hold; absent = from the first nav (see `hold`)")
        .choice("hold", &Config::hold,
                {{"heading", Hold::kFirstHeading}, {"course", Hold::kFirstCourse}},
                "without course_deg: hold the first heading or the first course over ground");
  }
  using Guidance::Guidance;

  void configure() override {
    cfg_ = params<Config>();
    // The built-in Telemetron set stands in for the vessel a real plugin would read from a file.
    cfg_.speed_mps = std::min(cfg_.speed_mps, pelorus::marine::telemetron_params().max_speed_mps);
    if (cfg_.course_deg)
      course_ = pelorus::marine::wrap_to_pi(pelorus::marine::deg2rad(*cfg_.course_deg));
  }
  void on_nav(const pel_nav_state_t& nav) override {
    if (!course_) {
      course_ = pelorus::marine::wrap_to_pi(cfg_.hold == Hold::kFirstCourse ? nav.course_rad
                                                                            : nav.heading_rad);
      log_info("holding course " + std::to_string(*course_) + " rad");
    }
    auto ref = pelorus::make_message<pel_guidance_reference_t>(now_ns());
    ref.course_rad = *course_;
    ref.speed_mps = cfg_.speed_mps;
    publish(out::guidance, ref);  // a message of another type would not compile
  }

 private:
  Config cfg_;
  std::optional<double> course_;
};

}  // namespace

PEL_REGISTER_NODE(CourseKeeper);
PEL_PLUGIN_LIBRARY();

// A third-party plugin written with the installed Pelorus SDK and libs/marine
// (pelorus::marine): it watches the own ship's NavState and publishes a
// GuidanceReference that holds the course it first saw at a configured speed
// ("course keeper"), never above the vessel's nominal maximum speed.
#include <algorithm>
#include <pelorus/marine/angles.hpp>
#include <pelorus/marine/vessel_params.hpp>
#include <pelorus/sdk/kinds.hpp>

namespace {

class CourseKeeper : public pelorus::Guidance {
 public:
  static pelorus::PluginSpec spec() {
    return base_spec("com.example.course_keeper")  // ports: nav -> guidance
        .name("Course keeper")
        .vendor("Example Marine Ltd")
        .version("1.0.0")
        .description("holds the initial course at a fixed speed")
        .param_double("speed_mps", 5.0, 0.0, 30.0, "m/s", "speed to hold");
  }
  using Guidance::Guidance;
  void configure() override {
    // The built-in Telemetron set stands in for the vessel a real plugin would read from a file.
    speed_ =
        std::min(param_double("speed_mps"), pelorus::marine::telemetron_params().max_speed_mps);
  }
  void on_nav(const pel_nav_state_t& nav) override {
    if (!have_) {
      course_ = pelorus::marine::wrap_to_pi(nav.heading_rad);
      have_ = true;
      log_info("holding course " + std::to_string(course_) + " rad");
    }
    auto ref = pelorus::make_message<pel_guidance_reference_t>(now_ns());
    ref.course_rad = course_;
    ref.speed_mps = speed_;
    publish(kGuidance, ref);
  }

 private:
  double speed_ = 5, course_ = 0;
  bool have_ = false;
};

}  // namespace

PEL_REGISTER_NODE(CourseKeeper);
PEL_PLUGIN_LIBRARY();

// SPDX-License-Identifier: Apache-2.0
// Pelorus C++ SDK: base classes per plugin kind with the standard ports.
//
// Swapping one algorithm for another in a vessel's graph only changes the
// `plugin:` line when both implementations have the same ports, as Nav2
// plugins implement the nav2_core interfaces. These bases fix the kind, the
// port names, types and order (typed handles in `in::` / `out::`) and deliver
// every input to a typed virtual callback; a derived plugin overrides the
// callbacks it needs, publishes with `publish(out::x, message)`, and may append
// ports and parameters of its own to `base_spec(...)`, or reword a port's
// description with `.describe("nav", "...")`.
#pragma once

#include <pelorus/sdk/plugin.hpp>

namespace pelorus {

/// plots [RadarPlots, required], nav [NavState] -> tracks [Tracks]
class Tracker : public Node {
 public:
  struct in {
    static constexpr Input<pel_radar_plots_t> plots{"plots", PEL_PORT_REQUIRED,
                                                    "detections of one scan"};
    static constexpr Input<pel_nav_state_t> nav{"nav", 0, "own ship"};
  };
  struct out {
    static constexpr Output<pel_tracks_t> tracks{"tracks", "confirmed tracks + terminations"};
  };
  static PluginSpec base_spec(std::string id) {
    return PluginSpec(std::move(id), PEL_KIND_TRACKER)
        .input(in::plots, &Tracker::on_plots)
        .input(in::nav, &Tracker::on_nav)
        .output(out::tracks);
  }
  using Node::Node;
  virtual void on_plots(const pel_radar_plots_t& plots) = 0;
  virtual void on_nav(const pel_nav_state_t& nav) { (void)nav; }
};

/// tracks [Tracks], truth [GroundTruth], nav [NavState] -> obstacles [Obstacles]
class ObstacleManager : public Node {
 public:
  struct in {
    static constexpr Input<pel_tracks_t> tracks{"tracks", 0, "tracker output"};
    static constexpr Input<pel_ground_truth_t> truth{"truth", 0, "simulator ground truth"};
    static constexpr Input<pel_nav_state_t> nav{"nav", 0, "own ship"};
  };
  struct out {
    static constexpr Output<pel_obstacles_t> obstacles{"obstacles",
                                                       "obstacles for collision avoidance"};
  };
  static PluginSpec base_spec(std::string id) {
    return PluginSpec(std::move(id), PEL_KIND_OBSTACLE_MANAGER)
        .input(in::tracks, &ObstacleManager::on_tracks)
        .input(in::truth, &ObstacleManager::on_truth)
        .input(in::nav, &ObstacleManager::on_nav)
        .output(out::obstacles);
  }
  using Node::Node;
  virtual void on_tracks(const pel_tracks_t& t) { (void)t; }
  virtual void on_truth(const pel_ground_truth_t& t) { (void)t; }
  virtual void on_nav(const pel_nav_state_t& n) { (void)n; }
};

/// nav [NavState, required], obstacles [Obstacles, required], guidance [GuidanceReference]
///   -> colav [ColavCommand], diagnostics [ColavDiagnostics]
class CollisionAvoidance : public Node {
 public:
  struct in {
    static constexpr Input<pel_nav_state_t> nav{"nav", PEL_PORT_REQUIRED, "own ship"};
    static constexpr Input<pel_obstacles_t> obstacles{"obstacles", PEL_PORT_REQUIRED,
                                                      "obstacle manager output"};
    static constexpr Input<pel_guidance_reference_t> guidance{"guidance", 0, "chi_d, u_d"};
  };
  struct out {
    static constexpr Output<pel_colav_command_t> colav{"colav", "course offset / speed factor"};
    static constexpr Output<pel_colav_diagnostics_t> diagnostics{"diagnostics",
                                                                 "costs of every behaviour"};
  };
  static PluginSpec base_spec(std::string id) {
    return PluginSpec(std::move(id), PEL_KIND_COLLISION_AVOIDANCE)
        .input(in::nav, &CollisionAvoidance::on_nav)
        .input(in::obstacles, &CollisionAvoidance::on_obstacles)
        .input(in::guidance, &CollisionAvoidance::on_guidance)
        .output(out::colav)
        .output(out::diagnostics);
  }
  using Node::Node;
  virtual void on_nav(const pel_nav_state_t& n) { (void)n; }
  virtual void on_obstacles(const pel_obstacles_t& o) { (void)o; }
  virtual void on_guidance(const pel_guidance_reference_t& g) { (void)g; }
};

/// nav [NavState, required] -> guidance [GuidanceReference]
class Guidance : public Node {
 public:
  struct in {
    static constexpr Input<pel_nav_state_t> nav{"nav", PEL_PORT_REQUIRED, "own ship"};
  };
  struct out {
    static constexpr Output<pel_guidance_reference_t> guidance{"guidance", "chi_d, u_d"};
  };
  static PluginSpec base_spec(std::string id) {
    return PluginSpec(std::move(id), PEL_KIND_GUIDANCE)
        .input(in::nav, &Guidance::on_nav)
        .output(out::guidance);
  }
  using Node::Node;
  virtual void on_nav(const pel_nav_state_t& n) = 0;
};

/// nav [NavState, required], guidance [GuidanceReference, required], colav [ColavCommand]
///   -> actuator [ActuatorCommand]
class Controller : public Node {
 public:
  struct in {
    static constexpr Input<pel_nav_state_t> nav{"nav", PEL_PORT_REQUIRED, "own ship"};
    static constexpr Input<pel_guidance_reference_t> guidance{"guidance", PEL_PORT_REQUIRED,
                                                              "chi_d, u_d"};
    static constexpr Input<pel_colav_command_t> colav{"colav", 0,
                                                      "collision-avoidance modification"};
  };
  struct out {
    static constexpr Output<pel_actuator_command_t> actuator{"actuator", "forces and moment"};
  };
  static PluginSpec base_spec(std::string id) {
    return PluginSpec(std::move(id), PEL_KIND_CONTROLLER)
        .input(in::nav, &Controller::on_nav)
        .input(in::guidance, &Controller::on_guidance)
        .input(in::colav, &Controller::on_colav)
        .output(out::actuator);
  }
  using Node::Node;
  virtual void on_nav(const pel_nav_state_t& n) { (void)n; }
  virtual void on_guidance(const pel_guidance_reference_t& g) { (void)g; }
  virtual void on_colav(const pel_colav_command_t& c) { (void)c; }
};

/// -> spokes [RadarSpokes], status [RadarStatus]; hardware drivers poll their devices in step().
class RadarDriver : public Node {
 public:
  struct out {
    static constexpr Output<pel_radar_spokes_t> spokes{"spokes", "radar video"};
    static constexpr Output<pel_radar_status_t> status{"status", "what the radar reports"};
  };
  static PluginSpec base_spec(std::string id) {
    return PluginSpec(std::move(id), PEL_KIND_HARDWARE_DRIVER)
        .output(out::spokes)
        .output(out::status);
  }
  using Node::Node;
};

}  // namespace pelorus

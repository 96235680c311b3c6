// SPDX-License-Identifier: Apache-2.0
// Pelorus C++ SDK: base classes per plugin kind with the standard ports.
//
// Swapping one algorithm for another in a vessel's graph only changes the
// `plugin:` line when both implementations have the same ports. These bases fix
// the kind, the port names and their order, and dispatch inputs to typed
// callbacks; a derived plugin may append ports of its own after them
// (`base_spec(...)` returns a PluginSpec to extend).
#pragma once

#include <pelorus/sdk/plugin.hpp>

namespace pelorus {

/// plots [RadarPlots, required], nav [NavState] -> tracks [Tracks]
class Tracker : public Node {
 public:
  enum Inputs : uint32_t { kPlots = 0, kNav = 1 };
  enum Outputs : uint32_t { kTracks = 0 };
  static PluginSpec base_spec(std::string id) {
    return PluginSpec(std::move(id), PEL_KIND_TRACKER)
        .input<pel_radar_plots_t>("plots", PEL_PORT_REQUIRED, "detections of one scan")
        .input<pel_nav_state_t>("nav", 0, "own ship")
        .output<pel_tracks_t>("tracks", "confirmed tracks + terminations");
  }
  using Node::Node;
  virtual void on_plots(const pel_radar_plots_t& plots) = 0;
  virtual void on_nav(const pel_nav_state_t& nav) { (void)nav; }
  void on_input(uint32_t port, const void* m) override {
    if (port == kPlots)
      on_plots(*static_cast<const pel_radar_plots_t*>(m));
    else if (port == kNav)
      on_nav(*static_cast<const pel_nav_state_t*>(m));
    else
      on_extra_input(port, m);
  }
  virtual void on_extra_input(uint32_t port, const void* m) {
    (void)port;
    (void)m;
  }
};

/// tracks [Tracks], truth [GroundTruth], nav [NavState] -> obstacles [Obstacles]
class ObstacleManager : public Node {
 public:
  enum Inputs : uint32_t { kTracks = 0, kTruth = 1, kNav = 2 };
  enum Outputs : uint32_t { kObstacles = 0 };
  static PluginSpec base_spec(std::string id) {
    return PluginSpec(std::move(id), PEL_KIND_OBSTACLE_MANAGER)
        .input<pel_tracks_t>("tracks", 0, "tracker output")
        .input<pel_ground_truth_t>("truth", 0, "simulator ground truth")
        .input<pel_nav_state_t>("nav", 0, "own ship")
        .output<pel_obstacles_t>("obstacles", "obstacles for collision avoidance");
  }
  using Node::Node;
  virtual void on_tracks(const pel_tracks_t& t) { (void)t; }
  virtual void on_truth(const pel_ground_truth_t& t) { (void)t; }
  virtual void on_nav(const pel_nav_state_t& n) { (void)n; }
  void on_input(uint32_t port, const void* m) override {
    if (port == kTracks)
      on_tracks(*static_cast<const pel_tracks_t*>(m));
    else if (port == kTruth)
      on_truth(*static_cast<const pel_ground_truth_t*>(m));
    else if (port == kNav)
      on_nav(*static_cast<const pel_nav_state_t*>(m));
  }
};

/// nav [NavState, required], obstacles [Obstacles, required], guidance [GuidanceReference]
///   -> colav [ColavCommand], diagnostics [ColavDiagnostics]
class CollisionAvoidance : public Node {
 public:
  enum Inputs : uint32_t { kNav = 0, kObstacles = 1, kGuidance = 2 };
  enum Outputs : uint32_t { kColav = 0, kDiagnostics = 1 };
  static PluginSpec base_spec(std::string id) {
    return PluginSpec(std::move(id), PEL_KIND_COLLISION_AVOIDANCE)
        .input<pel_nav_state_t>("nav", PEL_PORT_REQUIRED, "own ship")
        .input<pel_obstacles_t>("obstacles", PEL_PORT_REQUIRED, "obstacle manager output")
        .input<pel_guidance_reference_t>("guidance", 0, "chi_d, u_d")
        .output<pel_colav_command_t>("colav", "course offset / speed factor")
        .output<pel_colav_diagnostics_t>("diagnostics", "costs of every behaviour");
  }
  using Node::Node;
  virtual void on_nav(const pel_nav_state_t& n) { (void)n; }
  virtual void on_obstacles(const pel_obstacles_t& o) { (void)o; }
  virtual void on_guidance(const pel_guidance_reference_t& g) { (void)g; }
  void on_input(uint32_t port, const void* m) override {
    if (port == kNav)
      on_nav(*static_cast<const pel_nav_state_t*>(m));
    else if (port == kObstacles)
      on_obstacles(*static_cast<const pel_obstacles_t*>(m));
    else if (port == kGuidance)
      on_guidance(*static_cast<const pel_guidance_reference_t*>(m));
  }
};

/// nav [NavState, required] -> guidance [GuidanceReference]
class Guidance : public Node {
 public:
  enum Inputs : uint32_t { kNav = 0 };
  enum Outputs : uint32_t { kGuidance = 0 };
  static PluginSpec base_spec(std::string id) {
    return PluginSpec(std::move(id), PEL_KIND_GUIDANCE)
        .input<pel_nav_state_t>("nav", PEL_PORT_REQUIRED, "own ship")
        .output<pel_guidance_reference_t>("guidance", "chi_d, u_d");
  }
  using Node::Node;
  virtual void on_nav(const pel_nav_state_t& n) = 0;
  void on_input(uint32_t port, const void* m) override {
    if (port == kNav) on_nav(*static_cast<const pel_nav_state_t*>(m));
  }
};

/// nav [NavState, required], guidance [GuidanceReference, required], colav [ColavCommand]
///   -> actuator [ActuatorCommand]
class Controller : public Node {
 public:
  enum Inputs : uint32_t { kNav = 0, kGuidance = 1, kColav = 2 };
  enum Outputs : uint32_t { kActuator = 0 };
  static PluginSpec base_spec(std::string id) {
    return PluginSpec(std::move(id), PEL_KIND_CONTROLLER)
        .input<pel_nav_state_t>("nav", PEL_PORT_REQUIRED, "own ship")
        .input<pel_guidance_reference_t>("guidance", PEL_PORT_REQUIRED, "chi_d, u_d")
        .input<pel_colav_command_t>("colav", 0, "collision-avoidance modification")
        .output<pel_actuator_command_t>("actuator", "forces and moment");
  }
  using Node::Node;
  virtual void on_nav(const pel_nav_state_t& n) { (void)n; }
  virtual void on_guidance(const pel_guidance_reference_t& g) { (void)g; }
  virtual void on_colav(const pel_colav_command_t& c) { (void)c; }
  void on_input(uint32_t port, const void* m) override {
    if (port == kNav)
      on_nav(*static_cast<const pel_nav_state_t*>(m));
    else if (port == kGuidance)
      on_guidance(*static_cast<const pel_guidance_reference_t*>(m));
    else if (port == kColav)
      on_colav(*static_cast<const pel_colav_command_t*>(m));
  }
};

/// -> spokes [RadarSpokes], status [RadarStatus]; hardware drivers poll their devices in step().
class RadarDriver : public Node {
 public:
  enum Outputs : uint32_t { kSpokes = 0, kStatus = 1 };
  static PluginSpec base_spec(std::string id) {
    return PluginSpec(std::move(id), PEL_KIND_HARDWARE_DRIVER)
        .output<pel_radar_spokes_t>("spokes", "radar video")
        .output<pel_radar_status_t>("status", "what the radar reports");
  }
  using Node::Node;
};

}  // namespace pelorus

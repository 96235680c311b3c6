#include "schema.hpp"

#include <pelorus/abi/messages.h>

#include <cmath>
#include <cstring>
#include <sstream>

namespace pelorus::host {
namespace {

#define F64(T, f)                         \
  Field {                                 \
#f, offsetof(T, f), FieldType::F64, 1 \
  }
#define I64(T, f)                         \
  Field {                                 \
#f, offsetof(T, f), FieldType::I64, 1 \
  }
#define U64(T, f)                         \
  Field {                                 \
#f, offsetof(T, f), FieldType::U64, 1 \
  }
#define I32(T, f)                         \
  Field {                                 \
#f, offsetof(T, f), FieldType::I32, 1 \
  }
#define U32(T, f)                         \
  Field {                                 \
#f, offsetof(T, f), FieldType::U32, 1 \
  }
#define CHARS(T, f)                                                \
  Field {                                                          \
#f, offsetof(T, f), FieldType::Chars, sizeof(((T*)nullptr)->f) \
  }
#define ARR(T, f)                                                                      \
  Field {                                                                              \
#f, offsetof(T, f), FieldType::F64Array, sizeof(((T*)nullptr)->f) / sizeof(double) \
  }
#define HDR(T) I64(T, header.stamp_ns)

// Own-ship state and the simulator's truth.
void add_navigation(std::vector<Schema>& s) {
  s.push_back({PEL_SCHEMA_NAV_STATE,
               PEL_SCHEMA_NAV_STATE_VERSION,
               sizeof(pel_nav_state_t),
               {HDR(pel_nav_state_t), U32(pel_nav_state_t, valid), F64(pel_nav_state_t, north_m),
                F64(pel_nav_state_t, east_m), F64(pel_nav_state_t, heading_rad),
                F64(pel_nav_state_t, surge_mps), F64(pel_nav_state_t, sway_mps),
                F64(pel_nav_state_t, yaw_rate_radps), F64(pel_nav_state_t, course_rad),
                F64(pel_nav_state_t, speed_mps), F64(pel_nav_state_t, lat_rad),
                F64(pel_nav_state_t, lon_rad)},
               {}});
  using VT = pel_vessel_truth_t;
  s.push_back(
      {PEL_SCHEMA_GROUND_TRUTH,
       PEL_SCHEMA_GROUND_TRUTH_VERSION,
       sizeof(pel_ground_truth_t),
       {HDR(pel_ground_truth_t)},
       {{"vessels",
         offsetof(pel_ground_truth_t, vessels),
         sizeof(VT),
         {U32(VT, id), U32(VT, flags), F64(VT, north_m), F64(VT, east_m), F64(VT, heading_rad),
          F64(VT, course_rad), F64(VT, speed_mps), F64(VT, v_north_mps), F64(VT, v_east_mps),
          F64(VT, yaw_rate_radps), F64(VT, length_m), F64(VT, width_m), CHARS(VT, name)}}}});
}

// Radar spokes, plots and status.
void add_radar(std::vector<Schema>& s) {
  using SP = pel_radar_spoke_t;
  s.push_back(
      {PEL_SCHEMA_RADAR_SPOKES,
       PEL_SCHEMA_RADAR_SPOKES_VERSION,
       sizeof(pel_radar_spokes_t),
       {HDR(pel_radar_spokes_t), U32(pel_radar_spokes_t, radar_type),
        U32(pel_radar_spokes_t, spokes_per_revolution), U32(pel_radar_spokes_t, sample_bits),
        U32(pel_radar_spokes_t, revolution)},
       {{"spokes",
         offsetof(pel_radar_spokes_t, spokes),
         sizeof(SP),
         {I64(SP, stamp_ns), F64(SP, angle_rad), F64(SP, bearing_rad), F64(SP, range_m),
          U32(SP, angle_index), U32(SP, flags), U32(SP, sample_offset), U32(SP, sample_count)}},
        {"samples", offsetof(pel_radar_spokes_t, samples), 1, {}}}});
  using PL = pel_radar_plot_t;
  s.push_back({PEL_SCHEMA_RADAR_PLOTS,
               PEL_SCHEMA_RADAR_PLOTS_VERSION,
               sizeof(pel_radar_plots_t),
               {HDR(pel_radar_plots_t), U32(pel_radar_plots_t, scan),
                F64(pel_radar_plots_t, scan_period_s), F64(pel_radar_plots_t, max_range_m)},
               {{"plots",
                 offsetof(pel_radar_plots_t, plots),
                 sizeof(PL),
                 {I64(PL, stamp_ns), F64(PL, range_m), F64(PL, bearing_rad), F64(PL, sigma_range_m),
                  F64(PL, sigma_bearing_rad), F64(PL, north_m), F64(PL, east_m), ARR(PL, cov_ne),
                  F64(PL, sensor_north_m), F64(PL, sensor_east_m), F64(PL, extent_range_m),
                  F64(PL, extent_cross_m), F64(PL, amplitude), U32(PL, cells)}}}});
  using RS = pel_radar_status_t;
  s.push_back({PEL_SCHEMA_RADAR_STATUS,
               PEL_SCHEMA_RADAR_STATUS_VERSION,
               sizeof(RS),
               {HDR(RS), U32(RS, radar_type), U32(RS, power_state), F64(RS, range_m), I32(RS, gain),
                I32(RS, sea_clutter), I32(RS, rain_clutter), I32(RS, interference_rejection),
                U32(RS, datagrams_ok), U32(RS, datagrams_rejected), CHARS(RS, serial)},
               {}});
}

// Tracks and obstacles.
void add_tracking(std::vector<Schema>& s) {
  using TR = pel_track_t;
  s.push_back({PEL_SCHEMA_TRACKS,
               PEL_SCHEMA_TRACKS_VERSION,
               sizeof(pel_tracks_t),
               {HDR(pel_tracks_t), U32(pel_tracks_t, scan)},
               {{"tracks",
                 offsetof(pel_tracks_t, tracks),
                 sizeof(TR),
                 {U64(TR, id), U32(TR, status), ARR(TR, state), ARR(TR, cov), F64(TR, existence),
                  F64(TR, speed_mps), F64(TR, course_rad), I64(TR, first_stamp_ns),
                  I64(TR, last_update_ns), F64(TR, length_m)}}}});
  using OB = pel_obstacle_t;
  s.push_back({PEL_SCHEMA_OBSTACLES,
               PEL_SCHEMA_OBSTACLES_VERSION,
               sizeof(pel_obstacles_t),
               {HDR(pel_obstacles_t)},
               {{"obstacles",
                 offsetof(pel_obstacles_t, obstacles),
                 sizeof(OB),
                 {U64(OB, id), U32(OB, status), U32(OB, source), F64(OB, north_m), F64(OB, east_m),
                  F64(OB, v_north_mps), F64(OB, v_east_mps), F64(OB, speed_mps),
                  F64(OB, course_rad), F64(OB, sigma_speed_mps), F64(OB, sigma_course_rad),
                  ARR(OB, cov), F64(OB, length_m), F64(OB, width_m), F64(OB, age_s),
                  F64(OB, time_lost_s), F64(OB, loss_factor), U32(OB, mmsi)}}}});
}

// Guidance, collision avoidance and actuation.
void add_control(std::vector<Schema>& s) {
  using GR = pel_guidance_reference_t;
  s.push_back({PEL_SCHEMA_GUIDANCE_REFERENCE,
               PEL_SCHEMA_GUIDANCE_REFERENCE_VERSION,
               sizeof(GR),
               {HDR(GR), F64(GR, course_rad), F64(GR, speed_mps), F64(GR, cross_track_m),
                F64(GR, along_track_m), U32(GR, leg), U32(GR, finished)},
               {}});
  using CC = pel_colav_command_t;
  s.push_back(
      {PEL_SCHEMA_COLAV_COMMAND,
       PEL_SCHEMA_COLAV_COMMAND_VERSION,
       sizeof(CC),
       {HDR(CC), U32(CC, mode), U32(CC, active), F64(CC, course_offset_rad), F64(CC, speed_factor),
        F64(CC, course_ref_rad), F64(CC, speed_ref_mps), I32(CC, behaviour)},
       {}});
  using BC = pel_colav_behaviour_cost_t;
  using OD = pel_colav_obstacle_diag_t;
  s.push_back({PEL_SCHEMA_COLAV_DIAGNOSTICS,
               PEL_SCHEMA_COLAV_DIAGNOSTICS_VERSION,
               sizeof(pel_colav_diagnostics_t),
               {HDR(pel_colav_diagnostics_t), I32(pel_colav_diagnostics_t, chosen),
                U32(pel_colav_diagnostics_t, active), F64(pel_colav_diagnostics_t, compute_time_s)},
               {{"behaviours",
                 offsetof(pel_colav_diagnostics_t, behaviours),
                 sizeof(BC),
                 {F64(BC, course_offset_rad), F64(BC, speed_factor), F64(BC, total),
                  F64(BC, collision), F64(BC, colregs), F64(BC, transitional), F64(BC, effort),
                  F64(BC, grounding), U64(BC, worst_obstacle)}},
                {"obstacles",
                 offsetof(pel_colav_diagnostics_t, obstacles),
                 sizeof(OD),
                 {U64(OD, id), U32(OD, situation), U32(OD, branches), F64(OD, range_m),
                  F64(OD, bearing_rad), F64(OD, cpa_m), F64(OD, tcpa_s), F64(OD, cost),
                  F64(OD, loss_factor)}}}});
  using AC = pel_actuator_command_t;
  s.push_back({PEL_SCHEMA_ACTUATOR_COMMAND,
               PEL_SCHEMA_ACTUATOR_COMMAND_VERSION,
               sizeof(AC),
               {HDR(AC), F64(AC, surge_force_n), F64(AC, sway_force_n), F64(AC, yaw_moment_nm),
                F64(AC, rudder_rad)},
               {}});
}

// AIS targets.
void add_ais(std::vector<Schema>& s) {
  using AT = pel_ais_target_t;
  s.push_back(
      {PEL_SCHEMA_AIS_TARGETS,
       PEL_SCHEMA_AIS_TARGETS_VERSION,
       sizeof(pel_ais_targets_t),
       {HDR(pel_ais_targets_t)},
       {{"targets",
         offsetof(pel_ais_targets_t, targets),
         sizeof(AT),
         {U32(AT, mmsi), U32(AT, flags), I64(AT, report_stamp_ns), F64(AT, lat_rad),
          F64(AT, lon_rad), F64(AT, north_m), F64(AT, east_m), F64(AT, sog_mps), F64(AT, cog_rad),
          F64(AT, heading_rad), F64(AT, to_bow_m), F64(AT, to_stern_m), F64(AT, to_port_m),
          F64(AT, to_starboard_m), U32(AT, msg_type), U32(AT, nav_status), CHARS(AT, name)}}}});
}

// In this order: a recording's schema ids follow it.
std::vector<Schema> build() {
  std::vector<Schema> s;
  add_navigation(s);
  add_radar(s);
  add_tracking(s);
  add_control(s);
  add_ais(s);
  return s;
}

constexpr uint64_t kMaxSpanBytes = 512ull << 20;  // a sanity bound, far above a radar revolution

size_t pad8(size_t n) {
  return (n + 7) & ~size_t(7);
}

}  // namespace

const std::vector<Schema>& all_schemas() {
  static const std::vector<Schema> s = build();
  return s;
}

const Schema* find_schema(const std::string& name) {
  for (const auto& s : all_schemas())
    if (s.name == name) return &s;
  return nullptr;
}

std::string validate_message(const Schema& schema, const void* msg) {
  if (!msg) return "null message pointer";
  pel_header_t h;
  std::memcpy(&h, msg, sizeof h);
  // A producer built against an older minor may be smaller, but never smaller
  // than version 1 of the struct, which is what the host knows.
  if (h.struct_size < schema.size || h.struct_size > (1u << 20)) {
    return "struct_size " + std::to_string(h.struct_size) + " does not fit " + schema.name +
           " (expected >= " + std::to_string(schema.size) + ")";
  }
  for (const auto& sp : schema.spans) {
    pel_span_t span;
    std::memcpy(&span, static_cast<const uint8_t*>(msg) + sp.offset, sizeof span);
    if (span.count == 0) continue;
    if (!span.data)
      return std::string("span '") + sp.name + std::string("' has count ") +
             std::to_string(span.count) + " but a null data pointer";
    if (span.stride < sp.item_size)
      return "span '" + std::string(sp.name) + "' stride " + std::to_string(span.stride) +
             " is smaller than the item size " + std::to_string(sp.item_size);
    if (uint64_t(span.count) * span.stride > kMaxSpanBytes)
      return "span '" + std::string(sp.name) + "' is larger than " + std::to_string(kMaxSpanBytes) +
             " bytes";
  }
  return {};
}

void serialise_into(const Schema& schema, const void* msg, MessageBuffer& out) {
  pel_header_t h;
  std::memcpy(&h, msg, sizeof h);
  size_t fixed = pad8(std::max<size_t>(h.struct_size, schema.size));
  size_t total = fixed;
  std::vector<pel_span_t> spans(schema.spans.size());
  for (size_t i = 0; i < schema.spans.size(); ++i) {
    std::memcpy(&spans[i], static_cast<const uint8_t*>(msg) + schema.spans[i].offset,
                sizeof(pel_span_t));
    total += pad8(size_t(spans[i].count) * spans[i].stride);
  }
  out.words_.assign(total / 8, 0);
  out.struct_size = h.struct_size;
  out.size = total;
  auto* base = reinterpret_cast<uint8_t*>(out.words_.data());
  std::memcpy(base, msg, h.struct_size);
  size_t pos = fixed;
  for (size_t i = 0; i < spans.size(); ++i) {
    size_t n = size_t(spans[i].count) * spans[i].stride;
    if (n) std::memcpy(base + pos, spans[i].data, n);
    // The producer's pointer means nothing outside its call: store null.
    std::memset(base + schema.spans[i].offset + offsetof(pel_span_t, data), 0, sizeof(void*));
    pos += pad8(n);
  }
}

bool patch_spans(const Schema& schema, MessageBuffer& buf, std::string* error) {
  auto* base = reinterpret_cast<uint8_t*>(buf.words_.data());
  size_t pos = pad8(buf.struct_size);
  for (const auto& sp : schema.spans) {
    pel_span_t span;
    std::memcpy(&span, base + sp.offset, sizeof span);
    size_t n = size_t(span.count) * span.stride;
    if (span.count && span.stride < sp.item_size) {
      if (error) *error = "bad stride in span " + std::string(sp.name);
      return false;
    }
    if (pos + n > buf.size) {
      if (error) *error = "span '" + std::string(sp.name) + "' runs past the end";
      return false;
    }
    span.data = n ? base + pos : nullptr;
    std::memcpy(base + sp.offset, &span, sizeof span);
    pos += pad8(n);
  }
  return true;
}

bool deserialise(const Schema& schema, const uint8_t* data, size_t size, MessageBuffer& out,
                 std::string* error) {
  if (size < sizeof(pel_header_t)) {
    if (error) *error = "message shorter than its header";
    return false;
  }
  pel_header_t h;
  std::memcpy(&h, data, sizeof h);
  if (h.struct_size < schema.size || h.struct_size > size) {
    if (error)
      *error = "struct_size " + std::to_string(h.struct_size) + " inconsistent with " +
               std::to_string(size) + " bytes";
    return false;
  }
  // Room for the whole struct the host knows even if the bytes end early.
  out.words_.assign(pad8(std::max(size, schema.size)) / 8, 0);
  out.struct_size = h.struct_size;
  out.size = size;
  std::memcpy(out.words_.data(), data, size);
  return patch_spans(schema, out, error);
}

std::string describe_schema(const Schema& schema) {
  std::ostringstream o;
  o << schema.name << "/" << schema.version << " size " << schema.size << "\n";
  auto type_name = [](FieldType t) {
    switch (t) {
      case FieldType::F64:
        return "f64";
      case FieldType::I64:
        return "i64";
      case FieldType::U64:
        return "u64";
      case FieldType::I32:
        return "i32";
      case FieldType::U32:
        return "u32";
      case FieldType::Chars:
        return "char";
      case FieldType::F64Array:
        return "f64[]";
    }
    return "?";
  };
  for (const auto& f : schema.fields)
    o << "  " << f.name << " @" << f.offset << " " << type_name(f.type) << "x" << f.count << "\n";
  for (const auto& sp : schema.spans) {
    o << "  span " << sp.name << " @" << sp.offset << " item " << sp.item_size << "\n";
    for (const auto& f : sp.item_fields)
      o << "    " << f.name << " @" << f.offset << " " << type_name(f.type) << "x" << f.count
        << "\n";
  }
  return o.str();
}

}  // namespace pelorus::host

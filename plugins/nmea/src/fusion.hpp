// Association of AIS targets with radar tracks (framework-independent core of
// org.pelorus.nmea.ais_fusion).
//
// Each AIS report is first predicted from its report time to the tracks' time
// with its SOG/COG (constant velocity), which removes most of the AIS latency
// (reports are 2-10 s apart for moving Class A, up to 30 s for Class B). A
// track and an AIS target are candidates when the position innovation passes a
// chi-square gate on the summed covariances (track P_pos + AIS sigma^2 I) and
// their velocities differ by less than a velocity gate. Pairs are then taken
// greedily by increasing Mahalanobis distance (each track and each target at
// most once; deterministic order on ties). An associated track gets
// length_m = to_bow + to_stern; unassociated fresh AIS targets become tracks of
// their own (id = kAisTrackIdBase + MMSI).
#pragma once

#include <pelorus/abi/msg/ais.h>
#include <pelorus/abi/msg/tracks.h>

#include <cstdint>
#include <map>
#include <vector>

namespace pelorus::nmea_plugin {

constexpr uint64_t kAisTrackIdBase = 0x4149530000000000ull;  // "AIS" << 40, above tracker ids

struct FusionParams {
  double gate_chi2 = 13.8;              // 2 dof, 99.9 %
  double ais_sigma_m = 10.0;            // AIS position standard deviation per axis
  double velocity_gate_mps = 3.0;       // |v_track - v_ais|
  double max_ais_age_s = 60.0;          // older AIS reports are ignored
  double max_prediction_s = 30.0;       // predict at most this far
  bool add_ais_only = true;             // unassociated AIS targets become tracks
  double ais_velocity_sigma_mps = 0.5;  // covariance of AIS-only tracks
};

struct FusionResult {
  std::vector<pel_track_t> tracks;            // radar tracks (+ AIS-only ones)
  std::map<uint64_t, uint32_t> associations;  // track id -> MMSI
};

FusionResult fuse(const std::vector<pel_track_t>& radar, const std::vector<pel_ais_target_t>& ais,
                  int64_t stamp_ns, const FusionParams& p,
                  std::map<uint32_t, int64_t>& first_seen_by_mmsi);

}  // namespace pelorus::nmea_plugin

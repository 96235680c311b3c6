// Signal K delta messages (specification 1.x, schemas/delta.json) to and from the ABI's
// message structs. Kept apart from the nodes and the WebSocket so it can be tested without a
// host or a server.
//
// Frames and units: the ABI side is SI, radians, NED metres around the graph origin; the
// Signal K side is SI and radians too (the specification's units), with positions in WGS-84
// degrees. The NED <-> latitude/longitude conversion is the NMEA edge's (pelorus::nmea::
// LocalFrame), so both edges put a target at the same place. Courses and headings go out in
// [0, 2 pi) (Signal K) and come in wrapped to [-pi, pi) (NavState).
#pragma once

#include <pelorus/abi/msg/ais.h>
#include <pelorus/abi/msg/control.h>
#include <pelorus/abi/msg/nav_state.h>
#include <pelorus/abi/msg/tracks.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "pelorus/nmea/geo.hpp"

namespace pelorus::signalk {

using json = nlohmann::json;

// ISO 8601 UTC with milliseconds ("2026-12-17T17:30:00.123Z") of ns since the Unix epoch.
std::string iso8601(int64_t unix_ns);

struct EncodeOptions {
  nmea::LocalFrame frame;                // graph origin
  std::string source_label = "pelorus";  // update.source.label
  // Timestamps go out only when the graph clock is the wall clock (ns since the epoch); on a
  // simulated clock the server stamps the update on arrival instead of showing 1970.
  bool timestamps = false;
  // Namespace of the track uuids: a 32-bit value mixed into every uuid so that two systems
  // (or two radars) writing to one server do not share target contexts.
  uint32_t uuid_namespace = 0;
};

// Signal K context of a radar track: "vessels.urn:mrn:signalk:uuid:<uuid>", the uuid built
// from the namespace and the track id (the same track id always gives the same context).
std::string track_context(uint64_t track_id, uint32_t uuid_namespace);
// "vessels.urn:mrn:imo:mmsi:<mmsi>", the context signalk-server gives AIS vessels itself.
std::string ais_context(uint32_t mmsi);
// 32-bit FNV-1a, for uuid_namespace from a configured string.
uint32_t fnv1a32(std::string_view s);

// Own ship (context vessels.self): position (if PEL_NAV_VALID_POSITION), COG/SOG (velocity),
// heading, rate of turn. Nullopt if nothing in the message is valid and finite.
std::optional<json> encode_own_ship(const pel_nav_state_t& nav, int64_t stamp_ns,
                                    const EncodeOptions& o);

// A radar track as a vessel. `own` (may be null) gives range, bearing, CPA and TCPA.
// Nullopt for a track with a non-finite state.
std::optional<json> encode_track(const pel_track_t& t, const pel_nav_state_t* own, int64_t stamp_ns,
                                 const EncodeOptions& o);

// An AIS target in its MMSI context (position, COG/SOG, heading where flagged, name).
std::optional<json> encode_ais(const pel_ais_target_t& t, int64_t stamp_ns, const EncodeOptions& o);

// SB-MPC status on vessels.self (pelorus.colav.*).
json encode_colav(const pel_colav_command_t& c, int64_t stamp_ns, const EncodeOptions& o);

// ---- input

// What one incoming message said about the own ship. Values in Signal K units (degrees for
// the position, radians, m/s); absent = not in this message.
struct NavUpdate {
  std::optional<double> lat_deg, lon_deg, cog_rad, sog_mps, heading_rad, rot_radps;
  bool empty() const { return !lat_deg && !cog_rad && !sog_mps && !heading_rad && !rot_radps; }
};

struct Decoded {
  enum class Kind { kDelta, kHello, kOther, kMalformed };
  Kind kind = Kind::kOther;
  std::string error;           // kMalformed: what and where (byte offset)
  std::string self;            // kHello: the server's self context ("vessels.urn:...")
  NavUpdate nav;               // kDelta: own-ship values found
  size_t rejected_values = 0;  // known nav paths with a value of the wrong type / non-finite
};

// Decodes one WebSocket text message. Deltas count as the own ship's if their context is
// absent, "vessels.self" or equal to `self_context` (from the hello); others are kOther.
Decoded decode(std::string_view text, const std::string& self_context);

}  // namespace pelorus::signalk

// Name mapping between the Pelorus host and DDS.
//
// The host names connections with '/'-separated topics such as
// "pelorus/fig4/tracker/tracks" and message schemas such as
// "pelorus.msg.Tracks/1". DDS identifies a data flow by (topic name, type
// name), so both must be mapped to strings the middleware (and ideally ROS 2
// tooling) accepts, and the type name must carry the schema version so that
// two schemas never match on the wire. These functions are pure so that the
// mapping can be tested without a DDS participant.
#pragma once

#include <string>

namespace pelorus::dds {

/// Longest DDS topic name we hand to Fast DDS: RTPS discovery carries topic
/// names in 256-byte strings (including the terminating NUL).
inline constexpr size_t kMaxDdsNameLength = 255;

/// "pelorus/fig4/tracker/tracks" -> "rt/pelorus/fig4/tracker/tracks" (the
/// ROS 2 convention for topics, so ROS 2 tools list it as
/// "/pelorus/fig4/tracker/tracks"). Accepts tokens of [A-Za-z0-9_.-] separated
/// by single '/', no leading/trailing '/'. Returns "" and sets *error otherwise.
std::string dds_topic_name(const std::string& host_topic, std::string* error);

/// True when the host topic is also a valid ROS 2 topic name (only
/// [A-Za-z0-9_] tokens, none starting with a digit, no "__").
bool is_ros2_compatible(const std::string& host_topic);

/// "pelorus.msg.Tracks/1" -> "pelorus::msg::Tracks_1". Accepts
/// [A-Za-z0-9_] segments separated by '.', then optionally '/' and a version of
/// [A-Za-z0-9_]. Returns "" and sets *error otherwise.
std::string dds_type_name(const std::string& host_type, std::string* error);

}  // namespace pelorus::dds

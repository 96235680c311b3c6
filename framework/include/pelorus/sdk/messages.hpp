// SPDX-License-Identifier: Apache-2.0
// Pelorus C++ SDK: compile-time facts about the ABI message structs.
//
// MessageTraits<T> ties each C struct to its schema name and version, so that
// ports can be declared as `input<pel_tracks_t>("tracks")` and published
// messages get a correct header. Span<T> iterates a pel_span_t safely even when
// the producer was built against a newer minor version with larger items.
#pragma once

#include <pelorus/abi/messages.h>

#include <cstdint>
#include <cstring>
#include <iterator>
#include <type_traits>
#include <vector>

namespace pelorus {

template <class T>
struct MessageTraits;

#define PEL_SDK_MSG_TRAITS(T, SCHEMA, VERSION)    \
  template <>                                     \
  struct MessageTraits<T> {                       \
    static constexpr const char* schema = SCHEMA; \
    static constexpr uint32_t version = VERSION;  \
  };

PEL_SDK_MSG_TRAITS(pel_nav_state_t, PEL_SCHEMA_NAV_STATE, PEL_SCHEMA_NAV_STATE_VERSION)
PEL_SDK_MSG_TRAITS(pel_ground_truth_t, PEL_SCHEMA_GROUND_TRUTH, PEL_SCHEMA_GROUND_TRUTH_VERSION)
PEL_SDK_MSG_TRAITS(pel_radar_spokes_t, PEL_SCHEMA_RADAR_SPOKES, PEL_SCHEMA_RADAR_SPOKES_VERSION)
PEL_SDK_MSG_TRAITS(pel_radar_plots_t, PEL_SCHEMA_RADAR_PLOTS, PEL_SCHEMA_RADAR_PLOTS_VERSION)
PEL_SDK_MSG_TRAITS(pel_radar_status_t, PEL_SCHEMA_RADAR_STATUS, PEL_SCHEMA_RADAR_STATUS_VERSION)
PEL_SDK_MSG_TRAITS(pel_tracks_t, PEL_SCHEMA_TRACKS, PEL_SCHEMA_TRACKS_VERSION)
PEL_SDK_MSG_TRAITS(pel_obstacles_t, PEL_SCHEMA_OBSTACLES, PEL_SCHEMA_OBSTACLES_VERSION)
PEL_SDK_MSG_TRAITS(pel_guidance_reference_t, PEL_SCHEMA_GUIDANCE_REFERENCE,
                   PEL_SCHEMA_GUIDANCE_REFERENCE_VERSION)
PEL_SDK_MSG_TRAITS(pel_colav_command_t, PEL_SCHEMA_COLAV_COMMAND, PEL_SCHEMA_COLAV_COMMAND_VERSION)
PEL_SDK_MSG_TRAITS(pel_colav_diagnostics_t, PEL_SCHEMA_COLAV_DIAGNOSTICS,
                   PEL_SCHEMA_COLAV_DIAGNOSTICS_VERSION)
PEL_SDK_MSG_TRAITS(pel_actuator_command_t, PEL_SCHEMA_ACTUATOR_COMMAND,
                   PEL_SCHEMA_ACTUATOR_COMMAND_VERSION)
PEL_SDK_MSG_TRAITS(pel_ais_targets_t, PEL_SCHEMA_AIS_TARGETS, PEL_SCHEMA_AIS_TARGETS_VERSION)

#undef PEL_SDK_MSG_TRAITS

/// A zero-initialised message with struct_size and stamp set.
template <class M>
M make_message(int64_t stamp_ns) {
  static_assert(std::is_trivially_copyable_v<M>, "ABI messages are POD");
  M m;
  std::memset(&m, 0, sizeof(M));
  m.header.struct_size = static_cast<uint32_t>(sizeof(M));
  m.header.stamp_ns = stamp_ns;
  return m;
}

/// Span over items of a vector; valid while the vector is unchanged.
template <class T>
pel_span_t make_span(const std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>, "span items are POD");
  return pel_span_t{v.empty() ? nullptr : v.data(), static_cast<uint32_t>(v.size()),
                    static_cast<uint32_t>(sizeof(T))};
}

/// Read-only view of a pel_span_t as items of type T. A newer producer may use
/// a larger stride; an older one a smaller stride, in which case the missing
/// tail of each item reads as zero (copied out by value).
template <class T>
class Span {
 public:
  explicit Span(const pel_span_t& s) : span_(s) {}
  uint32_t size() const { return span_.data ? span_.count : 0; }
  bool empty() const { return size() == 0; }
  T operator[](uint32_t i) const {
    T out;
    const auto* base = static_cast<const unsigned char*>(span_.data) + size_t(i) * span_.stride;
    if (span_.stride >= sizeof(T)) {
      std::memcpy(&out, base, sizeof(T));
    } else {
      std::memset(&out, 0, sizeof(T));
      std::memcpy(&out, base, span_.stride);
    }
    return out;
  }
  /// Direct pointer access when the layout matches exactly (the common case).
  const T* data_if_exact() const {
    return span_.stride == sizeof(T) ? static_cast<const T*>(span_.data) : nullptr;
  }
  std::vector<T> to_vector() const {
    std::vector<T> v;
    v.reserve(size());
    for (uint32_t i = 0; i < size(); ++i) v.push_back((*this)[i]);
    return v;
  }

  class iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = T;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = T;
    iterator(const Span* s, uint32_t i) : s_(s), i_(i) {}
    T operator*() const { return (*s_)[i_]; }
    iterator& operator++() {
      ++i_;
      return *this;
    }
    bool operator==(const iterator& o) const { return i_ == o.i_; }
    bool operator!=(const iterator& o) const { return i_ != o.i_; }

   private:
    const Span* s_;
    uint32_t i_;
  };
  iterator begin() const { return iterator(this, 0); }
  iterator end() const { return iterator(this, size()); }

 private:
  pel_span_t span_;
};

}  // namespace pelorus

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

/// What the SDK knows of a message struct: its C descriptor (abi/schema.h),
/// and whether the host has it built in. A plugin's own message types get
/// theirs from PEL_MESSAGE (below); a library declares every non-built-in type
/// its ports use to the host, which then records, exports and carries it.
template <class T>
struct MessageTraits;

#define PEL_SDK_MSG_TRAITS(T, DESCRIPTOR)                                       \
  template <>                                                                   \
  struct MessageTraits<T> {                                                     \
    static const pel_schema_descriptor_t* descriptor() { return DESCRIPTOR(); } \
    static constexpr bool builtin = true;                                       \
  };

PEL_SDK_MSG_TRAITS(pel_nav_state_t, pel_schema_nav_state)
PEL_SDK_MSG_TRAITS(pel_ground_truth_t, pel_schema_ground_truth)
PEL_SDK_MSG_TRAITS(pel_radar_spokes_t, pel_schema_radar_spokes)
PEL_SDK_MSG_TRAITS(pel_radar_plots_t, pel_schema_radar_plots)
PEL_SDK_MSG_TRAITS(pel_radar_status_t, pel_schema_radar_status)
PEL_SDK_MSG_TRAITS(pel_tracks_t, pel_schema_tracks)
PEL_SDK_MSG_TRAITS(pel_obstacles_t, pel_schema_obstacles)
PEL_SDK_MSG_TRAITS(pel_guidance_reference_t, pel_schema_guidance_reference)
PEL_SDK_MSG_TRAITS(pel_colav_command_t, pel_schema_colav_command)
PEL_SDK_MSG_TRAITS(pel_colav_diagnostics_t, pel_schema_colav_diagnostics)
PEL_SDK_MSG_TRAITS(pel_actuator_command_t, pel_schema_actuator_command)
PEL_SDK_MSG_TRAITS(pel_ais_targets_t, pel_schema_ais_targets)

#undef PEL_SDK_MSG_TRAITS

}  // namespace pelorus

/// Makes a plugin's own message struct T usable in ports, given the function
/// returning its C descriptor (abi/schema.h). At global scope, in the header
/// that defines T, so that publisher and subscriber share it:
///
///   typedef struct { pel_header_t header; double height_m; } wave_t;
///   static inline const pel_schema_descriptor_t* wave_schema(void) { ... }
///   PEL_MESSAGE(wave_t, wave_schema)
///
/// The library then declares the type to the host (schema factory) by itself.
#define PEL_MESSAGE(T, DESCRIPTOR)                                              \
  template <>                                                                   \
  struct pelorus::MessageTraits<T> {                                            \
    static const pel_schema_descriptor_t* descriptor() { return DESCRIPTOR(); } \
    static constexpr bool builtin = false;                                      \
  };

namespace pelorus {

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

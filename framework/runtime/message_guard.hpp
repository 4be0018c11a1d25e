#pragma once
// The guard in front of every lcm-gen decode in hibre (hibre::rt::decode):
// each message is checked against its type's layout and a size limit before
// lcm-gen's decoder, which sizes vectors from the lengths it reads before it
// checks that the bytes are there, may touch it (see lcmschema/guard.hpp).
// A message the guard refuses is undecodable, like any malformed message:
// the module counts it and carries on, never allocates for it.
#include <cstddef>
#include <cstdint>

#include <hibre/lcmschema/guard.hpp>

namespace hibre::rt {

// Size limits, fingerprint included. No legitimate hibre message comes near
// them; they bound what a well-formed but oversize message can cost.
// Camera frames are 8-bit gray (raw, width * height bytes, or PNG): up to
// 4096 x 4096, the largest image the simulator's intrinsics allow (640 x 480
// today, 300 KB raw).
inline constexpr size_t kMaxImagePixels = size_t{4096} * 4096;
inline constexpr size_t kMaxImageFormat = 64;  // image_t.format: "gray8", "png"
// Requests are small: a service's input (a few numbers, strings, a goal's
// points) and its header.
inline constexpr size_t kMaxRequestSize = size_t{64} << 10;
// Any other type: its largest encoding when its size members are narrow
// (an int16_t count), but at most this.
inline constexpr size_t kDefaultTypeLimit = size_t{1} << 20;
// The most any subscription takes by default (Bus::subscribe): the largest
// type limit, a full-size camera frame.
inline constexpr size_t kMaxMessageSize = kMaxImagePixels + 1024;

// The longest message of `type` hibre accepts.
size_t type_size_limit(const lcmschema::StructType& type);

// The guard of the lcm-gen type whose fingerprint (T::getHash()) is
// `fingerprint`, made on first use from hibre's registry (every
// lcmtypes/*.lcm) with type_size_limit. Aborts, naming type_name, when the
// registry does not know it: every lcm-gen type hibre decodes is generated
// from lcmtypes/, so that is a build defect, not bad input.
const lcmschema::Guard& guard_for(int64_t fingerprint, const char* type_name);

// The guard of an lcm-gen type, looked up once per type and process.
template <class T>
const lcmschema::Guard& guard_of() {
  static const lcmschema::Guard& guard = guard_for(T::getHash(), T::getTypeName());
  return guard;
}

}  // namespace hibre::rt

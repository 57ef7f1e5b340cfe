#pragma once

#include <embree3/rtcore.h>

namespace srps::modeling::detail {

// Embree reports errors through a C callback called from inside its own frames, where nothing
// may be thrown: the callback parks the first error of the calling thread, and the checks below
// raise it as std::runtime_error ("RayCaster: Embree failed to <step> (...)") once control is
// back in the ray caster.

// Raises "RayCaster: Embree failed to <step> (<code's name>): <detail>".
[[noreturn]] void throwEmbreeError(const char* step, RTCError code, const char* detail);

// The callback to install with rtcSetDeviceErrorFunction.
void recordEmbreeError(void* user, RTCError code, const char* message) noexcept;

// After a build step: the parked error, or the device's own error code.
void checkEmbree(RTCDevice device, const char* step);

// After a query: the parked error only (nothing that takes a lock inside Embree).
void checkEmbreeQuery(const char* step);

}  // namespace srps::modeling::detail

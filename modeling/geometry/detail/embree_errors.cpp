#include "modeling/geometry/detail/embree_errors.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace srps::modeling::detail {
namespace {

// Embree reports errors through a C callback called from inside its own API frames (and, during
// a BVH build, possibly from TBB worker tasks), so throwing from the callback would unwind through
// foreign code. Instead the callback parks the first error of the calling thread here and the
// caster re-raises it as std::runtime_error once control is back in its own code. A fixed buffer
// keeps the callback allocation-free and therefore safe to call from anywhere.
struct EmbreeError {
  bool pending = false;
  RTCError code = RTC_ERROR_NONE;
  char message[256] = {};
};
thread_local EmbreeError threadEmbreeError;

const char* embreeErrorName(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_UNKNOWN:
      return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
  }
  return "unrecognised error";
}

}  // namespace

void throwEmbreeError(const char* step, RTCError code, const char* detail) {
  std::string text = "RayCaster: Embree failed to ";
  text += step;
  text += " (";
  text += embreeErrorName(code);
  text += ")";
  if (detail != nullptr && detail[0] != '\0') {
    text += ": ";
    text += detail;
  }
  throw std::runtime_error(text);
}

void recordEmbreeError(void* /*user*/, RTCError code, const char* message) noexcept {
  EmbreeError& error = threadEmbreeError;
  if (error.pending) return;  // later errors are usually fallout of the first
  error.pending = true;
  error.code = code;
  std::snprintf(error.message, sizeof(error.message), "%s", message != nullptr ? message : "");
}

// Used while building, where the extra device query is affordable.
void checkEmbree(RTCDevice device, const char* step) {
  const RTCError deviceCode = rtcGetDeviceError(device);  // also clears Embree's per-thread code
  EmbreeError& parked = threadEmbreeError;
  if (!parked.pending && deviceCode == RTC_ERROR_NONE) return;
  const RTCError code = parked.pending ? parked.code : deviceCode;
  const std::string detail = parked.pending ? parked.message : "";
  parked = EmbreeError{};
  throwEmbreeError(step, code, detail.c_str());
}

// Used after queries: only the thread-local flag, nothing that takes a lock inside Embree.
void checkEmbreeQuery(const char* step) {
  EmbreeError& parked = threadEmbreeError;
  if (!parked.pending) return;
  const RTCError code = parked.code;
  const std::string detail = parked.message;
  parked = EmbreeError{};
  throwEmbreeError(step, code, detail.c_str());
}

}  // namespace srps::modeling::detail

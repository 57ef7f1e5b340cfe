#include "control/motion_result.hpp"

namespace srps::control {

std::string_view statusName(MotionStatus status) {
  switch (status) {
    case MotionStatus::completed:
      return "completed";
    case MotionStatus::collision:
      return "collision";
    case MotionStatus::disallowed_contact:
      return "disallowed_contact";
    case MotionStatus::unreachable:
      return "unreachable";
    case MotionStatus::singularity:
      return "singularity";
    case MotionStatus::invalid_request:
      return "invalid_request";
  }
  return "unknown";
}

}  // namespace srps::control

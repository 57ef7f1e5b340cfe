#include "control/motion_certificate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace srps::control {

struct MotionCertifier::Sample {
  modeling::PumaJoints q;
  modeling::ClearanceReport report;
  double tilt_margin = std::numeric_limits<double>::infinity();  // rad left before the limit
};

const char* describe(CertificateStatus status) {
  switch (status) {
    case CertificateStatus::free:
      return "proven free";
    case CertificateStatus::collides:
      return "collides";
    case CertificateStatus::too_close:
      return "comes nearer than the clearance margin";
    case CertificateStatus::tilts:
      return "tilts the carried object past its orientation limit";
  }
  return "unknown";
}

MotionCertifier::MotionCertifier(const modeling::RobotClearance& clearance,
                                 MotionCertificateOptions options)
    : clearance_(clearance), options_(std::move(options)) {}

double tiltFromUp(const TiltLimit& limit, const Eigen::Matrix3d& world_R_palm) {
  return std::acos(
      std::clamp((world_R_palm * limit.palm_axis).normalized().dot(limit.up), -1.0, 1.0));
}

double MotionCertifier::tilt(const modeling::PumaJoints& q) const {
  return options_.tilt ? tiltFromUp(*options_.tilt, clearance_.robot().world_T_palm(q).linear())
                       : 0.0;
}

MotionCertifier::Sample MotionCertifier::evaluate(const modeling::PumaJoints& q,
                                                  MotionCertificate& certificate) const {
  Sample s;
  s.q = q;
  clearance_.clearance(q, s.report);
  ++certificate.evaluations;
  for (double d : s.report.part)
    certificate.least_clearance = std::min(certificate.least_clearance, d);
  for (double d : s.report.self_pair)
    certificate.least_clearance = std::min(certificate.least_clearance, d);
  if (options_.tilt) s.tilt_margin = options_.tilt->max_angle - tilt(q);
  return s;
}

std::optional<CertificateStatus> MotionCertifier::failure(const Sample& s,
                                                          MotionCertificate& certificate) const {
  const double margin = options_.min_clearance;
  for (std::size_t p = 0; p < s.report.part.size(); ++p)
    if (s.report.part[p] < margin) {
      certificate.what =
          clearance_.partName(p) + " and " + clearance_.world().name(s.report.nearest_body[p]);
      return s.report.part[p] <= 0.0 ? CertificateStatus::collides : CertificateStatus::too_close;
    }
  for (std::size_t k = 0; k < s.report.self_pair.size(); ++k)
    if (s.report.self_pair[k] < margin) {
      const auto [a, b] = clearance_.selfPair(k);
      certificate.what = clearance_.partName(a) + " and " + clearance_.partName(b);
      return s.report.self_pair[k] <= 0.0 ? CertificateStatus::collides
                                          : CertificateStatus::too_close;
    }
  if (s.tilt_margin < 0.0) {
    certificate.what = "the carried object's axis";
    return CertificateStatus::tilts;
  }
  return std::nullopt;
}

bool MotionCertifier::segment(const Sample& a, const Sample& b, int depth,
                              MotionCertificate& certificate) const {
  std::vector<double> moved;
  clearance_.displacements(a.q, b.q, moved);
  const double margin = 2.0 * options_.min_clearance;
  bool proven = true;
  for (std::size_t p = 0; p < moved.size() && proven; ++p)
    proven = a.report.part[p] + b.report.part[p] - moved[p] >= margin;
  if (proven && !a.report.self_pair.empty()) {
    std::vector<double> relative;
    clearance_.selfPairDisplacements(a.q, b.q, relative);
    for (std::size_t k = 0; k < relative.size() && proven; ++k)
      proven = a.report.self_pair[k] + b.report.self_pair[k] - relative[k] >= margin;
  }
  if (proven && options_.tilt)
    proven = a.tilt_margin + b.tilt_margin - (b.q - a.q).cwiseAbs().sum() >= 0.0;
  if (proven) return true;
  const Sample middle = evaluate(0.5 * (a.q + b.q), certificate);
  if (const auto failed = failure(middle, certificate)) {
    certificate.status = *failed;
    certificate.at = middle.q;
    return false;
  }
  if (depth >= options_.max_depth) {
    certificate.status = CertificateStatus::too_close;
    certificate.at = middle.q;
    certificate.what = "a clearance within a hair of the margin";
    return false;
  }
  return segment(a, middle, depth + 1, certificate) && segment(middle, b, depth + 1, certificate);
}

MotionCertificate MotionCertifier::certify(
    const std::vector<modeling::PumaJoints>& waypoints) const {
  MotionCertificate certificate;
  certificate.least_clearance = std::numeric_limits<double>::infinity();
  if (waypoints.empty()) return certificate;
  Sample previous = evaluate(waypoints.front(), certificate);
  if (const auto failed = failure(previous, certificate)) {
    certificate.status = *failed;
    certificate.at = previous.q;
    return certificate;
  }
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    Sample next = evaluate(waypoints[i], certificate);
    certificate.segment = i - 1;
    if (const auto failed = failure(next, certificate)) {
      certificate.status = *failed;
      certificate.at = next.q;
      return certificate;
    }
    if (!segment(previous, next, 0, certificate)) return certificate;
    previous = std::move(next);
  }
  return certificate;
}

MotionCertificate MotionCertifier::certify(const modeling::PumaJoints& from,
                                           const modeling::PumaJoints& to) const {
  return certify(std::vector<modeling::PumaJoints>{from, to});
}

}  // namespace srps::control

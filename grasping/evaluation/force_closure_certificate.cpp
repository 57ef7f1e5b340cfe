#include "grasping/evaluation/force_closure_certificate.hpp"

#include "grasping/evaluation/detail/friction_cone.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace srps::grasping {
namespace {

// Below this the contacts count as lying on one line: G Gᵀ's smallest eigenvalue relative to its
// largest, with lever arms in units of the grasp's size.
constexpr double kMinConditioning = 1e-10;
// A force this close to a pyramid face (relative to the forces' size) is round-off away from
// leaving it; the evaluator's own strictness is of the same order.
constexpr double kMinMargin = 1e-9;
// Alternating projections tried before giving up, and the cones they project into, as a fraction
// of the inscribed pyramid's inner slope μ cos(π/m): inside them a force is clear of the faces.
constexpr int kProjectionRounds = 30;
constexpr double kConeShrink = 0.97;

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// The unit inward normals of the faces of a contact's m-sided inscribed pyramid (edges at
// θj = 2πj/m about the evaluator's tangent basis, as FrictionCone::inscribedForces). Face j spans
// edges j and j + 1; its normal, μ cos(π/m) n − (cos θ t1 + sin θ t2) at the middle azimuth
// θ = 2π(j + ½)/m, is orthogonal to both. `middles` holds those (cos θ, sin θ). Empty when the
// pyramid has no interior (μ = 0).
std::vector<Eigen::Vector3d> pyramidFaces(const Contact& contact, int m,
                                          const std::vector<Eigen::Vector2d>& middles) {
  const double inradius = contact.mu * std::cos(std::numbers::pi / m);
  if (!(inradius > 0.0)) return {};
  const TangentBasis basis = tangentBasis(contact.normal);
  const double scale = 1.0 / std::sqrt(1.0 + inradius * inradius);
  std::vector<Eigen::Vector3d> faces;
  faces.reserve(middles.size());
  for (const Eigen::Vector2d& middle : middles)
    faces.push_back(scale *
                    (inradius * contact.normal - middle.x() * basis.t1 - middle.y() * basis.t2));
  return faces;
}

// The (cos θ, sin θ) of the face middles θ = 2π(j + ½)/m of an m-sided pyramid, kept per thread
// for the last m asked (the planner asks for one m): their sines and cosines were a twentieth
// of the certificate's time.
const std::vector<Eigen::Vector2d>& faceMiddles(int m) {
  thread_local int cached_m = 0;
  thread_local std::vector<Eigen::Vector2d> middles;
  if (cached_m != m) {
    middles.clear();
    for (int j = 0; j < m; ++j) {
      const double theta = 2.0 * std::numbers::pi * (j + 0.5) / m;
      middles.emplace_back(std::cos(theta), std::sin(theta));
    }
    cached_m = m;
  }
  return middles;
}

// The distance of `force` inside a pyramid given by its faces: the least over them, negative
// outside.
double insideDistance(const std::vector<Eigen::Vector3d>& faces, const Eigen::Vector3d& force) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& face : faces) nearest = std::min(nearest, face.dot(force));
  return nearest;
}

// The nearest force of the circular cone about `axis` with tan(half-angle) = `slope`.
Eigen::Vector3d intoCone(const Eigen::Vector3d& force, const Eigen::Vector3d& axis, double slope) {
  const double along = force.dot(axis);
  const Eigen::Vector3d across = force - along * axis;
  const double sideways = across.norm();
  if (sideways <= slope * along) return force;
  if (slope * sideways <= -along) return Eigen::Vector3d::Zero();  // in the polar cone
  const double height = (along + slope * sideways) / (1.0 + slope * slope);
  return height * (axis + (slope / sideways) * across);
}

// Whether the six eigenvalues of G Gᵀ, M's three and `contacts_count`, meet kMinConditioning.
// M is positive semi-definite, so its least eigenvalue is at least det M / (trace M)² and its
// largest at most trace M: where those bounds pass the test the eigenvalues are not needed, and
// elsewhere they decide, so the answer is the eigenvalues' own. The bounds' rounding, about 1e-15
// of the trace, is far inside the factor 2 they are held to.
bool wellConditioned(const Eigen::Matrix3d& levers, double contacts_count) {
  const double trace = levers.trace();
  const double largest_bound = std::max(trace, contacts_count);
  if (trace > 0.0 && contacts_count > kMinConditioning * largest_bound &&
      levers.determinant() / (trace * trace) > 2.0 * kMinConditioning * largest_bound)
    return true;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(levers, Eigen::EigenvaluesOnly);
  return std::min(eigen.eigenvalues()[0], contacts_count) >
         kMinConditioning * std::max(eigen.eigenvalues()[2], contacts_count);
}

bool usable(const Contact& contact) {
  return contact.position.allFinite() && contact.normal.allFinite() &&
         std::abs(contact.normal.norm() - 1.0) <= 1e-9 && std::isfinite(contact.mu) &&
         contact.mu > 0.0;
}

// The certificate with the equilibrium's rows and the forces in matrices of at most `MaxForces`
// columns (Eigen::Dynamic: any): a star's three contacts then need no heap for them.
template <int MaxForces>
std::optional<ForceClosureCertificate> certify(const std::vector<Contact>& contacts,
                                               const std::vector<Eigen::Vector3d>& trial_forces,
                                               int m) {
  using Rows = Eigen::Matrix<double, 7, Eigen::Dynamic, Eigen::ColMajor, 7, MaxForces>;
  using Forces = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, MaxForces, 1>;
  const std::size_t k = contacts.size();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < k; ++i) {
    if (!usable(contacts[i]) || !trial_forces[i].allFinite()) return std::nullopt;
    origin += contacts[i].position;
  }
  origin /= static_cast<double>(k);
  double size = 0.0;
  for (const Contact& c : contacts) size = std::max(size, (c.position - origin).norm());
  if (!(size > 0.0)) return std::nullopt;

  // A f = b: G f = 0, each contact's force to the net force and the net torque about the
  // centroid (lever arms in units of the grasp's size, so that both weigh alike), and Σ n_i·f_i =
  // 1, which keeps the forces from shrinking to nothing.
  const auto n = static_cast<Eigen::Index>(3 * k);
  Rows a = Rows::Zero(7, n);
  Forces f(n);
  for (std::size_t i = 0; i < k; ++i) {
    const auto col = static_cast<Eigen::Index>(3 * i);
    a.template block<3, 3>(0, col).setIdentity();
    a.template block<3, 3>(3, col) = skew((contacts[i].position - origin) / size);
    a.template block<1, 3>(6, col) = contacts[i].normal.transpose();
    f.template segment<3>(col) = trial_forces[i];
  }
  // On one line: G Gᵀ's conditioning. With the lever arms r_i taken from the centroid (Σ r_i = 0)
  // it is block diagonal, k I beside M = Σ [r_i]× [r_i]×ᵀ = Σ (|r_i|² I − r_i r_iᵀ), so M's three
  // eigenvalues and k are its six.
  Eigen::Matrix3d levers = Eigen::Matrix3d::Zero();
  for (const Contact& c : contacts) {
    const Eigen::Vector3d r = (c.position - origin) / size;
    levers += r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose();
  }
  const double contacts_count = static_cast<double>(k);
  if (!wellConditioned(levers, contacts_count)) return std::nullopt;
  // A Aᵀ, coefficient by coefficient (a few dozen columns: no blocked product).
  const Eigen::Matrix<double, 7, 7> full_gram = a.lazyProduct(a.transpose());
  const Eigen::LDLT<Eigen::Matrix<double, 7, 7>> solver(full_gram);
  // With the normals' row in G's row space every equilibrium has Σ n_i·f_i = 0: none pushes into
  // the object at every contact, so there is nothing to prove.
  if (solver.info() != Eigen::Success ||
      !(solver.vectorD().cwiseAbs().minCoeff() > kMinConditioning * full_gram.trace()))
    return std::nullopt;
  Eigen::Matrix<double, 7, 1> b = Eigen::Matrix<double, 7, 1>::Zero();
  b[6] = 1.0;
  const auto toEquilibrium = [&](Forces& x) { x -= a.transpose() * solver.solve(a * x - b); };

  // Every round tests the forces against the same pyramids.
  const std::vector<Eigen::Vector2d>& middles = faceMiddles(m);
  std::vector<std::vector<Eigen::Vector3d>> pyramids;
  for (const Contact& c : contacts) {
    pyramids.push_back(pyramidFaces(c, m, middles));
    if (pyramids.back().empty()) return std::nullopt;  // no force is strictly inside
  }

  // The trial's nearest equilibrium, then alternating projections between the equilibria and
  // cones a little narrower than the pyramids: they meet whenever such forces exist, and the
  // first equilibrium found inside the pyramids is the proof.
  ForceClosureCertificate certificate;
  const auto proves = [&](const Forces& x) {
    double total = 0.0;
    for (std::size_t i = 0; i < k; ++i)
      total += x.template segment<3>(static_cast<Eigen::Index>(3 * i)).norm();
    if (!(total > 0.0) || !std::isfinite(total)) return false;
    certificate.margin = std::numeric_limits<double>::infinity();
    certificate.forces.clear();
    for (std::size_t i = 0; i < k; ++i) {
      const Eigen::Vector3d force = x.template segment<3>(static_cast<Eigen::Index>(3 * i)) / total;
      certificate.margin = std::min(certificate.margin, insideDistance(pyramids[i], force));
      certificate.forces.push_back(force);
    }
    return certificate.margin > kMinMargin;
  };
  // Cones are scale-free: the trial scaled to the normalisation first, so that only its
  // imbalance is projected away.
  const double pushing = (a.row(6) * f).value();
  if (pushing > 0.0) f /= pushing;
  toEquilibrium(f);
  for (int round = 0; round <= kProjectionRounds; ++round) {
    if (proves(f)) return certificate;
    if (round == kProjectionRounds) break;
    for (std::size_t i = 0; i < k; ++i) {
      const auto col = static_cast<Eigen::Index>(3 * i);
      const double tan_half_angle = kConeShrink * contacts[i].mu * std::cos(std::numbers::pi / m);
      f.template segment<3>(col) =
          intoCone(f.template segment<3>(col), contacts[i].normal, tan_half_angle);
    }
    toEquilibrium(f);
  }
  return std::nullopt;
}

}  // namespace

std::optional<ForceClosureCertificate> certifyForceClosure(
    const std::vector<Contact>& contacts, const std::vector<Eigen::Vector3d>& trial_forces, int m) {
  if (contacts.size() < 3 || trial_forces.size() != contacts.size() || m < 3) return std::nullopt;
  if (contacts.size() <= 4) return certify<12>(contacts, trial_forces, m);
  return certify<Eigen::Dynamic>(contacts, trial_forces, m);
}

std::optional<ForceClosureCertificate> certifyStarForceClosure(const std::vector<Contact>& contacts,
                                                               const Eigen::Vector3d& star_centre,
                                                               int m) {
  std::vector<Eigen::Vector3d> pushes;
  for (const Contact& c : contacts) {
    const Eigen::Vector3d to_centre = star_centre - c.position;
    if (!(to_centre.norm() > 0.0)) return std::nullopt;
    pushes.push_back(to_centre.normalized());
  }
  // Lami's theorem for three: each push in proportion to the sine of the angle between the
  // other two. More contacts (a fingertip in a corner) start from equal pushes.
  if (pushes.size() == 3) {
    const Eigen::Vector3d s(pushes[1].cross(pushes[2]).norm(), pushes[2].cross(pushes[0]).norm(),
                            pushes[0].cross(pushes[1]).norm());
    for (int i = 0; i < 3; ++i) pushes[static_cast<std::size_t>(i)] *= s[i];
  }
  return certifyForceClosure(contacts, pushes, m);
}

}  // namespace srps::grasping

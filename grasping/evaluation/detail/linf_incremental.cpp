#include "grasping/evaluation/detail/linf_incremental.hpp"

#include "grasping/evaluation/grasp_quality.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <array>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <memory>
#include <set>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace srps::grasping {

namespace {

using WrenchMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// One element of the Minkowski sum of eq. (8): contact i contributes its primitive wrench
// choice[i] − 1, or nothing when choice[i] is 0.
struct SupportSum {
  std::vector<int> choice;
  Wrench point = Wrench::Zero();
};

// The support function of a Minkowski sum is the sum of the summands' support functions, so the
// sum of eq. (8) farthest along u is found contact by contact in k·m dot products, without
// enumerating the (m+1)^k sums.
class MinkowskiSupport {
 public:
  explicit MinkowskiSupport(const std::vector<std::vector<Wrench>>& primitive) {
    wrenches_.reserve(primitive.size());
    for (const auto& own : primitive) {
      WrenchMatrix w(6, static_cast<Eigen::Index>(own.size()));
      for (std::size_t j = 0; j < own.size(); ++j) w.col(static_cast<Eigen::Index>(j)) = own[j];
      wrenches_.push_back(std::move(w));
    }
  }

  std::size_t contacts() const { return wrenches_.size(); }

  SupportSum farthestAlong(const Wrench& u) const {
    SupportSum sum;
    sum.choice.assign(wrenches_.size(), 0);
    for (std::size_t i = 0; i < wrenches_.size(); ++i) {
      const Eigen::RowVectorXd along = u.transpose() * wrenches_[i];
      double best = 0.0;  // "no force" wins ties: a contact that does not move the sum stays out
      for (Eigen::Index j = 0; j < along.size(); ++j)
        if (along[j] > best) best = along[j], sum.choice[i] = static_cast<int>(j) + 1;
      if (sum.choice[i] > 0) sum.point += wrenches_[i].col(sum.choice[i] - 1);
    }
    return sum;
  }

  // The face of the Minkowski sum supported by u is the sum of the contacts' faces, and contact i
  // appears with a non-zero wrench in some vertex of it exactly when one of its primitive
  // wrenches reaches the support value of {0} ∪ W_i, which is at least 0.
  std::vector<int> contactsOnFace(const Wrench& u, double tolerance) const {
    std::vector<int> on;
    for (std::size_t i = 0; i < wrenches_.size(); ++i)
      if (wrenches_[i].cols() > 0 && (u.transpose() * wrenches_[i]).maxCoeff() >= -tolerance)
        on.push_back(static_cast<int>(i));
    return on;
  }

  // Σ w wᵀ over all primitive wrenches: its eigenvectors are their principal axes, and its rank
  // is the dimension they span.
  Eigen::Matrix<double, 6, 6> gram() const {
    Eigen::Matrix<double, 6, 6> g = Eigen::Matrix<double, 6, 6>::Zero();
    for (const auto& w : wrenches_) g.noalias() += w * w.transpose();
    return g;
  }

  std::vector<SupportSum> singlePrimitives() const {
    std::vector<SupportSum> singles;
    for (std::size_t i = 0; i < wrenches_.size(); ++i)
      for (Eigen::Index j = 0; j < wrenches_[i].cols(); ++j) {
        SupportSum sum;
        sum.choice.assign(wrenches_.size(), 0);
        sum.choice[i] = static_cast<int>(j) + 1;
        sum.point = wrenches_[i].col(j);
        singles.push_back(std::move(sum));
      }
    return singles;
  }

 private:
  std::vector<WrenchMatrix> wrenches_;
};

// Qhull writes its diagnostics to a FILE; each evaluation keeps its own in memory, so nothing
// reaches stdout or stderr and no state is shared between threads.
class ErrorStream {
 public:
  ErrorStream() : file_(open_memstream(&buffer_, &size_)) {}
  ~ErrorStream() {
    if (file_) std::fclose(file_);
    std::free(buffer_);
  }
  ErrorStream(const ErrorStream&) = delete;
  ErrorStream& operator=(const ErrorStream&) = delete;
  FILE* file() const { return file_; }

 private:
  char* buffer_ = nullptr;
  std::size_t size_ = 0;
  FILE* file_ = nullptr;
};

// Outside qh_new_qhull, Qhull reports an error by longjmp to qh->errexit, or exits the process
// when no jump target is armed. This frame arms it and owns no C++ object, so the jump skips no
// destructor; after an error the hull is only freed.
int addPointOrError(qhT* qh, coordT* point, facetT* start) {
  const int code = setjmp(qh->errexit);
  if (code == 0) {
    qh->NOerrexit = False;
    qh_addpoint(qh, point, start, True);
  }
  qh->NOerrexit = True;
  return code;
}

// A 6-D hull grown one point at a time by qh_addpoint on a private Qhull instance. It keeps
// convexHull6's options — the default merging of facets coplanar within round-off — so that its
// facets and their hyperplanes are those the one-call hull would have for the same points.
class GrowingHull {
 public:
  GrowingHull() : qh_(std::make_unique<qhT>()) { qh_zero(qh_.get(), errors_.file()); }
  ~GrowingHull() {
    if (!started_) return;
    qh_freeqhull(qh_.get(), !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh_.get(), &curlong, &totlong);
  }
  GrowingHull(const GrowingHull&) = delete;
  GrowingHull& operator=(const GrowingHull&) = delete;

  // Returns Qhull's exit code (qh_ERRsingular when the points span less than R⁶).
  int build(const std::vector<SupportSum>& start) {
    if (!errors_.file()) return qh_ERRmem;
    if (start.size() < 7) return qh_ERRsingular;
    coordinates_.resize(start.size() * 6);
    for (std::size_t i = 0; i < start.size(); ++i)
      for (int k = 0; k < 6; ++k)
        coordinates_[i * 6 + static_cast<std::size_t>(k)] = start[i].point[k];
    char options[] = "qhull Pp";
    started_ = true;
    return qh_new_qhull(qh_.get(), 6, static_cast<int>(start.size()), coordinates_.data(), False,
                        options, nullptr, errors_.file());
  }

  // The facet whose hyperplane is nearest the origin. Qhull's facets satisfy normal·x + offset ≤ 0
  // inside, so the origin's distance to facet f is −f.offset and the nearest has the largest
  // offset.
  const facetT* weakestFacet() const {
    const qhT* qh = qh_.get();
    const facetT* weakest = nullptr;
    for (const facetT* facet = qh->facet_list; facet && facet->next; facet = facet->next)
      if (!facet->visible && facet->normal && (!weakest || facet->offset > weakest->offset))
        weakest = facet;
    return weakest;
  }

  // qh_addpoint with a distance check starts from `beneath` (a facet the point is beyond) to find
  // the facet it is farthest beyond; a point within round-off of the hull is kept as coplanar.
  bool add(const Wrench& point, const facetT* beneath) {
    auto& stored = added_.emplace_back();
    for (int k = 0; k < 6; ++k) stored[static_cast<std::size_t>(k)] = point[k];
    return addPointOrError(qh_.get(), stored.data(), const_cast<facetT*>(beneath)) == qh_ERRnone;
  }

  // Qhull's threshold for a point to count as outside a facet: below it, a point is coplanar and
  // the one-call hull would not have moved its facet for it either.
  double outsideTolerance() const { return qh_->MINoutside; }

 private:
  ErrorStream errors_;  // declared first: Qhull may write to it until the destructor's last call
  std::unique_ptr<qhT> qh_;
  bool started_ = false;
  std::vector<coordT> coordinates_;          // the starting points, referenced by Qhull
  std::deque<std::array<coordT, 6>> added_;  // referenced by Qhull too: a deque never moves them
};

// Sums already handed to the hull, by choice, so that none is added twice.
class SumSet {
 public:
  bool insert(const SupportSum& sum) {
    if (!known_.insert(sum.choice).second) return false;
    points_.push_back(sum);
    return true;
  }
  const std::vector<SupportSum>& sums() const { return points_; }
  std::size_t size() const { return points_.size(); }

 private:
  std::set<std::vector<int>> known_;
  std::vector<SupportSum> points_;
};

// The sums must span R⁶ for a hull to exist; since every {0} ∪ W_i holds the origin, they span
// what the primitive wrenches together span. Eigenvalues of the Gram matrix are squared singular
// values: 1e-14 keeps the test (singular values 1e-7 apart) well above its round-off, and a
// nearly flat set refused here is still evaluated by the one-call hull.
bool spansWrenchSpace(const Eigen::Matrix<double, 6, 6>& gram) {
  if (!gram.allFinite()) return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(gram,
                                                                         Eigen::EigenvaluesOnly);
  const auto& lambda = eigen.eigenvalues();  // ascending
  return eigen.info() == Eigen::Success && lambda[5] > 0.0 && lambda[0] > 1e-14 * lambda[5];
}

constexpr std::size_t kMaxAdded = 20'000;  // far above any measured need; bounds a runaway loop
constexpr double kCoplanarSlack = 100.0;   // in units of Qhull's outside tolerance (~1e-13)

}  // namespace

std::optional<EpsilonResult> linfIncrementalEpsilon(
    const std::vector<std::vector<Wrench>>& primitive, LinfIncrementalStats* stats) {
  if (primitive.size() < 2) return std::nullopt;
  const MinkowskiSupport support(primitive);
  const Eigen::Matrix<double, 6, 6> gram = support.gram();
  if (!spansWrenchSpace(gram)) return std::nullopt;

  // Start from the origin (every contact idle, always a sum) and the sums farthest along ±e_k:
  // a hull inside the true one that already reaches out in every coordinate direction.
  SumSet sums;
  sums.insert(SupportSum{std::vector<int>(support.contacts(), 0), Wrench::Zero()});
  for (int k = 0; k < 6; ++k)
    for (const double sign : {1.0, -1.0})
      sums.insert(support.farthestAlong(sign * Wrench::Unit(k)));
  auto hull = std::make_unique<GrowingHull>();
  int code = hull->build(sums.sums());
  if (code == qh_ERRsingular) {
    // A symmetric grasp can make those few sums flat although all of them are not: add every
    // single primitive wrench and the sums farthest along the wrenches' principal axes.
    for (const SupportSum& single : support.singlePrimitives()) sums.insert(single);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> axes(gram);
    for (int k = 0; k < 6; ++k)
      for (const double sign : {1.0, -1.0})
        sums.insert(support.farthestAlong(sign * Wrench(axes.eigenvectors().col(k))));
    hull = std::make_unique<GrowingHull>();
    code = hull->build(sums.sums());
  }
  if (code != qh_ERRnone) return std::nullopt;
  const std::size_t started = sums.size();

  // §5's incremental idea applied to the sums: grow the hull only where its weakest facet is.
  // While the sum farthest along that facet's outward normal lies beyond it, that sum is added.
  // When none does, the facet's hyperplane supports the whole Minkowski sum, so
  //   ε(current) ≤ ε(true) ≤ distance of that hyperplane = ε(current)
  // (the current hull lies inside the true one): the current ε is the exact one. Since the
  // origin is itself a sum, the same holds when it lies on the boundary (no force closure).
  const double tolerance = hull->outsideTolerance();
  const facetT* weakest = nullptr;
  for (;;) {
    weakest = hull->weakestFacet();
    if (!weakest) return std::nullopt;
    Wrench u;
    for (int k = 0; k < 6; ++k) u[k] = weakest->normal[k];
    const SupportSum farthest = support.farthestAlong(u);
    const double beyond = u.dot(farthest.point) + weakest->offset;
    if (beyond <= tolerance) break;
    if (!sums.insert(farthest)) {
      // Already given to Qhull yet beyond the facet: Qhull kept it as coplanar (or merged it
      // away as a pinched vertex), which is round-off. Anything larger is not to be trusted.
      if (beyond > kCoplanarSlack * tolerance) return std::nullopt;
      break;
    }
    if (sums.size() - started > kMaxAdded || !hull->add(farthest.point, weakest))
      return std::nullopt;
  }

  Wrench u;
  for (int k = 0; k < 6; ++k) u[k] = weakest->normal[k];
  const double nearest = -weakest->offset;
  if (!std::isfinite(nearest) || !u.allFinite()) return std::nullopt;
  EpsilonResult result;
  result.force_closure = nearest > kStrictlyInside;
  result.epsilon = result.force_closure ? nearest : 0.0;
  result.weakest_contacts = support.contactsOnFace(u, tolerance);
  if (stats) {
    stats->sums = sums.size();
    stats->added = sums.size() - started;
  }
  return result;
}

std::optional<EpsilonResult> linfIncrementalEpsilon(
    const std::vector<std::vector<Wrench>>& primitive) {
  return linfIncrementalEpsilon(primitive, nullptr);
}

}  // namespace srps::grasping

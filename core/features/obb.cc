#include "core/features/obb.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace floorwatch {
namespace {

template <typename Get>
OrientedBox ObbImpl(size_t n, Get get, const Eigen::Vector3d& up_in) {
  OrientedBox box;
  if (n == 0) return box;
  const Eigen::Vector3d up = up_in.normalized();
  // Any horizontal basis (e1, e2) first.
  Eigen::Vector3d e1 = std::abs(up.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  e1 = (e1 - up * up.dot(e1)).normalized();
  Eigen::Vector3d e2 = up.cross(e1);
  // 2-D PCA of the projections.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = get(i);
    mean += Eigen::Vector2d(p.dot(e1), p.dot(e2));
  }
  mean /= static_cast<double>(n);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p = get(i);
    const Eigen::Vector2d q = Eigen::Vector2d(p.dot(e1), p.dot(e2)) - mean;
    cov += q * q.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  Eigen::Vector2d major = es.eigenvectors().col(1);
  if (!major.allFinite() || major.norm() < 0.5) major = Eigen::Vector2d::UnitX();
  major.normalize();
  // Canonical sign so the box is deterministic.
  if (major.x() < 0 || (major.x() == 0 && major.y() < 0)) major = -major;
  Eigen::Vector3d a0 = (major.x() * e1 + major.y() * e2).normalized();
  Eigen::Vector3d a1 = up.cross(a0);
  Eigen::Matrix3d axes;
  axes.col(0) = a0;
  axes.col(1) = a1;
  axes.col(2) = up;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d c = axes.transpose() * get(i);
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  Eigen::Vector3d ext = hi - lo;
  // Width is the longer horizontal side.
  if (ext.y() > ext.x()) {
    axes.col(0) = a1;
    axes.col(1) = -a0;  // keeps the frame right-handed
    std::swap(ext.x(), ext.y());
    const double l0 = lo.x(), h0 = hi.x();
    lo.x() = lo.y();
    hi.x() = hi.y();
    lo.y() = -h0;
    hi.y() = -l0;
  }
  box.axes = axes;
  box.extents = ext;
  box.center = axes * (0.5 * (lo + hi));
  return box;
}

}  // namespace

OrientedBox GravityAlignedObb(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& up) {
  return ObbImpl(points.size(), [&](size_t i) { return Eigen::Vector3d(points[i].cast<double>()); }, up);
}

OrientedBox GravityAlignedObb(const std::vector<Eigen::Vector3f>& points,
                              const std::vector<int>& indices, const Eigen::Vector3d& up) {
  return ObbImpl(indices.size(),
                 [&](size_t i) { return Eigen::Vector3d(points[indices[i]].cast<double>()); }, up);
}

bool ObbContains(const OrientedBox& box, const Eigen::Vector3d& p, double margin) {
  const Eigen::Vector3d local = box.axes.transpose() * (p - box.center);
  return (local.cwiseAbs().array() <= (0.5 * box.extents.array() + margin)).all();
}

Eigenvalues ScatterEigenvalues(const std::vector<Eigen::Vector3f>& points,
                               const std::vector<int>& indices) {
  Eigenvalues out;
  if (indices.size() < 3) return out;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : indices) mean += points[i].cast<double>();
  mean /= static_cast<double>(indices.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : indices) {
    const Eigen::Vector3d q = points[i].cast<double>() - mean;
    cov += q * q.transpose();
  }
  cov /= static_cast<double>(indices.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(cov);
  const Eigen::Vector3d ev = es.eigenvalues().cwiseMax(0.0);
  out.l0 = ev(0);
  out.l1 = ev(1);
  out.l2 = ev(2);
  const Eigen::Vector3d n = es.eigenvectors().col(0);
  if (n.allFinite() && n.norm() > 0.5) out.normal = n.normalized();
  return out;
}

}  // namespace floorwatch

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/quad_smoothing.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kernel/error.h"

namespace vtm::hexmesh {
namespace {

using kernel::Point2;
using Quad = std::array<std::uint32_t, 4>;

// A node that moves less than this (same unit) does not reactivate its neighbours.
constexpr double kMoveResolution = 1e-3;

struct StarQuality {
  double jacobian, edge_ratio;
};

// std::hypot guards against overflow at several times the cost; mesh coordinates do not need it.
double length(double x, double y) { return std::sqrt(x * x + y * y); }

class Smoother {
 public:
  Smoother(std::vector<Point2> points, const std::vector<Quad>& quads, std::size_t n_fixed,
           const QuadSmoothingOptions& options)
      : p_(std::move(points)), quads_(quads), n_fixed_(n_fixed), options_(options),
        neighbours_(p_.size()), star_(p_.size()) {
    for (std::uint32_t f = 0; f < quads_.size(); ++f)
      for (int i = 0; i < 4; ++i) {
        const std::uint32_t v = quads_[f][i];
        VTM_REQUIRE(v < p_.size(), "smooth_planar_quads: quad index out of range");
        star_[v].push_back(f);
        neighbours_[v].push_back(quads_[f][(i + 1) % 4]);
        neighbours_[v].push_back(quads_[f][(i + 3) % 4]);
      }
    for (auto& nb : neighbours_) {
      std::sort(nb.begin(), nb.end());
      nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
    }
  }

  std::vector<Point2> run() && {
    // active: a neighbour (or the node) moved noticeably in the last pass, so the node may move
    // again; dirty: the node's star changed since its last compass search.
    std::vector<char> active(p_.size(), 1), next(p_.size(), 0), dirty(p_.size(), 1);
    for (int it = 0; it < options_.iterations; ++it) {
      bool any = false;
      for (std::size_t v = n_fixed_; v < p_.size(); ++v) {
        if (!active[v] || neighbours_[v].empty()) continue;
        const Point2 old = p_[v];
        laplacian(v);
        if (dirty[v] && score(local(v)) < options_.quality_floor) {
          optimise(v);
          dirty[v] = 0;
        }
        const double h = edge_length(v), move = length(p_[v][0] - old[0], p_[v][1] - old[1]);
        if (!(h > 0) || move <= kMoveResolution * h) continue;
        any = true;
        const bool search_again = move > options_.search_resolution * h;
        for (std::uint32_t w : neighbours_[v]) {
          next[w] = 1;
          if (search_again) dirty[w] = 1;
        }
        next[v] = 1;
        if (search_again) dirty[v] = 1;
      }
      if (!any) break;
      active.swap(next);
      std::fill(next.begin(), next.end(), 0);
    }
    return std::move(p_);
  }

 private:
  /// The worst scaled Jacobian and the worst edge ratio of the node's quads.
  StarQuality local(std::size_t v) const {
    StarQuality m{1, 1};
    for (std::uint32_t f : star_[v]) {
      const Quad& c = quads_[f];
      const std::array<Point2, 4> q{p_[c[0]], p_[c[1]], p_[c[2]], p_[c[3]]};
      m.jacobian = std::min(m.jacobian, planar_quad_quality(q));
      m.edge_ratio = std::min(m.edge_ratio, planar_quad_edge_ratio(q));
    }
    return m;
  }

  /// A move from `before` to `after` is kept if it untangles (the worst Jacobian rises where it
  /// was <= 0), or else keeps the worst Jacobian > 0 and >= min(before, quality_floor); in both
  /// cases the worst edge ratio must stay >= min(before, edge_ratio_floor).
  bool acceptable(StarQuality before, StarQuality after) const {
    if (after.edge_ratio < std::min(before.edge_ratio, options_.edge_ratio_floor)) return false;
    if (before.jacobian <= 0) return after.jacobian > before.jacobian;
    return after.jacobian > 0 && after.jacobian >= std::min(before.jacobian, options_.quality_floor);
  }

  /// The compass search's objective: the worst Jacobian, or the worst edge ratio scaled so
  /// that edge_ratio_floor counts as quality_floor, whichever is lower (the Jacobian alone
  /// while tangled). The scaled Jacobian alone would let a quad collapse an edge: a thin
  /// rectangle has right angles.
  double score(StarQuality m) const {
    if (m.jacobian <= 0) return m.jacobian;
    return std::min(m.jacobian, m.edge_ratio * options_.quality_floor / options_.edge_ratio_floor);
  }

  double edge_length(std::size_t v) const {
    double sum = 0;
    for (std::uint32_t w : neighbours_[v]) sum += length(p_[w][0] - p_[v][0], p_[w][1] - p_[v][1]);
    return sum / static_cast<double>(neighbours_[v].size());
  }

  void laplacian(std::size_t v) {
    Point2 target{0, 0};
    for (std::uint32_t w : neighbours_[v]) target = {target[0] + p_[w][0], target[1] + p_[w][1]};
    const auto k = static_cast<double>(neighbours_[v].size());
    const Point2 old = p_[v];
    const StarQuality before = local(v);
    p_[v] = {target[0] / k, target[1] / k};
    if (!acceptable(before, local(v))) p_[v] = old;
  }

  /// Compass search on score(), every step acceptable() from the start.
  void optimise(std::size_t v) {
    constexpr double kDirs[8][2] = {{1, 0}, {0.7071067811865476, 0.7071067811865476}, {0, 1},
                                    {-0.7071067811865476, 0.7071067811865476}, {-1, 0},
                                    {-0.7071067811865476, -0.7071067811865476}, {0, -1},
                                    {0.7071067811865476, -0.7071067811865476}};
    const double h = edge_length(v);
    const StarQuality start = local(v);
    double step = 0.25 * h, best = score(start);
    for (int round = 0; round < 40 && step > options_.search_resolution * h; ++round) {
      const Point2 centre = p_[v];
      Point2 best_point = centre;
      for (const auto& d : kDirs) {
        p_[v] = {centre[0] + step * d[0], centre[1] + step * d[1]};
        const StarQuality m = local(v);
        const double q = score(m);
        if (q > best && acceptable(start, m)) {
          best = q;
          best_point = p_[v];
        }
      }
      p_[v] = best_point;
      if (best_point == centre) step *= 0.5;
    }
  }

  std::vector<Point2> p_;
  const std::vector<Quad>& quads_;
  std::size_t n_fixed_;
  QuadSmoothingOptions options_;
  std::vector<std::vector<std::uint32_t>> neighbours_, star_;
};

}  // namespace

double planar_quad_quality(const std::array<Point2, 4>& q) {
  double m = 1;
  for (int i = 0; i < 4; ++i) {
    const Point2 &a = q[(i + 3) % 4], &b = q[i], &c = q[(i + 1) % 4];
    const double nx = c[0] - b[0], ny = c[1] - b[1], px = a[0] - b[0], py = a[1] - b[1];
    const double scale = std::sqrt((nx * nx + ny * ny) * (px * px + py * py));
    m = std::min(m, scale > 0 ? (nx * py - ny * px) / scale : 0.0);
  }
  return m;
}

double planar_quad_edge_ratio(const std::array<Point2, 4>& q) {
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (int i = 0; i < 4; ++i) {
    const double dx = q[(i + 1) % 4][0] - q[i][0], dy = q[(i + 1) % 4][1] - q[i][1], l = dx * dx + dy * dy;
    lo = std::min(lo, l);
    hi = std::max(hi, l);
  }
  return hi > 0 ? std::sqrt(lo / hi) : 0.0;
}

std::vector<Point2> smooth_planar_quads(std::vector<Point2> points, const std::vector<Quad>& quads, std::size_t n_fixed,
                                        const QuadSmoothingOptions& options) {
  VTM_REQUIRE(n_fixed <= points.size(), "smooth_planar_quads: n_fixed exceeds the point count");
  VTM_REQUIRE(options.edge_ratio_floor > 0, "smooth_planar_quads: edge_ratio_floor must be > 0");
  VTM_REQUIRE(options.search_resolution > 0, "smooth_planar_quads: search_resolution must be > 0");
  return Smoother(std::move(points), quads, n_fixed, options).run();
}

}  // namespace vtm::hexmesh

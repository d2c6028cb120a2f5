// SPDX-License-Identifier: AGPL-3.0-or-later
#include "tests/support/shape_layout.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "io/fuzz_sampler.h"
#include "kernel/error.h"

namespace vtm::test::shapes {

double Draw::real(double lo, double hi) {
  const auto a = static_cast<std::int64_t>(std::ceil(lo * 100 - 1e-6));
  const auto b = std::max(a, static_cast<std::int64_t>(std::floor(hi * 100 + 1e-6)));
  return static_cast<double>(a + static_cast<std::int64_t>(index(static_cast<std::uint64_t>(b - a + 1)))) / 100.0;
}

std::uint64_t Draw::index(std::uint64_t n) { return io::uniform_index(rng_, n); }

std::size_t Draw::weighted(const std::vector<int>& weights) {
  const int total = std::accumulate(weights.begin(), weights.end(), 0);
  VTM_REQUIRE(total > 0, "Draw::weighted: no positive weight");
  auto x = static_cast<int>(index(static_cast<std::uint64_t>(total)));
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (x < weights[i]) return i;
    x -= weights[i];
  }
  return weights.size() - 1;
}

bool Region::contains(double u, double v) const {
  if (!disk) return u >= u0 && u <= u1 && v >= v0 && v <= v1;
  return std::hypot(u - cu(), v - cv()) <= r();
}

double gap(const Region& a, const Region& b) {
  if (!a.disk && !b.disk) return std::max({a.u0 - b.u1, b.u0 - a.u1, a.v0 - b.v1, b.v0 - a.v1});
  if (a.disk && b.disk) return std::hypot(a.cu() - b.cu(), a.cv() - b.cv()) - a.r() - b.r();
  const Region& d = a.disk ? a : b;
  const Region& r = a.disk ? b : a;
  const double du = std::max({r.u0 - d.cu(), 0.0, d.cu() - r.u1});
  const double dv = std::max({r.v0 - d.cv(), 0.0, d.cv() - r.v1});
  if (du == 0 && dv == 0) return -1;  // the centre is inside the rectangle
  return std::hypot(du, dv) - d.r();
}

PlateMask::PlateMask(double length, double width)
    : length_(length), width_(width), h_(std::max(0.5, std::sqrt(length * width / 160000.0))) {
  nu_ = std::max(1, static_cast<int>(std::ceil(length / h_)));
  nv_ = std::max(1, static_cast<int>(std::ceil(width / h_)));
  cells_.assign(static_cast<std::size_t>(nu_) * static_cast<std::size_t>(nv_), 0);
}

template <class F>
void PlateMask::for_cells(const Region& r, F&& f) const {
  // Cell (i, j) has its centre at ((i + 0.5) hu, (j + 0.5) hv).
  const double hu = length_ / nu_, hv = width_ / nv_;
  const int i0 = std::max(0, static_cast<int>(std::floor(r.u0 / hu - 0.5)));
  const int i1 = std::min(nu_ - 1, static_cast<int>(std::ceil(r.u1 / hu - 0.5)));
  const int j0 = std::max(0, static_cast<int>(std::floor(r.v0 / hv - 0.5)));
  const int j1 = std::min(nv_ - 1, static_cast<int>(std::ceil(r.v1 / hv - 0.5)));
  for (int i = i0; i <= i1; ++i)
    for (int j = j0; j <= j1; ++j)
      if (r.contains((i + 0.5) * hu, (j + 0.5) * hv)) f(static_cast<std::size_t>(i) * nv_ + j);
}

void PlateMask::add(const Region& r, std::uint8_t reach) {
  for_cells(r, [&](std::size_t c) { cells_[c] |= reach; });
}

int PlateMask::free_cells(const Region& r, std::uint8_t mask) const {
  int n = 0;
  for_cells(r, [&](std::size_t c) { n += (cells_[c] & mask) == 0; });
  return n;
}

bool PlateMask::plate_connected() const {
  const auto open = [&](std::size_t c) { return (cells_[c] & kThrough) == 0; };
  const std::size_t total = static_cast<std::size_t>(std::count_if(
      cells_.begin(), cells_.end(), [](std::uint8_t b) { return (b & kThrough) == 0; }));
  if (total == 0) return false;
  std::size_t start = 0;
  while (!open(start)) ++start;
  std::vector<char> seen(cells_.size(), 0);
  std::vector<std::size_t> stack{start};
  seen[start] = 1;
  std::size_t reached = 0;
  while (!stack.empty()) {
    const std::size_t c = stack.back();
    stack.pop_back();
    ++reached;
    const int i = static_cast<int>(c / nv_), j = static_cast<int>(c % nv_);
    const int di[] = {1, -1, 0, 0}, dj[] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int a = i + di[k], b = j + dj[k];
      if (a < 0 || b < 0 || a >= nu_ || b >= nv_) continue;
      const std::size_t n = static_cast<std::size_t>(a) * nv_ + b;
      if (!seen[n] && open(n)) seen[n] = 1, stack.push_back(n);
    }
  }
  return reached == total;
}

bool meet_badly(const Solid& a, const Solid& b) {
  constexpr double tol = 0.005;
  const double ow = std::min(a.w1, b.w1) - std::max(a.w0, b.w0);
  if (ow < -tol) return false;
  if (!a.disk && !b.disk) {
    const double o[] = {std::min(a.u1, b.u1) - std::max(a.u0, b.u0), std::min(a.v1, b.v1) - std::max(a.v0, b.v0), ow};
    int touching = 0;
    for (double x : o) {
      if (x < -tol) return false;
      touching += x <= tol;
    }
    return touching >= 2;
  }
  const double g = gap(a.disk ? Region::circle(0.5 * (a.u0 + a.u1), 0.5 * (a.v0 + a.v1), 0.5 * (a.u1 - a.u0))
                              : Region::rect(a.u0, a.v0, a.u1, a.v1),
                       b.disk ? Region::circle(0.5 * (b.u0 + b.u1), 0.5 * (b.v0 + b.v1), 0.5 * (b.u1 - b.u0))
                              : Region::rect(b.u0, b.v0, b.u1, b.v1));
  return std::abs(g) <= tol;  // tangent; overlapping discs meet in an area or a volume
}

bool Layout::fits(const Solid& s) const {
  return std::none_of(solids.begin(), solids.end(), [&](const Solid& o) { return o.cut == s.cut && meet_badly(o, s); });
}

std::string num(double x) {
  std::string s = fmt::format("{:.2f}", x);
  return s == "-0.00" ? "0.00" : s;
}

std::string cube_at(double u0, double v0, double w0, double u1, double v1, double w1) {
  return fmt::format("translate([{}, {}, {}]) cube([{}, {}, {}]);", num(u0), num(v0), num(w0), num(u1 - u0),
                     num(v1 - v0), num(w1 - w0));
}

std::string cylinder_at(double cu, double cv, double w0, double r, double h, int fn) {
  return fmt::format("translate([{}, {}, {}]) cylinder(r = {}, h = {}, $fn = {});", num(cu), num(cv), num(w0),
                     num(r), num(h), fn);
}

}  // namespace vtm::test::shapes

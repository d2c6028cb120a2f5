// SPDX-License-Identifier: AGPL-3.0-or-later
#include "kernel/point_snap.h"

#include <cmath>
#include <map>

#include "kernel/error.h"

namespace vtm::kernel {
namespace {

/// The value each coordinate value becomes: clusters of values within `gap` of their
/// neighbour, each mapped to its most frequent member (ties: the smallest).
std::map<double, double> unify(const std::map<double, std::size_t>& count, double gap) {
  std::map<double, double> out;
  for (auto it = count.begin(); it != count.end();) {
    auto end = std::next(it);
    for (auto prev = it; end != count.end() && end->first - prev->first <= gap; prev = end, ++end) {
    }
    auto best = it;
    for (auto m = it; m != end; ++m)
      if (m->second > best->second) best = m;
    for (auto m = it; m != end; ++m) out[m->first] = best->first;
    it = end;
  }
  return out;
}

}  // namespace

double snap_gap(double diagonal) {
  VTM_REQUIRE(std::isfinite(diagonal) && diagonal >= 0, "snap_gap: the diagonal must be finite and >= 0");
  return 1e-10 * diagonal;
}

void snap_points(SolidProgram& program) {
  std::vector<Vec3> all;
  for (const SolidLeaf& leaf : program.leaves) all.insert(all.end(), leaf.mesh.points.begin(), leaf.mesh.points.end());
  if (all.empty()) return;
  const double gap = snap_gap(diagonal(all));
  std::array<std::map<double, std::size_t>, 3> count;
  for (const Vec3& p : all) ++count[0][p.x], ++count[1][p.y], ++count[2][p.z];
  std::array<std::map<double, double>, 3> to;
  for (int a = 0; a < 3; ++a) to[a] = unify(count[a], gap);
  for (SolidLeaf& leaf : program.leaves)
    for (Vec3& p : leaf.mesh.points) p = {to[0].at(p.x), to[1].at(p.y), to[2].at(p.z)};
}

}  // namespace vtm::kernel

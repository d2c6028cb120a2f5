// SPDX-License-Identifier: AGPL-3.0-or-later
#include "kernel/point_snap.h"

#include <cmath>

#include "kernel/error.h"

namespace vtm::kernel {

double snap_spacing(double diagonal) {
  VTM_REQUIRE(std::isfinite(diagonal) && diagonal > 0, "snap_spacing: the diagonal must be positive and finite");
  return std::exp2(std::floor(std::log2(1e-10 * diagonal)));
}

void snap_points(SolidProgram& program) {
  std::vector<Vec3> all;
  for (const SolidLeaf& leaf : program.leaves) all.insert(all.end(), leaf.mesh.points.begin(), leaf.mesh.points.end());
  if (all.empty()) return;
  const double d = diagonal(all);
  if (!(d > 0) || !std::isfinite(d)) return;
  const double g = snap_spacing(d);
  auto snap = [g](double x) { return std::nearbyint(x / g) * g; };
  for (SolidLeaf& leaf : program.leaves)
    for (Vec3& p : leaf.mesh.points) p = {snap(p.x), snap(p.y), snap(p.z)};
}

}  // namespace vtm::kernel

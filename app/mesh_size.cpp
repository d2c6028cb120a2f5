// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/mesh_size.h"

#include <fmt/format.h>

#include <cmath>

#include "kernel/error.h"
#include "vt/translator.h"

namespace vtm::app {
namespace {

/// Volume (divergence theorem) and area of the model's closed triangle surface.
std::pair<double, double> volume_and_area(const kernel::Model& m) {
  double v = 0, a = 0;
  const auto& p = m.points();
  for (const auto& t : m.triangles()) {
    const kernel::Vec3 &x = p[t.v[0]], &y = p[t.v[1]], &z = p[t.v[2]];
    v += kernel::dot(x, kernel::cross(y, z)) / 6;
    a += kernel::norm(kernel::cross(y - x, z - x)) / 2;
  }
  return {std::abs(v), a};
}

/// "face difference0/base/cube0:zmax" for an analysis face that lies on a design face.
std::string face_name(const Pipeline& p, std::uint32_t analysis_face) {
  const vt::Host h = p.analysis.design_host(2, analysis_face);
  if (h.design && h.dim == 2)
    return fmt::format("face {} (analysis face {})", p.model.face(kernel::FaceId(h.id)).name, analysis_face);
  return fmt::format("analysis face {} (a cut inside the part)", analysis_face);
}

}  // namespace

double estimated_hexes(const kernel::Model& m, double size) {
  VTM_REQUIRE(size > 0, "estimated_hexes: size must be > 0");
  const auto [v, a] = volume_and_area(m);
  return v / (size * size * size) + a / (size * size);
}

void check_element_budget(const kernel::Model& m, double size, const std::string& model) {
  if (size == 0 || estimated_hexes(m, size) <= kMaxElements) return;
  double lo = size, hi = size;  // the smallest size within the limit, by bisection
  while (estimated_hexes(m, hi) > kMaxElements) hi *= 2;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (estimated_hexes(m, mid) > kMaxElements ? lo : hi) = mid;
  }
  const double n = estimated_hexes(m, size);
  throw InputError(fmt::format("{}: --size {:g} would give {} hexes, more than vtmesh meshes ({:.0e}); use --size {:.3g} or larger",
                               model, size, std::isfinite(n) ? fmt::format("about {:.2g}", n) : std::string("too many"),
                               kMaxElements, hi * 1.001));
}

Expected<SizedMeshes> mesh_with_recipe(const Pipeline& p, double size, const std::string& model) {
  reasoners::RecipeOptions ropt;
  ropt.size = size;
  auto recipe = reasoners::make_recipe(p.model, p.analysis, p.decomposition, ropt);
  if (!recipe) throw InputError(model + ": meshing recipe: " + recipe.error().message);
  const vt::MeshAttributes attrs = recipe.value().attributes(p.decomposition);
  const vt::Translator tr(p.model, p.analysis);
  auto meshes = hexmesh::mesh_cells(p.analysis, tr, attrs);
  if (!meshes) return meshes.error();
  return SizedMeshes{std::move(recipe).value(), std::move(meshes).value()};
}

std::optional<SizedMeshes> largest_meshing_size(const Pipeline& p, const std::string& model) {
  const auto [lo, hi] = p.model.bounding_box();
  double h = std::min(p.recipe.size, kernel::norm(hi - lo));
  // Finer sizes cost more: the search stops at 8 times the hexes of the size given (or 1e6).
  const double budget = std::min(kMaxElements, std::max(8 * estimated_hexes(p.model, h), 1e6));
  for (int k = 0; k < 40; ++k) {
    h /= 1.25;
    if (estimated_hexes(p.model, h) > budget) break;
    if (auto m = mesh_with_recipe(p, h, model)) return std::move(m).value();
  }
  return std::nullopt;
}

std::string unpaved_face_name(const Pipeline& p, const Diagnostic& d) {
  VTM_REQUIRE(d.code == "unpaved" && !d.entities.empty(), "unpaved_face_name: not an unpaved face");
  return face_name(p, static_cast<std::uint32_t>(std::stoul(d.entities.front())));
}

std::string too_coarse_message(const Pipeline& p, const Diagnostic& d, const std::string& model, double meshes_with) {
  return fmt::format("{}: the element size {:g} is too coarse for {}: the quad mesher cannot fill it with the "
                     "nodes its edges get at that size ({}); the model meshes with --size {:.3g} (or finer)",
                     model, p.recipe.size, unpaved_face_name(p, d), d.message, meshes_with);
}

}  // namespace vtm::app

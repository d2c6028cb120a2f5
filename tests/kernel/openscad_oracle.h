// SPDX-License-Identifier: AGPL-3.0-or-later
/// Test helpers for the CSG parser and primitive tests: OpenSCAD 2021 as an oracle (export a
/// snippet to .csg or .off through an absolute path, README "Toolchain notes": OpenSCAD), an OFF vertex reader,
/// a vertex-set comparison, and the mesh invariants (closedness, signed volume).
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernel/csg_tree.h"
#include "kernel/primitives.h"
#include "tests/support/test_paths.h"

namespace vtm::test {

/// Runs `openscad -o <abs>/model.<ext> <abs>/model.scad` and returns the exported text.
inline std::string openscad_export(const std::string& scad, const std::string& ext) {
  const TempDir dir("vtm-openscad");
  const std::filesystem::path in = dir.path() / "model.scad";
  const std::filesystem::path out = dir.path() / ("model." + ext);
  std::ofstream(in) << scad;
  const CommandResult r = run_command("openscad -o '" + out.string() + "' '" + in.string() + "'");
  if (r.exit_code != 0 || !std::filesystem::exists(out)) {
    throw std::runtime_error("openscad failed (exit " + std::to_string(r.exit_code) + "): " + r.output);
  }
  std::ifstream file(out);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

/// The vertices of an OFF file ("OFF nv nf ne" then nv lines of x y z).
inline std::vector<kernel::Vec3> read_off_vertices(const std::string& off) {
  std::istringstream in(off);
  std::string magic;
  std::size_t nv = 0, nf = 0, ne = 0;
  in >> magic >> nv >> nf >> ne;
  if (magic != "OFF" || !in) throw std::runtime_error("not an OFF file: " + off.substr(0, 40));
  std::vector<kernel::Vec3> v(nv);
  for (auto& p : v) in >> p.x >> p.y >> p.z;
  if (!in) throw std::runtime_error("truncated OFF file");
  return v;
}

/// Empty when both sets match one to one with |a - b| <= 1e-4 max(1, |a|, |b|) per coordinate
/// (OFF keeps 6 significant digits); otherwise the first mismatch.
inline std::string compare_vertex_sets(const std::vector<kernel::Vec3>& ours,
                                       const std::vector<kernel::Vec3>& theirs) {
  const auto close = [](kernel::Vec3 a, kernel::Vec3 b) {
    for (int i = 0; i < 3; ++i) {
      if (std::abs(a[i] - b[i]) > 1e-4 * std::max({1.0, std::abs(a[i]), std::abs(b[i])})) return false;
    }
    return true;
  };
  const auto str = [](kernel::Vec3 p) {
    std::ostringstream s;
    s.precision(9);
    s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
    return s.str();
  };
  if (ours.size() != theirs.size()) {
    return "vertex counts differ: ours " + std::to_string(ours.size()) + ", OpenSCAD " +
           std::to_string(theirs.size());
  }
  std::vector<bool> taken(theirs.size(), false);
  for (const auto& p : ours) {
    std::size_t j = 0;
    while (j < theirs.size() && (taken[j] || !close(p, theirs[j]))) ++j;
    if (j == theirs.size()) return "our vertex " + str(p) + " is not an OpenSCAD vertex";
    taken[j] = true;
  }
  return "";
}

/// Empty when every directed polygon edge is used exactly once and its reverse exactly once.
inline std::string closedness_problem(const kernel::PolyMesh& m) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& poly : m.polygons) {
    for (std::size_t i = 0; i < poly.size(); ++i) ++uses[{poly[i], poly[(i + 1) % poly.size()]}];
  }
  for (const auto& [e, count] : uses) {
    const auto back = uses.find({e.second, e.first});
    if (count != 1 || back == uses.end() || back->second != 1) {
      return "edge " + std::to_string(e.first) + "->" + std::to_string(e.second) + " used " +
             std::to_string(count) + " times, reverse " +
             std::to_string(back == uses.end() ? 0 : back->second) + " times";
    }
  }
  return "";
}

inline double signed_volume(const kernel::PolyMesh& m) {
  double v6 = 0;
  for (const auto& poly : m.polygons) {
    for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
      v6 += kernel::dot(m.points[poly[0]], kernel::cross(m.points[poly[i]], m.points[poly[i + 1]]));
    }
  }
  return v6 / 6;
}

/// The face labels of a mesh, in face order.
inline std::vector<std::string> labels(const kernel::PolyMesh& m) {
  std::vector<std::string> out;
  for (const auto& f : m.faces) out.push_back(f.label);
  return out;
}

/// The tessellation of the one primitive of a parsed .csg: root -> multmatrix* -> 3D primitive,
/// or root -> multmatrix* -> extrusion -> multmatrix* -> 2D primitive (one ring). Enough for the
/// oracle tests; the evaluator proper lives elsewhere.
inline kernel::PolyMesh mesh_of_single(const kernel::CsgNode& root) {
  using kernel::CsgKind;
  const auto descend = [](const kernel::CsgNode* n, kernel::Matrix4& m) {
    while (n->kind == CsgKind::Group || n->kind == CsgKind::Multmatrix) {
      if (n->children.size() != 1) throw std::runtime_error("expected a single child");
      if (n->kind == CsgKind::Multmatrix) m = kernel::multiply(m, n->matrix);
      n = &n->children.front();
    }
    return n;
  };
  kernel::Matrix4 m = kernel::identity_matrix();
  const kernel::CsgNode* n = descend(&root, m);
  if (kernel::is_3d_primitive(n->kind)) {
    kernel::PolyMesh mesh = kernel::tessellate_3d(*n);
    for (auto& p : mesh.points) p = kernel::transform_point(m, p);
    return mesh;
  }
  kernel::Matrix4 m2 = kernel::identity_matrix();
  const kernel::CsgNode* shape = descend(&n->children.at(0), m2);
  const auto rings = kernel::tessellate_2d(*shape);
  if (rings.size() != 1) throw std::runtime_error("expected one ring");
  const kernel::Ring2 ring = kernel::transform_ring(rings[0], m2);
  kernel::PolyMesh mesh = n->kind == CsgKind::LinearExtrude ? kernel::linear_extrude(*n, ring)
                                                           : kernel::rotate_extrude(*n, ring);
  for (auto& p : mesh.points) p = kernel::transform_point(m, p);
  return mesh;
}

/// Parses OpenSCAD's own .csg of `scad` and tessellates it.
inline kernel::PolyMesh mesh_via_openscad_csg(const std::string& scad) {
  return mesh_of_single(kernel::parse_csg(openscad_export(scad, "csg"), "model.csg"));
}

}  // namespace vtm::test

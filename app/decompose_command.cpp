// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/decompose_command.h"
#include "app/cell_labels.h"
#include "app/pipeline.h"

#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "io/cds_store.h"
#include "io/openscad.h"
#include "kernel/build_model.h"
#include "kernel/error.h"
#include "kernel/vec3.h"
#include "reasoners/decompose.h"
#include "reasoners/recipe.h"
#include "reasoners/strategy_cds.h"
#include "vt/analysis_cds.h"
#include "vt/translator.h"

namespace vtm::app {
namespace {

/// The faces of a cell, one line each: role (source, target, wall of the sweep `s`, or "-" in
/// a residual cell, s == nullptr), label, area, centroid, the cell across.
void print_faces(const kernel::Model& m, const vt::AnalysisTopology& t, vt::ABodyId cell, const reasoners::SweepPlan* s) {
  const vt::Translator tr(m, t);
  for (const vt::AOrientedFace& of : t.body(cell).faces) {
    const vt::AFaceId f = of.face;
    const char* role = !s ? "-" : f == s->source ? "source" : f == s->target ? "target" : "wall";
    const auto& c = t.face(f).cells;
    const vt::ABodyId across = c[0] == cell ? c[1] : c[0];
    const kernel::Vec3 g = tr.face_centroid(f);
    std::cout << fmt::format("      {:<6} {:<28} area {:>9.4g}  centroid ({:.4g}, {:.4g}, {:.4g})  {}\n", role,
                             face_label(m, t, f), tr.face_area(f), g.x + 0.0, g.y + 0.0, g.z + 0.0,
                             across.valid() ? fmt::format("cell {}", across.value()) : std::string("boundary"));
  }
}

/// The cells of the decomposition, one line each (with --faces every face of every swept
/// cell), the residual cells and the reasoners' notes.
void print_cells(const CommandLine& cl, const Pipeline& p) {
  const kernel::Model& m = p.model;
  const vt::AnalysisTopology& t = p.analysis;
  const reasoners::Decomposition& d = p.decomposition;
  std::cout << fmt::format("{}: {} cells ({} swept, {} residual), reasoners {}\n", cl.model, t.bodies().size(),
                           d.sweeps.size(), d.residual.size(), fmt::join(d.sequence, ","));
  for (const auto& s : d.sweeps)
    std::cout << fmt::format("  cell {:3}  sweep ({:<10})  {:>8.4g} along ({:+.3g}, {:+.3g}, {:+.3g})  from {}  to {}  {} walls\n",
                             s.cell.value(), s.reasoner, s.length, s.direction.x + 0.0, s.direction.y + 0.0,
                             s.direction.z + 0.0, face_label(m, t, s.source), face_label(m, t, s.target), s.walls.size());
  if (cl.faces)
    for (const auto& s : d.sweeps) {
      std::cout << fmt::format("  cell {} faces:\n", s.cell.value());
      print_faces(m, t, s.cell, &s);
    }
  for (vt::ABodyId b : d.residual) {
    const CellExtent e = cell_extent(t, b);
    std::cout << fmt::format("  cell {:3}  residual  {} faces, box ({:.4g}, {:.4g}, {:.4g}) .. ({:.4g}, {:.4g}, {:.4g})\n",
                             b.value(), e.faces, e.lo.x + 0.0, e.lo.y + 0.0, e.lo.z + 0.0, e.hi.x + 0.0, e.hi.y + 0.0,
                             e.hi.z + 0.0);
    if (cl.faces) print_faces(m, t, b, nullptr);
  }
  for (const std::string& n : d.notes) std::cout << "  note: " << n << "\n";
}

}  // namespace

int run_decompose(const CommandLine& cl) {
  Pipeline p = decompose_model(cl);
  try {
    solve_recipe(cl, p);
  } catch (const InputError&) {
    if (!cl.json) print_cells(cl, p);  // what the recipe was asked to mesh, before the error
    throw;
  }
  const kernel::Model& m = p.model;
  const vt::AnalysisTopology& t = p.analysis;
  const reasoners::Decomposition& d = p.decomposition;
  if (!cl.cds.empty()) io::write_cds(cl.cds, pipeline_cds(p));
  const reasoners::Recipe& r = p.recipe;
  if (cl.json) {
    nlohmann::ordered_json j;
    j["model"] = cl.model;
    j["reasoners"] = d.sequence;
    j["cells"] = nlohmann::ordered_json::array();
    for (const auto& s : d.sweeps) {
      nlohmann::ordered_json walls = nlohmann::ordered_json::array();
      for (vt::AFaceId w : s.walls) walls.push_back(face_label(m, t, w));
      j["cells"].push_back({{"id", s.cell.value()}, {"strategy", "sweep"}, {"reasoner", s.reasoner},
                            {"source", face_label(m, t, s.source)}, {"target", face_label(m, t, s.target)},
                            {"walls", walls}, {"direction", {s.direction.x + 0.0, s.direction.y + 0.0, s.direction.z + 0.0}},
                            {"length", s.length}});
    }
    for (vt::ABodyId b : d.residual) {
      const CellExtent e = cell_extent(t, b);
      j["cells"].push_back({{"id", b.value()}, {"strategy", "residual"}, {"faces", e.faces},
                            {"box", {{e.lo.x + 0.0, e.lo.y + 0.0, e.lo.z + 0.0}, {e.hi.x + 0.0, e.hi.y + 0.0, e.hi.z + 0.0}}}});
    }
    j["notes"] = d.notes;
    j["recipe"] = {{"size", r.size}, {"variables", r.problem.vars.size()}, {"equalities", r.problem.equalities.size()},
                   {"even_sums", r.problem.even_sums.size()}, {"status", r.solution.solver_status},
                   {"objective", r.solution.objective}};
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  print_cells(cl, p);
  std::cout << fmt::format("recipe: size {:.4g}, {} variables, {} equalities, {} even sums: {} (objective {:.4g}, {:.3f} s)\n",
                           r.size, r.problem.vars.size(), r.problem.equalities.size(), r.problem.even_sums.size(),
                           r.solution.solver_status, r.solution.objective, r.solution.stats.seconds);
  for (const auto& b : r.bands)
    std::cout << fmt::format("  cell {:3}  {:>8.4g} .. {:<8.4g}  {} layers\n", b.cell.value(), b.from + 0.0, b.to + 0.0, b.layers);
  return 0;
}

}  // namespace vtm::app

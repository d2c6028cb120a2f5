// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/commands.h"
#include "app/decompose_command.h"
#include "app/diff_command.h"
#include "app/fuzz_command.h"
#include "app/mesh_command.h"
#include "app/render_command.h"
#include "app/update_command.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

#include "io/cds_store.h"
#include "io/model_report.h"
#include "io/openscad.h"
#include "io/scad_params.h"
#include "kernel/build_model.h"
#include "kernel/error.h"
#include "vt/cds.h"

namespace vtm::app {
namespace {

void add_model_options(CLI::App* sub, CommandLine& cl, bool with_defines) {
  sub->add_option("MODEL", cl.model, "an OpenSCAD model (.scad) or an exported CSG tree (.csg)")->required();
  if (with_defines)
    sub->add_option("-D", cl.defines, "override a top-level parameter of the model: -D NAME=VALUE")
        ->type_name("NAME=VALUE")
        ->allow_extra_args(false);  // each -D takes one value; MODEL stays positional
  sub->add_flag("--json", cl.json, "print one JSON object instead of text");
  if (with_defines) {
    sub->add_flag("--timings", cl.timings, "print the time of each stage on stderr");
    sub->add_option("--cds", cl.cds, "also write the CDS (design and analysis topology) to this SQLite file");
  }
}

/// --size H: a positive finite length. CLI11's PositiveNumber lets nan and inf through.
void add_size_option(CLI::App* sub, CommandLine& cl) {
  sub->add_option("--size", cl.size, "target element size (default: bounding-box diagonal / 40)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            char* end = nullptr;
            const double h = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !std::isfinite(h) || !(h > 0))
              return "'" + text + "' is not a positive finite length";
            return "";
          },
          "H > 0"));
}

int run_params(const CommandLine& cl) {
  const auto params = io::read_parameters(cl.model);
  if (cl.json) {
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const auto& p : params) {
      nlohmann::ordered_json e{{"name", p.name}, {"default", p.default_value}, {"kind", p.kind}};
      if (p.range) e["range"] = {{"min", p.range->min}, {"step", p.range->step}, {"max", p.range->max}};
      if (!p.options.empty()) e["options"] = p.options;
      e["group"] = p.group;
      e["description"] = p.description;
      e["line"] = p.line;
      j.push_back(e);
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("{:<16} {:<12} {:<16} {:<18} {}\n", "name", "default", "range", "group", "description");
  for (const auto& p : params) {
    std::string range;
    if (p.range)
      range = p.range->step > 0 ? fmt::format("[{}:{}:{}]", p.range->min, p.range->step, p.range->max)
                                : fmt::format("[{}:{}]", p.range->min, p.range->max);
    else if (!p.options.empty())
      range = "[" + fmt::format("{}", fmt::join(p.options, ", ")) + "]";
    std::cout << fmt::format("{:<16} {:<12} {:<16} {:<18} {}\n", p.name, p.default_value, range, p.group,
                             p.description);
  }
  return 0;
}

int run_inspect(const CommandLine& cl) {
  std::vector<io::Override> overrides;
  for (const std::string& d : cl.defines) overrides.push_back(io::parse_override(d));
  const io::ModelSource src = io::load_model(cl.model, overrides);
  for (const std::string& w : src.warnings) std::cerr << "vtmesh: " << cl.model << ": " << w << "\n";
  const auto t0 = std::chrono::steady_clock::now();
  const kernel::BuildResult built = kernel::build_model(src.csg_text, cl.model);
  if (cl.timings) {
    const auto& t = built.timings;
    std::cerr << fmt::format(
        "timings_s: primitives={} parse={:.4f} flatten={:.4f} boolean={:.4f} brep={:.4f} build_total={:.4f}\n",
        built.primitives, t.parse_s, t.flatten_s, t.boolean_s, t.brep_s,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  io::ModelContext ctx{cl.model, src.source_hash, {}};
  for (const io::Override& o : src.overrides) ctx.parameters.emplace_back(o.name, o.value);
  if (!cl.cds.empty()) {
    vt::Cds cds = vt::make_cds(built.model, src.source_hash);
    for (const io::Override& o : src.overrides) cds.parameters.push_back({o.name, o.value});
    io::write_cds(cl.cds, vt::sorted(std::move(cds)));
  }
  std::cout << (cl.json ? io::model_json(built.model, ctx) : io::model_text(built.model, ctx));
  return 0;
}

}  // namespace

void add_commands(CLI::App& app, CommandLine& cl) {
  auto* params = app.add_subcommand("params", "list the model's parameters (top-level assignments)");
  add_model_options(params, cl, false);
  params->callback([&cl] { cl.command = "params"; });
  auto* inspect = app.add_subcommand("inspect", "build the B-rep and print its design topology");
  add_model_options(inspect, cl, true);
  inspect->callback([&cl] { cl.command = "inspect"; });
  auto* decompose = app.add_subcommand("decompose", "decompose into hex-meshable cells and solve the meshing recipe");
  add_model_options(decompose, cl, true);
  decompose->add_option("--reasoners", cl.reasoners, "comma-separated reasoner sequence, run alone (known: thin-sheet, sweepable, prism, layers, columns, long-slender; default thin-sheet,sweepable,prism,layers,long-slender, then columns- and layers-first where cells are left residual)");
  add_size_option(decompose, cl);
  decompose->add_flag("--faces", cl.faces, "list every face of every cell: its role, area, centroid and the cell across it");
  decompose->callback([&cl] { cl.command = "decompose"; });
  auto* mesh = app.add_subcommand("mesh", "decompose and mesh the model all-hex; write the run folder");
  add_model_options(mesh, cl, true);
  mesh->add_option("-o", cl.run, "the run folder (written whole, or left as it was)")->required();
  mesh->add_option("--reasoners", cl.reasoners, "comma-separated reasoner sequence, run alone (known: thin-sheet, sweepable, prism, layers, columns, long-slender; default thin-sheet,sweepable,prism,layers,long-slender, then columns- and layers-first where cells are left residual)");
  add_size_option(mesh, cl);
  mesh->add_option("--keep-invalid", cl.keep_invalid,
                   "if the mesh fails its self-check, write it into this run folder (still exit 4)");
  mesh->callback([&cl] { cl.command = "mesh"; });
  add_update_command(app, cl);
  add_diff_command(app, cl);
  add_fuzz_command(app, cl);
  // vtmesh check
  add_check_command(app, cl.check, cl.command);
  add_render_command(app, cl);
}

int run(const CommandLine& cl) {
  if (cl.command == "params") return run_params(cl);
  if (cl.command == "inspect") return run_inspect(cl);
  if (cl.command == "decompose") return run_decompose(cl);
  if (cl.command == "mesh") return run_mesh(cl);
  if (cl.command == "update") return run_update(cl);
  if (cl.command == "diff") return run_diff(cl);
  if (cl.command == "fuzz") return run_fuzz(cl);
  if (cl.command == "check") return run_check(cl.check);
  if (cl.command == "render") return run_render(cl);
  throw ContractError("run: unknown command " + cl.command);
}

}  // namespace vtm::app

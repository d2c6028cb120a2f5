// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/check_command.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <variant>
#include <algorithm>
#include <array>

#include "app/progress.h"
#include "hexmesh/mesh_check.h"
#include "hexmesh/quality.h"
#include "io/atomic_write.h"
#include "io/bdf.h"
#include "io/stl.h"
#include "io/vtk_quality.h"
#include "kernel/error.h"

namespace vtm::app {
namespace {

using hexmesh::ElementType;
using json = nlohmann::ordered_json;

constexpr std::array<ElementType, 6> kTypes = {ElementType::Hex8,  ElementType::Wedge6, ElementType::Pyramid5,
                                               ElementType::Tet4,  ElementType::Quad4,  ElementType::Tri3};
constexpr int kBins = 20;

/// One quality distribution of one card.
struct Distribution {
  std::string card, measure, source;
  hexmesh::QualitySummary summary;
};

struct Input {
  io::BdfLenientDeck deck;
  std::optional<io::StlSurface> reference;
};


std::string issue_text(const io::BdfIssue& i) {
  return fmt::format("line {}: {}", i.line, i.cause);
}

// Histogram ranges per measure: where the values of usable elements lie.
std::pair<double, double> bins_of(const std::string& measure) {
  if (measure == "radius_ratio") return {1, 5};
  if (measure == "min_dihedral_angle") return {0, 90};
  return {-1, 1};
}

std::vector<Distribution> quality(const hexmesh::Mesh& mesh, const hexmesh::MeshCheck& mc) {
  std::vector<Distribution> out;
  for (io::ElementQuality& q : io::vtk_quality(mesh)) {
    const auto [lo, hi] = bins_of(q.measure);
    out.push_back({q.card, q.measure, "vtk", hexmesh::summarize(std::move(q.values), kBins, lo, hi)});
  }
  // VTK 9.1 has no wedge or pyramid measure (io/vtk_quality.h): the corner scaled Jacobian.
  for (ElementType t : {ElementType::Wedge6, ElementType::Pyramid5}) {
    if (mc.elements[static_cast<std::size_t>(t)] == 0) continue;
    std::vector<double> values;
    for (const hexmesh::Element& e : mesh.elements) {
      if (e.type != t) continue;
      std::array<kernel::Vec3, 8> p;
      bool found = true;
      for (int k = 0; k < hexmesh::node_count(t) && found; ++k) {
        const auto it = std::lower_bound(mesh.nodes.begin(), mesh.nodes.end(), e.nodes[k],
                                         [](const hexmesh::Node& n, std::uint32_t v) { return n.id < v; });
        found = it != mesh.nodes.end() && it->id == e.nodes[k];
        if (found) p[k] = it->point;
      }
      if (found) values.push_back(hexmesh::scaled_jacobian(t, {p.data(), static_cast<std::size_t>(hexmesh::node_count(t))}));
    }
    out.push_back({hexmesh::card_name(t), "corner_scaled_jacobian", "vtmesh", hexmesh::summarize(std::move(values), kBins)});
  }
  return out;
}

json summary_json(const Distribution& d) {
  const auto& s = d.summary;
  return json{{"source", d.source}, {"count", s.count}, {"min", s.min}, {"p05", s.p05}, {"mean", s.mean},
              {"max", s.max},       {"histogram", s.histogram}, {"bins", {s.bin_lo, s.bin_hi}}};
}

json report_json(const CheckArgs& args, const io::BdfLenientDeck& deck, const hexmesh::MeshCheck& mc,
                 const std::vector<Distribution>& dists, double quality_s, double read_s) {
  json j;
  j["deck"] = args.deck;
  j["valid"] = mc.valid();
  json& checks = j["checks"] = json::object();
  for (const auto& c : mc.checks)
    checks[c.name] = {{"ok", c.ok()}, {"failures", c.failures}, {"summary", c.summary}, {"examples", c.examples}};
  j["tol"] = mc.tol;
  j["nodes"] = mc.nodes;
  j["used_nodes"] = mc.used_nodes;
  json& el = j["elements"] = json::object();
  for (ElementType t : kTypes) el[hexmesh::card_name(t)] = mc.elements[static_cast<std::size_t>(t)];
  j["volume"] = mc.volume;
  j["boundary_area"] = mc.boundary_area;
  j["boundary"] = {{"quads", mc.boundary_quads}, {"triangles", mc.boundary_triangles}};
  const auto& [lo, hi] = mc.bounding_box;
  j["bounding_box"] = {{"min", {lo.x, lo.y, lo.z}}, {"max", {hi.x, hi.y, hi.z}}, {"diagonal", kernel::distance(lo, hi)}};
  const double n_solid = static_cast<double>(mc.solids());
  j["hex_share"] = {{"count", n_solid > 0 ? static_cast<double>(mc.elements[0]) / n_solid : 0.0},
                    {"volume", mc.volume != 0 ? mc.hex_volume / mc.volume : 0.0}};
  json& props = j["properties"] = json::object();
  for (const auto& p : mc.properties) props[std::to_string(p.pid)] = {{"elements", p.elements}, {"volume", p.volume}};
  json& q = j["quality"] = json::object();
  for (const Distribution& d : dists) q[d.card][d.measure] = summary_json(d);
  if (mc.reference) {
    const auto& r = *mc.reference;
    j["reference"] = {{"file", args.ref},        {"triangles", r.triangles},
                      {"area", r.area},          {"volume", r.volume},
                      {"closed", r.closed},      {"max_distance", r.max_distance},
                      {"volume_relative_error", r.volume_error}, {"area_relative_error", r.area_error}};
  }
  json& notes = j["notes"] = json::array();
  for (const io::BdfIssue& n : deck.notes) notes.push_back(issue_text(n));
  json& t = j["timings_s"] = json::object();
  t["read"] = read_s;
  for (const auto& [name, s] : mc.timings_s) t[name] = s;
  t["quality"] = quality_s;
  return j;
}

void print_text(const CheckArgs& args, const io::BdfLenientDeck& deck, const hexmesh::MeshCheck& mc,
                const std::vector<Distribution>& dists) {
  std::string out = fmt::format("vtmesh check {}\n", args.deck);
  for (const auto& c : mc.checks) {
    out += fmt::format("  {:<26} {}", c.name, c.ok() ? "OK" : fmt::format("FAILED ({})", c.failures));
    if (!c.ok()) {
      out += ": " + c.summary;
      for (std::size_t i = 0; i < std::min<std::size_t>(2, c.examples.size()); ++i)
        out += fmt::format("\n  {:<26}   e.g. {}", "", c.examples[i]);
    }
    out += "\n";
  }
  for (const io::BdfIssue& n : deck.notes) out += fmt::format("  note: line {}: {}\n", n.line, n.cause);
  out += fmt::format("GRIDs {}, used {}; elements:", mc.nodes, mc.used_nodes);
  for (ElementType t : kTypes)
    if (mc.elements[static_cast<std::size_t>(t)] > 0)
      out += fmt::format(" {} {}", hexmesh::card_name(t), mc.elements[static_cast<std::size_t>(t)]);
  const double n_solid = static_cast<double>(mc.solids());
  out += fmt::format("\nvolume {:.6g}, boundary area {:.6g} ({} quads, {} triangles), hex share {:.4g} by count, {:.4g} by volume\n",
                     mc.volume, mc.boundary_area, mc.boundary_quads, mc.boundary_triangles,
                     n_solid > 0 ? static_cast<double>(mc.elements[0]) / n_solid : 0.0,
                     mc.volume != 0 ? mc.hex_volume / mc.volume : 0.0);
  const auto& [lo, hi] = mc.bounding_box;
  out += fmt::format("bounding box ({:.6g}, {:.6g}, {:.6g}) - ({:.6g}, {:.6g}, {:.6g}), tol {:.3g}; {} property ids\n",
                     lo.x, lo.y, lo.z, hi.x, hi.y, hi.z, mc.tol, mc.properties.size());
  for (const Distribution& d : dists)
    out += fmt::format("quality {} {} ({}): {}\n", d.card, d.measure, d.source, hexmesh::describe(d.summary));
  if (mc.reference) {
    const auto& r = *mc.reference;
    out += fmt::format("reference {}: {} triangles, area {:.6g}, volume {:.6g}{}, max distance {:.3g}\n", args.ref,
                       r.triangles, r.area, r.volume, r.closed ? "" : " (not closed)", r.max_distance);
  }
  std::string failed;
  for (const auto& c : mc.checks)
    if (!c.ok()) failed += (failed.empty() ? "" : ", ") + c.name;
  out += mc.valid() ? "verdict: VALID\n" : fmt::format("verdict: INVALID (failed: {})\n", failed);
  std::cout << out;
}

// The deck and the reference, or a message for exit code 2.
std::variant<Input, std::string> read_input(const CheckArgs& args) {
  Input in;
  try {
    in.deck = io::read_bdf_lenient(args.deck);
    if (!args.ref.empty()) in.reference = io::read_stl(args.ref);
  } catch (const InputError& e) {
    return std::string(e.what());
  } catch (const IoError& e) {
    return std::string(e.what());
  }
  return in;
}

}  // namespace

void add_check_command(CLI::App& app, CheckArgs& args, std::string& command) {
  auto* sub = app.add_subcommand("check", "verify a Nastran deck (hexes, wedges, pyramids, tets): exit 0 valid, 1 invalid, 2 unusable");
  sub->add_option("DECK", args.deck, "the bulk-data deck (.bdf)")->required();
  sub->add_option("--ref", args.ref, "a reference surface (STL, binary or ASCII): distance, volume and area checks");
  sub->add_option("--tol", args.tol, "coincidence tolerance (default 1e-6 x bounding-box diagonal)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--ref-tol", args.ref_tol, "distance tolerance to the reference (default: tol)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--vol-tol", args.vol_tol, "relative volume tolerance against the reference (default 1e-3)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--area-tol", args.area_tol, "relative area tolerance against the reference (default 1e-3)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--json", args.json, "also write every figure as JSON to this file");
  sub->callback([&command] { command = "check"; });
}

int run_check(const CheckArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  auto input = read_input(args);
  if (const auto* message = std::get_if<std::string>(&input)) {
    std::cerr << "vtmesh check: error: " << *message << "\n";
    return 2;
  }
  const Input& in = std::get<Input>(input);
  const double read_s = seconds_since(t0);
  std::vector<std::string> parse_errors;
  for (const io::BdfIssue& e : in.deck.errors) parse_errors.push_back(issue_text(e));
  const hexmesh::MeshCheckOptions options{args.tol, args.ref_tol, args.vol_tol, args.area_tol};
  const hexmesh::Mesh& mesh = in.deck.deck.mesh;
  const hexmesh::MeshCheck mc =
      in.reference ? hexmesh::check_mesh(mesh, parse_errors, options,
                                         hexmesh::ReferenceSurface{in.reference->points, in.reference->triangles})
                   : hexmesh::check_mesh(mesh, parse_errors, options);
  if (mc.solids() == 0) {
    std::cerr << fmt::format("vtmesh check: error: '{}' has no usable solid element (CHEXA, CPENTA, CPYRAM, CTETRA){}\n",
                             args.deck, parse_errors.empty() ? "" : "; first problem: " + parse_errors.front());
    return 2;
  }
  const auto tq = std::chrono::steady_clock::now();
  const std::vector<Distribution> dists = quality(mesh, mc);
  const double quality_s = seconds_since(tq);
  print_text(args, in.deck, mc, dists);
  if (!args.json.empty()) {
    const std::string text = report_json(args, in.deck, mc, dists, quality_s, read_s).dump(2) + "\n";
    io::write_text_atomically(args.json, text, "vtmesh check --json");
  }
  return mc.valid() ? 0 : 1;
}

}  // namespace vtm::app

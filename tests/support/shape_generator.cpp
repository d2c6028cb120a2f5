// SPDX-License-Identifier: AGPL-3.0-or-later
#include "tests/support/shape_generator.h"

#include <fmt/format.h>

#include <algorithm>

#include "kernel/error.h"
#include "tests/support/shape_layout.h"

namespace vtm::test {
namespace {

using shapes::Draw;
using shapes::Layout;

// The kinds drawn besides the plate, their weights, and the order they are placed in (walls
// before what stands against them, added features before the cuts that must spare them).
struct KindWeight {
  const char* kind;
  int weight;
};
constexpr KindWeight kDrawn[] = {
    {"wall", 16},       {"rib", 22},       {"stiffener", 5},      {"gusset", 8},
    {"boss", 10},       {"round_hole", 14}, {"rect_hole", 7},     {"top_pocket", 7},
    {"bottom_pocket", 7}, {"through_pocket", 5}, {"notch", 7},
};

std::vector<std::string> draw_kinds(Draw& d, int n) {
  std::vector<int> weights;
  for (const KindWeight& k : kDrawn) weights.push_back(k.weight);
  std::vector<std::size_t> picked;
  bool wall = false;
  for (int i = 0; i < n; ++i) {
    std::size_t k = d.weighted(weights);
    const std::string kind = kDrawn[k].kind;
    if ((kind == "stiffener" || kind == "gusset") && !wall) k = 0;  // needs a wall: becomes one
    wall = wall || k == 0;
    picked.push_back(k);
  }
  std::stable_sort(picked.begin(), picked.end());  // kDrawn's order is the placement order
  std::vector<std::string> kinds;
  for (std::size_t k : picked) kinds.emplace_back(kDrawn[k].kind);
  return kinds;
}

void place_kind(Layout& lay, Draw& d, shapes::PlateMask& mask, const std::string& kind) {
  if (kind == "wall" || kind == "rib") shapes::add_member(lay, d, kind == "wall");
  else if (kind == "stiffener") shapes::add_stiffener(lay, d);
  else if (kind == "gusset") shapes::add_gusset(lay, d);
  else if (kind == "boss") shapes::add_boss(lay, d, mask);
  else shapes::add_cut(lay, d, mask, kind);
}

void append(std::string& out, int depth, const std::string& line) { out += std::string(2 * depth, ' ') + line + "\n"; }

// `plate` and the plate cuts, the added features, the part's cuts, nested as needed.
std::string body(const RandomPart& p, int depth) {
  std::string out;
  const bool cut = !p.cuts.empty(), add = !p.added.empty(), plate_cut = !p.plate_cuts.empty();
  if (cut) append(out, depth++, "difference() {");
  if (add) append(out, depth++, "union() {");
  if (plate_cut) append(out, depth++, "difference() {");
  append(out, depth, fmt::format("cube([{}, {}, {}]);", shapes::num(p.length), shapes::num(p.width),
                                 shapes::num(p.thickness)));
  for (const PartFeature& f : p.plate_cuts) append(out, depth, f.scad + "  // " + f.kind);
  if (plate_cut) append(out, --depth, "}");
  for (const PartFeature& f : p.added) append(out, depth, f.scad + "  // " + f.kind);
  if (add) append(out, --depth, "}");
  for (const PartFeature& f : p.cuts) append(out, depth, f.scad + "  // " + f.kind);
  if (cut) append(out, --depth, "}");
  return out;
}

}  // namespace

std::string RandomPart::to_scad() const {
  std::vector<std::string> kinds;
  for (const auto* list : {&added, &plate_cuts, &cuts})
    for (const PartFeature& f : *list) kinds.push_back(f.kind);
  std::string out = fmt::format(
      "// vtmesh random part, seed {} (tests/support/shape_generator.h): plate {} x {} x {}, normal along {}\n"
      "// features: {}\n",
      seed, shapes::num(length), shapes::num(width), shapes::num(thickness), normal,
      kinds.empty() ? std::string("none") : fmt::format("{}", fmt::join(kinds, ", ")));
  // The plate's frame (u, v, w) is turned so that w lies along the normal.
  if (normal == 'x') out += "rotate([0, 90, 0])  // (u, v, w) -> (w, v, -u)\n";
  if (normal == 'y') out += "rotate([-90, 0, 0])  // (u, v, w) -> (u, w, -v)\n";
  return out + body(*this, 0);
}

RandomPart random_part(std::uint64_t seed, const ShapeOptions& options) {
  VTM_REQUIRE(options.max_features >= 1, "random_part: max_features must be >= 1");
  Draw d(seed);
  Layout lay;
  lay.L = d.real(30, 200), lay.W = d.real(30, 200), lay.T = d.real(2, 8);
  RandomPart& p = lay.part;
  p.seed = seed;
  p.normal = "zxy"[d.index(3)];
  p.length = lay.L, p.width = lay.W, p.thickness = lay.T;
  const int n = 1 + static_cast<int>(d.index(static_cast<std::uint64_t>(options.max_features)));
  lay.solids.push_back({false, false, 0, 0, 0, lay.L, lay.W, lay.T});
  shapes::PlateMask mask(lay.L, lay.W);
  for (const std::string& kind : draw_kinds(d, n)) place_kind(lay, d, mask, kind);
  shapes::tag_junctions(lay);
  p.tags.insert("plate");
  p.tags.insert(fmt::format("normal_{}", p.normal));
  return std::move(lay.part);
}

std::uint64_t campaign_seed(std::uint64_t base, std::uint64_t index) { return base * 1000003u + index; }

const std::vector<std::string>& feature_kinds() {
  static const std::vector<std::string> kinds = {
      "plate",          "wall",       "rib",       "stiffener",     "gusset",        "boss", "bored_boss",
      "round_hole",     "rect_hole",  "top_pocket", "bottom_pocket", "through_pocket", "notch"};
  return kinds;
}

const std::vector<std::string>& feature_relations() {
  static const std::vector<std::string> relations = {"apart",      "touching",   "overlapping",       "t_junction",
                                                     "x_junction", "l_junction", "rib_into_end_wall", "parallel_overlap"};
  return relations;
}

}  // namespace vtm::test

// SPDX-License-Identifier: AGPL-3.0-or-later
// hexmesh/cell_mesher.h's numbering and selection: the mesh of a re-mesh meets the frozen nodes
// of an earlier mesh under their ids and coordinates, and numbers everything else from the
// starts it is given; the default numbering is the mesh of before. A selection re-meshes some
// cells against the frozen face meshes of their neighbours and gives back their hexes of the
// whole mesh, conformal with the kept ones (the paper §5.3).
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <set>

#include "hexmesh/cell_mesher.h"
#include "hexmesh/mesh_check.h"
#include "hexmesh/node_registry.h"
#include "hexmesh/quality.h"
#include "kernel/build_model.h"
#include "kernel/error.h"
#include "reasoners/decompose.h"
#include "reasoners/recipe.h"
#include "tests/support/corpus.h"
#include "tests/support/vt_fixtures.h"
#include "vt/translator.h"

using namespace vtm;

namespace {

struct Meshed {
  kernel::Model model;
  vt::AnalysisTopology t;
  reasoners::Decomposition d;
  vt::MeshAttributes attributes;
};

Meshed decomposed(kernel::Model model, double size = 0) {
  Meshed m;
  m.model = std::move(model);
  m.t = vt::AnalysisTopology::from_design(m.model);
  m.d = reasoners::decompose(m.model, m.t, {});
  reasoners::RecipeOptions options;
  options.size = size;
  m.attributes = reasoners::make_recipe(m.model, m.t, m.d, options).value().attributes(m.d);
  return m;
}

Meshed decomposed_bracket() { return decomposed(kernel::build_model(test::kLBracketCsg, "l.csg").model); }

Meshed decomposed_corpus(const std::string& name, double size = 0) {
  for (const test::CorpusModel& cm : test::corpus())
    if (cm.name == name) return decomposed(test::build_corpus_model(cm), size);
  FAIL("no model " << name << " in models/");
  return {};
}

/// The faces of every swept cell: source, target, walls.
std::map<vt::ABodyId, std::vector<vt::AFaceId>> faces_of_cells(const vt::MeshAttributes& a) {
  std::map<vt::ABodyId, std::vector<vt::AFaceId>> out;
  for (const auto& s : a.sweeps) {
    auto& fs = out[s.cell];
    fs = s.walls;
    fs.push_back(s.source);
    fs.push_back(s.target);
  }
  return out;
}

std::set<vt::AVertexId> vertices_of(const vt::AnalysisTopology& t, vt::AFaceId f) {
  std::set<vt::AVertexId> out;
  for (const vt::ALoop& l : t.face(f).loops)
    for (const auto& oe : l.edges) out.insert({t.edge(oe.edge).start, t.edge(oe.edge).end});
  return out;
}

/// What an update hands the mesher to re-mesh `cells` of `full` (ids 1..n, 1..m): every face
/// mesh of the other cells that touches one of `cells` (shares a vertex with its faces) frozen,
/// the nodes of those faces frozen, new ids above the maxima.
struct Remesh {
  hexmesh::MeshNumbering numbering;
  hexmesh::MeshSelection selection;
};

Remesh remesh_of(const Meshed& m, const hexmesh::CellMeshes& full, const std::vector<vt::ABodyId>& cells) {
  const auto faces_of = faces_of_cells(m.attributes);
  const std::set<vt::ABodyId> chosen(cells.begin(), cells.end());
  std::set<vt::AVertexId> touched;
  std::set<vt::AFaceId> others;  // faces of cells that are not re-meshed
  for (const auto& [c, fs] : faces_of)
    for (vt::AFaceId f : fs) {
      if (chosen.count(c)) touched.merge(vertices_of(m.t, f));
      else others.insert(f);
    }
  Remesh r;
  std::set<std::uint32_t> frozen;
  for (const auto& [f, quads] : full.faces) {
    if (!others.count(f)) continue;
    const auto vs = vertices_of(m.t, f);
    if (std::none_of(vs.begin(), vs.end(), [&](vt::AVertexId v) { return touched.count(v) > 0; })) continue;
    r.selection.frozen.push_back({f, quads});
    for (const auto& q : quads) frozen.insert(q.begin(), q.end());
  }
  for (std::uint32_t id : frozen) r.numbering.frozen.push_back(full.volume.nodes[id - 1]);
  r.numbering.first_node = static_cast<std::uint32_t>(full.volume.nodes.size()) + 1;
  r.numbering.first_element = static_cast<std::uint32_t>(full.volume.elements.size()) + 1;
  r.selection.cells = cells;
  return r;
}

std::uint32_t property_of(const hexmesh::CellMeshes& cm, vt::ABodyId c) {
  const auto it = std::find(cm.cells.begin(), cm.cells.end(), c);
  REQUIRE(it != cm.cells.end());
  return static_cast<std::uint32_t>(it - cm.cells.begin()) + 1;
}

/// Re-meshes `cells` of m against the frozen faces around them and checks the result against
/// the mesh of the whole model: the same hexes (as point sets), the frozen nodes under their
/// ids, new ids above the maxima, and the kept and the new hexes conformal together.
void check_remesh(const Meshed& m, const vt::Translator& tr, const hexmesh::CellMeshes& full,
                  const std::vector<vt::ABodyId>& cells) {
  INFO("cells " << cells.front().value() << (cells.size() > 1 ? " and " + std::to_string(cells.back().value()) : ""));
  const Remesh r = remesh_of(m, full, cells);
  const hexmesh::CellMeshes part = hexmesh::mesh_cells(m.t, tr, m.attributes, r.numbering, r.selection).value();
  REQUIRE(part.cells.size() == cells.size());
  const std::uint32_t n = r.numbering.first_node - 1, e = r.numbering.first_element - 1;
  std::set<std::uint32_t> frozen;
  for (const auto& node : r.numbering.frozen) frozen.insert(node.id);
  std::set<vt::AFaceId> frozen_faces;
  for (const auto& ff : r.selection.frozen) frozen_faces.insert(ff.face);
  for (const auto& [f, quads] : part.faces) CHECK(!frozen_faces.count(f));  // frozen faces are not meshed again

  // Every node of the re-mesh at a node of the whole mesh (within 1e-9 of the model's size).
  const auto [lo, hi] = m.model.bounding_box();
  hexmesh::NodeRegistry old(1e-9 * kernel::distance(lo, hi));
  for (const auto& node : full.volume.nodes) REQUIRE(old.at(node.point) == node.id);
  std::map<std::uint32_t, std::uint32_t> to_old;
  for (const auto& node : part.volume.nodes) {
    const std::uint32_t o = old.at(node.point);
    if (o > n) {  // say how far off it is
      double off = 1e300;
      for (const auto& fn : full.volume.nodes) off = std::min(off, kernel::distance(fn.point, node.point));
      UNSCOPED_INFO("new node " << node.id << " at (" << node.point.x << ", " << node.point.y << ", " << node.point.z
                                << ") is " << off << " from the nearest node of the whole mesh");
    }
    REQUIRE(o <= n);  // no node where the whole mesh has none
    to_old[node.id] = o;
    if (frozen.count(o)) CHECK(node.id == o);   // a frozen node keeps its id ...
    else CHECK(node.id > n);                     // ... any other is new, above the maximum
    if (node.id <= n) CHECK(node.point == full.volume.nodes[node.id - 1].point);  // exactly where it was
  }
  // The same hexes, cell by cell, as sets of whole-mesh nodes.
  for (vt::ABodyId c : cells) {
    std::multiset<std::array<std::uint32_t, 8>> want, got;
    for (const auto& h : full.volume.elements)
      if (h.property == property_of(full, c)) {
        auto k = h.nodes;
        std::sort(k.begin(), k.end());
        want.insert(k);
      }
    for (const auto& h : part.volume.elements) {
      CHECK(h.id > e);
      if (h.property != property_of(part, c)) continue;
      std::array<std::uint32_t, 8> k{};
      for (int i = 0; i < 8; ++i) k[i] = to_old.at(h.nodes[i]);
      std::sort(k.begin(), k.end());
      got.insert(k);
    }
    CHECK(!want.empty());
    CHECK(got == want);
  }
  // The kept hexes and the new ones together: one conformal, valid mesh.
  hexmesh::Mesh united;
  united.nodes = full.volume.nodes;
  for (const auto& node : part.volume.nodes)
    if (node.id > n) united.nodes.push_back(node);
  std::set<std::uint32_t> remeshed;
  for (vt::ABodyId c : cells) remeshed.insert(property_of(full, c));
  for (const auto& h : full.volume.elements)
    if (!remeshed.count(h.property)) united.elements.push_back(h);
  for (const auto& h : part.volume.elements) united.elements.push_back(h);
  const hexmesh::MeshCheck mc = hexmesh::check_mesh(united, {});
  for (const auto& check : mc.checks) CHECK((check.ok() ? "" : check.summary) == std::string());
  CHECK(mc.solids() == full.volume.elements.size());
}

/// The message of the ContractError that f throws ("" if it throws none).
template <class F>
std::string contract_message(F f) {
  try {
    f();
  } catch (const ContractError& e) {
    return e.what();
  }
  return "";
}

/// Two cells with a face in common (the first pair in sweep order), if the model has one.
std::vector<vt::ABodyId> adjacent_pair(const vt::MeshAttributes& a) {
  const auto faces_of = faces_of_cells(a);
  for (auto i = faces_of.begin(); i != faces_of.end(); ++i)
    for (auto j = std::next(i); j != faces_of.end(); ++j)
      for (vt::AFaceId f : i->second)
        if (std::find(j->second.begin(), j->second.end(), f) != j->second.end()) return {i->first, j->first};
  return {};
}

}  // namespace

TEST_CASE("hexmesh/cell_mesher: frozen nodes keep their ids, the rest is numbered from the given starts", "[hexmesh][unit]") {
  const Meshed m = decomposed_bracket();
  const vt::Translator tr(m.model, m.t);
  const hexmesh::CellMeshes before = hexmesh::mesh_cells(m.t, tr, m.attributes).value();
  REQUIRE(before.faces.size() > 1);
  for (std::size_t i = 0; i < before.volume.nodes.size(); ++i) REQUIRE(before.volume.nodes[i].id == i + 1);
  for (std::size_t i = 0; i < before.volume.elements.size(); ++i) REQUIRE(before.volume.elements[i].id == i + 1);

  // Freeze the nodes of the first face mesh, under ids of another deck (old id + 10000).
  std::set<std::uint32_t> frozen_old;
  for (const auto& q : before.faces[0].second) frozen_old.insert(q.begin(), q.end());
  hexmesh::MeshNumbering numbering;
  for (std::uint32_t id : frozen_old) numbering.frozen.push_back({id + 10000, before.volume.nodes[id - 1].point});
  numbering.first_node = 50000;
  numbering.first_element = 70000;
  const hexmesh::CellMeshes after = hexmesh::mesh_cells(m.t, tr, m.attributes, numbering).value();

  // The same mesh under the new ids: frozen ones mapped, the others in their old order from 50000.
  std::map<std::uint32_t, std::uint32_t> expected;
  std::uint32_t next = 50000;
  for (const hexmesh::Node& n : before.volume.nodes) expected[n.id] = frozen_old.count(n.id) ? n.id + 10000 : next++;
  REQUIRE(after.volume.elements.size() == before.volume.elements.size());
  for (std::size_t i = 0; i < after.volume.elements.size(); ++i) {
    const auto& a = before.volume.elements[i];
    const auto& b = after.volume.elements[i];
    CHECK(b.id == 70000 + i);
    CHECK(b.property == a.property);
    for (int c = 0; c < 8; ++c) CHECK(b.nodes[c] == expected.at(a.nodes[c]));
  }
  REQUIRE(after.volume.nodes.size() == before.volume.nodes.size());
  for (std::size_t i = 0; i < after.volume.nodes.size(); ++i) {
    const hexmesh::Node& n = after.volume.nodes[i];
    if (i > 0) CHECK(after.volume.nodes[i - 1].id < n.id);  // ascending
    const std::uint32_t old = n.id >= 50000 ? 0 : n.id - 10000;
    if (old != 0) CHECK(n.point == before.volume.nodes[old - 1].point);  // a frozen node, exactly where it was
  }
  CHECK(after.faces.size() == before.faces.size());
  for (const auto& q : after.faces[0].second)
    for (std::uint32_t id : q) CHECK(id < 50000);  // the frozen face is made of frozen nodes only

  // The default numbering again: the mesh of before.
  CHECK(hexmesh::mesh_cells(m.t, tr, m.attributes).value().volume == before.volume);
}

TEST_CASE("hexmesh/cell_mesher: a frozen node at or above the first new id is refused", "[hexmesh][unit]") {
  const Meshed m = decomposed_bracket();
  const vt::Translator tr(m.model, m.t);
  hexmesh::MeshNumbering numbering;
  numbering.frozen = {{7, {0, 0, 0}}};
  numbering.first_node = 7;
  CHECK_THROWS_AS(hexmesh::mesh_cells(m.t, tr, m.attributes, numbering), ContractError);
  numbering.first_node = 8;
  numbering.frozen.push_back({6, {1, 0, 0}});  // out of order
  CHECK_THROWS_AS(hexmesh::mesh_cells(m.t, tr, m.attributes, numbering), ContractError);
}

TEST_CASE("hexmesh/cell_mesher: a cell re-meshed against its frozen neighbours is its part of the whole mesh",
          "[hexmesh][unit]") {
  for (const char* name : {"l_bracket", "box_stiffened", "rib", "plate_bosses"}) {
    INFO(name);
    const Meshed m = std::string(name) == "l_bracket" ? decomposed_bracket() : decomposed_corpus(name);
    const vt::Translator tr(m.model, m.t);
    const hexmesh::CellMeshes full = hexmesh::mesh_cells(m.t, tr, m.attributes).value();
    REQUIRE(full.cells.size() >= 2);
    // Every cell alone, then a pair of neighbours.
    for (const auto& s : m.attributes.sweeps) check_remesh(m, tr, full, {s.cell});
    const auto pair = adjacent_pair(m.attributes);
    REQUIRE(pair.size() == 2);
    check_remesh(m, tr, full, pair);
  }
}

TEST_CASE("hexmesh/cell_mesher: the selection meshes only what it is given", "[hexmesh][unit]") {
  const Meshed m = decomposed_bracket();
  const vt::Translator tr(m.model, m.t);
  const hexmesh::CellMeshes full = hexmesh::mesh_cells(m.t, tr, m.attributes).value();
  REQUIRE(full.cells.size() >= 2);
  const vt::ABodyId c = m.attributes.sweeps.back().cell;
  const Remesh r = remesh_of(m, full, {c});
  REQUIRE(!r.selection.frozen.empty());
  const hexmesh::CellMeshes part = hexmesh::mesh_cells(m.t, tr, m.attributes, r.numbering, r.selection).value();
  CHECK(part.cells == std::vector<vt::ABodyId>{c});
  CHECK(part.volume.elements.size() < full.volume.elements.size());
  for (const auto& h : part.volume.elements) CHECK(h.property == 1);
  // Only faces of c are meshed now.
  const auto faces_of = faces_of_cells(m.attributes);
  const auto& mine = faces_of.at(c);
  for (const auto& [f, quads] : part.faces) CHECK(std::find(mine.begin(), mine.end(), f) != mine.end());
  // Selected twice, or a cell no sweep meshes: refused.
  hexmesh::MeshSelection twice = r.selection;
  twice.cells.push_back(c);
  CHECK_THROWS_AS(hexmesh::mesh_cells(m.t, tr, m.attributes, r.numbering, twice), ContractError);
  hexmesh::MeshSelection unknown = r.selection;
  unknown.cells = {vt::ABodyId(static_cast<std::uint32_t>(m.t.body_count() + 5))};
  CHECK_THROWS_AS(hexmesh::mesh_cells(m.t, tr, m.attributes, r.numbering, unknown), ContractError);
}

TEST_CASE("hexmesh/cell_mesher: a frozen face whose edge lacks nodes, or with a node that is not frozen, is refused",
          "[hexmesh][unit]") {
  const Meshed m = decomposed_bracket();
  const vt::Translator tr(m.model, m.t);
  const hexmesh::CellMeshes full = hexmesh::mesh_cells(m.t, tr, m.attributes).value();
  const Remesh r = remesh_of(m, full, {m.attributes.sweeps.front().cell});
  REQUIRE(!r.selection.frozen.empty());
  // The recipe gives an edge of a frozen face one division more than its frozen nodes make.
  const vt::AFaceId f = r.selection.frozen.front().face;
  const vt::AEdgeId edge = m.t.face(f).loops.front().edges.front().edge;
  vt::MeshAttributes changed = m.attributes;
  ++changed.edge_divisions.at(edge.value());
  const std::string where = "frozen face " + std::to_string(f.value()) + ", edge " + std::to_string(edge.value());
  const std::string lacking = contract_message([&] { (void)hexmesh::mesh_cells(m.t, tr, changed, r.numbering, r.selection); });
  CHECK_THAT(lacking, Catch::Matchers::Contains(where) && Catch::Matchers::Contains("divisions"));
  // A quad over a node id the numbering does not freeze.
  hexmesh::MeshSelection stray = r.selection;
  stray.frozen.front().quads.front()[0] = r.numbering.first_node + 7;
  const std::string not_frozen = contract_message([&] { (void)hexmesh::mesh_cells(m.t, tr, m.attributes, r.numbering, stray); });
  CHECK_THAT(not_frozen, Catch::Matchers::Contains("frozen face " + std::to_string(f.value())) &&
                             Catch::Matchers::Contains("not a frozen node"));
}

TEST_CASE("hexmesh/cell_mesher: a cell meets its frozen neighbours' nodes where the planning would put them elsewhere",
          "[hexmesh][unit]") {
  // The recipe of the update gives a kept neighbour other bands (same layer count, other
  // heights): the edges climbing that neighbour are planned elsewhere now, but a re-meshed
  // cell must meet the nodes its frozen faces have.
  const Meshed m = decomposed_bracket();
  const vt::Translator tr(m.model, m.t);
  const hexmesh::CellMeshes full = hexmesh::mesh_cells(m.t, tr, m.attributes).value();
  std::size_t tried = 0;
  for (const auto& s : m.attributes.sweeps)
    for (const auto& o : m.attributes.sweeps) {
      if (o.cell == s.cell) continue;
      vt::MeshAttributes changed = m.attributes;
      std::vector<vt::Band> bands;
      for (const vt::Band& b : changed.bands)
        if (b.cell == o.cell && b.layers >= 2 && bands.size() == 0) {  // split o's first band unevenly
          const double cut = b.from + (b.to - b.from) * 0.6 / b.layers;
          bands.push_back({b.cell, b.from, cut, 1});
          bands.push_back({b.cell, cut, b.to, b.layers - 1});
        } else bands.push_back(b);
      if (bands.size() == changed.bands.size()) continue;
      changed.bands = bands;
      ++tried;
      INFO("cell " << s.cell.value() << " re-meshed, neighbour " << o.cell.value() << " with other bands");
      const Remesh r = remesh_of(m, full, {s.cell});
      const hexmesh::CellMeshes part = hexmesh::mesh_cells(m.t, tr, changed, r.numbering, r.selection).value();
      hexmesh::Mesh united;
      united.nodes = full.volume.nodes;
      for (const auto& node : part.volume.nodes)
        if (node.id > full.volume.nodes.size()) united.nodes.push_back(node);
      const std::uint32_t pid = property_of(full, s.cell);
      for (const auto& h : full.volume.elements)
        if (h.property != pid) united.elements.push_back(h);
      for (const auto& h : part.volume.elements) united.elements.push_back(h);
      const hexmesh::MeshCheck mc = hexmesh::check_mesh(united, {});
      for (const auto& check : mc.checks) CHECK((check.ok() ? "" : check.summary) == std::string());
    }
  CHECK(tried > 0);
}

// A measurement, not a check (hidden; run `hexmesh_tests "[cell_mesher_bench]"`): the time of
// meshing every cell against that of one cell re-meshed against its frozen neighbours.
TEST_CASE("hexmesh/cell_mesher: time of a whole mesh and of one cell", "[.][cell_mesher_bench]") {
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); };
  for (const auto& [name, size] : {std::pair{"box_stiffened", 0.0}, std::pair{"box_stiffened", 1.0}, std::pair{"rib", 0.0},
                                   std::pair{"rib", 1.5}}) {
    const Meshed m = decomposed_corpus(name, size);
    const vt::Translator tr(m.model, m.t);
    auto t0 = Clock::now();
    const hexmesh::CellMeshes full = hexmesh::mesh_cells(m.t, tr, m.attributes).value();
    const double whole = ms(t0);
    std::vector<std::pair<double, std::size_t>> one;  // ms, hexes
    for (const auto& s : m.attributes.sweeps) {
      const Remesh r = remesh_of(m, full, {s.cell});
      t0 = Clock::now();
      const auto part = hexmesh::mesh_cells(m.t, tr, m.attributes, r.numbering, r.selection).value();
      one.push_back({ms(t0), part.volume.elements.size()});
    }
    std::sort(one.begin(), one.end());
    std::cout << name << " size " << (size > 0 ? std::to_string(size) : std::string("default")) << ": " << full.cells.size()
              << " cells, " << full.volume.elements.size() << " hexes in " << whole << " ms; one cell: min "
              << one.front().first << " ms (" << one.front().second << " hexes), median " << one[one.size() / 2].first
              << " ms (" << one[one.size() / 2].second << "), max " << one.back().first << " ms (" << one.back().second
              << ")\n";
  }
  SUCCEED();
}

namespace {

/// Every check of hexmesh::check_mesh passes on m.
void require_checked(const hexmesh::Mesh& m) {
  const hexmesh::MeshCheck mc = hexmesh::check_mesh(m, {});
  for (const auto& check : mc.checks) CHECK((check.ok() ? "" : check.summary) == std::string());
}

/// The sum of the elements' signed volumes.
double mesh_volume(const hexmesh::Mesh& m) {
  std::map<std::uint32_t, kernel::Vec3> point;
  for (const hexmesh::Node& n : m.nodes) point[n.id] = n.point;
  double volume = 0;
  for (const hexmesh::Element& e : m.elements) {
    std::vector<kernel::Vec3> c;
    for (int i = 0; i < hexmesh::node_count(e.type); ++i) c.push_back(point.at(e.nodes[i]));
    volume += hexmesh::signed_volume(e.type, c);
  }
  return volume;
}

// A square pyramid (base 20 x 20, height 15) on a 60 x 40 x 5 plate: the plate's sheet and the
// column under the pyramid (cut at the plate's top by the layers reasoner) are swept, the
// pyramid is left residual.
constexpr const char* kPlatePyramidCsg = R"(union() {
  cube(size = [60, 40, 5], center = false);
  multmatrix([[1, 0, 0, 20], [0, 1, 0, 10], [0, 0, 1, 5], [0, 0, 0, 1]]) {
    polyhedron(points = [[0, 0, 0], [20, 0, 0], [20, 20, 0], [0, 20, 0], [10, 10, 15]],
               faces = [[0, 4, 1], [1, 4, 2], [2, 4, 3], [3, 4, 0], [0, 1, 2, 3]], convexity = 1);
  }
})";

}  // namespace

TEST_CASE("hexmesh/cell_mesher: a residual cell gets pyramids on its hex quads and tets inside (§3.5)", "[hexmesh][unit]") {
  const Meshed m = decomposed(kernel::build_model(kPlatePyramidCsg, "plate_pyramid.csg").model, 2.5);
  REQUIRE(m.attributes.residual.size() == 1);
  REQUIRE(m.attributes.sweeps.size() == 2);
  const vt::Translator tr(m.model, m.t);
  const auto meshed = hexmesh::mesh_cells(m.t, tr, m.attributes);
  REQUIRE(meshed.has_value());
  const hexmesh::CellMeshes& cm = meshed.value();
  REQUIRE(cm.cells == std::vector<vt::ABodyId>{m.attributes.sweeps[0].cell, m.attributes.sweeps[1].cell,
                                               m.attributes.residual[0]});
  // One pyramid on every quad of the faces the residual shares with the swept cell.
  std::size_t shared_quads = 0;
  const vt::ABody& residual = m.t.body(m.attributes.residual[0]);
  for (const auto& [f, quads] : cm.faces)
    for (const vt::AOrientedFace& of : residual.faces)
      if (of.face == f) shared_quads += quads.size();
  std::map<hexmesh::ElementType, std::size_t> count;
  for (const hexmesh::Element& e : cm.volume.elements) {
    ++count[e.type];
    CHECK((e.type == hexmesh::ElementType::Hex8) == (e.property <= 2u));
  }
  CHECK(shared_quads > 0);
  CHECK(count[hexmesh::ElementType::Pyramid5] == shared_quads);
  CHECK(count[hexmesh::ElementType::Tet4] > 0);
  for (double sj : cm.scaled_jacobian) CHECK(sj > 0);
  // Hexes, pyramids and tets together: conformal, closed, and the part's volume.
  require_checked(cm.volume);
  CHECK(mesh_volume(cm.volume) == Approx(60 * 40 * 5 + 20 * 20 * 15 / 3.0).epsilon(1e-9));
  // Deterministic.
  CHECK(hexmesh::mesh_cells(m.t, tr, m.attributes).value().volume == cm.volume);
}

TEST_CASE("hexmesh/cell_mesher: a ball, one residual cell bounded by one curved face, is tets on its facets", "[hexmesh][unit]") {
  const Meshed m = decomposed(kernel::build_model(R"(sphere(r = 10, $fn = 16);)", "ball.csg").model, 2.5);
  REQUIRE(m.attributes.residual.size() == 1);
  REQUIRE(m.attributes.sweeps.empty());
  const vt::Translator tr(m.model, m.t);
  const auto meshed = hexmesh::mesh_cells(m.t, tr, m.attributes);
  REQUIRE(meshed.has_value());
  const hexmesh::CellMeshes& cm = meshed.value();
  require_checked(cm.volume);
  for (const hexmesh::Element& e : cm.volume.elements) CHECK(e.type == hexmesh::ElementType::Tet4);
  const double volume = mesh_volume(cm.volume);
  // The facets' volume: the model's (its triangles about the origin).
  double model_volume = 0;
  for (const auto& t : m.model.triangles())
    model_volume += kernel::dot(m.model.points()[t.v[0]], kernel::cross(m.model.points()[t.v[1]], m.model.points()[t.v[2]])) / 6;
  CHECK(volume == Approx(model_volume).epsilon(1e-9));
}

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "hexmesh/mesh_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <future>
#include <limits>
#include <map>
#include <span>

#include "hexmesh/boundary_faces.h"
#include "hexmesh/coincidence.h"
#include "hexmesh/mesh_check_tables.h"
#include "hexmesh/reference_check.h"
#include "kernel/error.h"

namespace vtm::hexmesh {
namespace {

using detail::fail;
using kernel::Vec3;
constexpr std::uint32_t kMissing = std::numeric_limits<std::uint32_t>::max();

bool is_solid(ElementType t) { return t != ElementType::Quad4 && t != ElementType::Tri3; }

// Row of a GRID id: a dense table when the ids are compact, else a binary search.
class RowIndex {
 public:
  explicit RowIndex(const std::vector<std::uint32_t>& ids) : ids_(ids) {
    const std::uint64_t max_id = ids.empty() ? 0 : ids.back();
    if (max_id <= 8 * std::uint64_t{ids.size()} + 1024) {
      dense_.assign(max_id + 1, kMissing);
      for (std::uint32_t r = 0; r < ids.size(); ++r) dense_[ids[r]] = r;
    }
  }
  std::uint32_t find(std::uint32_t id) const {
    if (!dense_.empty() || ids_.empty()) return id < dense_.size() ? dense_[id] : kMissing;
    const auto it = std::lower_bound(ids_.begin(), ids_.end(), id);
    return it != ids_.end() && *it == id ? static_cast<std::uint32_t>(it - ids_.begin()) : kMissing;
  }

 private:
  const std::vector<std::uint32_t>& ids_;
  std::vector<std::uint32_t> dense_;
};

class Checker {
 public:
  Checker(const std::vector<Node>& nodes, const std::vector<Element>& elements, const MeshCheckOptions& options,
          const ReferenceSurface* reference)
      : nodes_in_(nodes), elements_(elements), options_(options), reference_(reference) {}
  MeshCheck run(const std::vector<std::string>& parse_errors);

 private:
  template <class F>
  void stage(const char* name, F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    out_.timings_s.emplace_back(name, seconds_since(t0));
  }
  static double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  void reference();
  void parse(const std::vector<std::string>& errors);
  void ids();
  void references();
  void extent();
  void validity();
  void faces();
  void add(CheckResult r) { out_.checks.push_back(std::move(r)); }

  const std::vector<Node>& nodes_in_;
  const std::vector<Element>& elements_;
  MeshCheckOptions options_;
  const ReferenceSurface* reference_;
  MeshCheck out_;
  detail::NodeTable nodes_;
  detail::Solids solids_;
  std::vector<char> used_;
  std::vector<double> volumes_;
  std::vector<detail::BoundaryFace> boundary_;
  // The results of the stages, added to out_.checks in the report's order at the end.
  CheckResult element_check_, node_check_, face_on_face_;
  std::vector<CheckResult> face_checks_, reference_checks_;
  std::array<double, 3> seconds_{};  // elements, nodes, reference (second thread)
};

void Checker::parse(const std::vector<std::string>& errors) {
  CheckResult r{"parse", 0, "", {}};
  for (const std::string& e : errors) fail(r, [&] { return e; });
  r.summary = fmt::format("{} unreadable card(s)/line(s)", r.failures);
  add(std::move(r));
}

void Checker::ids() {
  CheckResult grids{"duplicate_grid_ids", 0, "", {}};
  const auto& nodes = nodes_in_;
  out_.nodes = nodes.size();
  nodes_.id.reserve(nodes.size());
  nodes_.xyz.reserve(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    VTM_REQUIRE(i == 0 || nodes[i - 1].id <= nodes[i].id, "check_mesh: nodes not sorted by id");
    if (i > 0 && nodes[i - 1].id == nodes[i].id) {
      if (i < 2 || nodes[i - 2].id != nodes[i].id)
        fail(grids, [&] { return fmt::format("GRID {}", nodes[i].id); });
      continue;  // the first definition is used
    }
    nodes_.id.push_back(nodes[i].id);
    nodes_.xyz.push_back(nodes[i].point);
  }
  grids.summary = fmt::format("{} GRID id(s) defined more than once (the first card is used)", grids.failures);
  CheckResult elements{"duplicate_element_ids", 0, "", {}};
  const auto& es = elements_;
  for (std::size_t i = 1; i < es.size(); ++i) {
    VTM_REQUIRE(es[i - 1].id <= es[i].id, "check_mesh: elements not sorted by id");
    if (es[i - 1].id == es[i].id && (i < 2 || es[i - 2].id != es[i].id))
      fail(elements, [&] { return fmt::format("{} {}", card_name(es[i].type), es[i].id); });
  }
  elements.summary = fmt::format("{} element id(s) used by more than one element card", elements.failures);
  add(std::move(grids));
  add(std::move(elements));
}

void Checker::references() {
  const RowIndex index(nodes_.id);
  used_.assign(nodes_.id.size(), 0);
  CheckResult missing{"node_references", 0, "", {}}, repeated{"repeated_nodes", 0, "", {}};
  std::vector<std::uint32_t> undefined;
  solids_.type.reserve(elements_.size());
  solids_.eid.reserve(elements_.size());
  solids_.pid.reserve(elements_.size());
  solids_.rows.reserve(8 * elements_.size());
  for (const Element& e : elements_) {
    const int n = node_count(e.type);
    std::array<std::uint32_t, 8> rows{};
    std::uint32_t absent = 0;
    for (int k = 0; k < n; ++k) {
      rows[k] = index.find(e.nodes[k]);
      if (rows[k] == kMissing) {
        if (absent == 0) absent = e.nodes[k];
        undefined.push_back(e.nodes[k]);
      } else {
        used_[rows[k]] = 1;
      }
    }
    bool twice = false;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) twice = twice || e.nodes[a] == e.nodes[b];
    if (twice)
      fail(repeated, [&] { return fmt::format("{} {} (PID {})", card_name(e.type), e.id, e.property); });
    if (absent != 0) {
      fail(missing, [&] { return fmt::format("{} {} (PID {}) -> GRID {}", card_name(e.type), e.id, e.property, absent); });
      continue;
    }
    ++out_.elements[static_cast<std::size_t>(e.type)];
    if (!is_solid(e.type)) continue;
    solids_.type.push_back(e.type);
    solids_.eid.push_back(e.id);
    solids_.pid.push_back(e.property);
    solids_.rows.insert(solids_.rows.end(), rows.begin(), rows.end());
  }
  std::sort(undefined.begin(), undefined.end());
  undefined.erase(std::unique(undefined.begin(), undefined.end()), undefined.end());
  missing.summary = fmt::format("{} element(s) reference {} undefined GRID id(s); they are left out of the geometric checks",
                                missing.failures, undefined.size());
  repeated.summary = fmt::format("{} element(s) list the same GRID more than once", repeated.failures);
  add(std::move(missing));
  add(std::move(repeated));
  out_.used_nodes = static_cast<std::size_t>(std::count(used_.begin(), used_.end(), 1));
}

void Checker::extent() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for (std::size_t r = 0; r < used_.size(); ++r)
    if (used_[r]) {
      const Vec3 p = nodes_.xyz[r];
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  if (out_.used_nodes == 0) lo = hi = Vec3{};
  out_.bounding_box = {lo, hi};
  out_.tol = options_.tol > 0 ? options_.tol : 1e-6 * kernel::distance(lo, hi);
}

void Checker::validity() {
  CheckResult r{"element_validity", 0, "", {}};
  std::array<std::size_t, 4> bad_by_type{};
  std::vector<double> hex_sj;
  std::map<std::uint32_t, PropertyFigures> pids;
  volumes_.resize(solids_.size());
  for (std::size_t s = 0; s < solids_.size(); ++s) {
    const ElementType t = solids_.type[s];
    std::array<Vec3, 8> p;
    for (int k = 0; k < node_count(t); ++k) p[k] = nodes_.xyz[solids_.nodes(s)[k]];
    const std::span<const Vec3> pts(p.data(), static_cast<std::size_t>(node_count(t)));
    const CornerSigns signs = corner_signs(t, pts);
    if (signs.nonpositive > 0) {
      ++bad_by_type[static_cast<std::size_t>(t)];
      const auto example = [&] {
        return signs.negative == signs.corners ? solids_.label(s) + " (inverted)"
                                               : fmt::format("{} ({} bad corners)", solids_.label(s), signs.nonpositive);
      };
      fail(r, example, [&] {
        CheckSite site{{solids_.eid[s]}, {{}}, {}};
        for (const Vec3& q : pts) site.point = site.point + q / static_cast<double>(pts.size());
        for (int k = 0; k < node_count(t); ++k) site.grids[0].push_back(nodes_.id[solids_.nodes(s)[k]]);
        return site;
      });
    }
    if (t == ElementType::Hex8) hex_sj.push_back(scaled_jacobian(t, pts));
    volumes_[s] = signed_volume(t, pts);
    out_.volume += volumes_[s];
    if (t == ElementType::Hex8) out_.hex_volume += volumes_[s];
    PropertyFigures& f = pids[solids_.pid[s]];
    ++f.elements;
    f.volume += volumes_[s];
  }
  for (const Element& e : elements_)
    if (!is_solid(e.type)) ++pids[e.property].elements;  // shells: counted, no volume
  for (auto& [pid, f] : pids) {
    f.pid = pid;
    out_.properties.push_back(f);
  }
  r.summary = fmt::format("{} element(s) with a non-positive corner Jacobian (CHEXA {}, CPENTA {}, CPYRAM {}, CTETRA {})",
                          r.failures, bad_by_type[0], bad_by_type[1], bad_by_type[2], bad_by_type[3]);
  element_check_ = std::move(r);
  out_.hex_scaled_jacobian = summarize(std::move(hex_sj));
}

void Checker::faces() {
  detail::FaceMatch m = detail::match_faces(solids_, nodes_);
  boundary_ = std::move(m.boundary);
  face_checks_.push_back(std::move(m.multiplicity));
  face_checks_.push_back(std::move(m.orientation));
  face_checks_.push_back(detail::boundary_manifold(boundary_, solids_, nodes_));
  face_checks_.push_back(detail::quad_tri_conformity(boundary_, solids_, nodes_));
  for (const detail::BoundaryFace& f : boundary_) {
    out_.boundary_area += detail::area(f, nodes_);
    ++(f.size == 4 ? out_.boundary_quads : out_.boundary_triangles);
  }
}

void Checker::reference() {
  const double ref_tol = options_.ref_tol > 0 ? options_.ref_tol : out_.tol;
  detail::ReferenceCheck rc = detail::check_reference(*reference_, boundary_, solids_, nodes_,
                                                      {ref_tol, options_.vol_tol, options_.area_tol}, out_.volume,
                                                      out_.boundary_area);
  reference_checks_ = std::move(rc.checks);
  out_.reference = rc.figures;
}

MeshCheck Checker::run(const std::vector<std::string>& parse_errors) {
  const auto t0 = std::chrono::steady_clock::now();
  parse(parse_errors);
  stage("ids", [&] { ids(); references(); extent(); });
  // Two threads, a fixed partition of the stages, each writing only its own members:
  //   second: coincident_nodes (GRIDs and used marks), element checks (solids), then, once
  //           the boundary is known, the reference checks (boundary, boundary_area, volume);
  //   this:   face matching and the boundary checks, then coincident_boundary_faces.
  // The results are added in the report's order whichever finishes first: same result.
  std::promise<void> boundary_known;
  std::shared_future<void> boundary = boundary_known.get_future().share();
  std::future<void> second = std::async(std::launch::async, [this, boundary] {
    const auto t1 = std::chrono::steady_clock::now();
    node_check_ = detail::coincident_nodes(nodes_, used_, out_.tol);
    const auto t2 = std::chrono::steady_clock::now();
    validity();
    seconds_[0] = seconds_since(t2);
    seconds_[1] = std::chrono::duration<double>(t2 - t1).count();
    boundary.get();
    const auto t3 = std::chrono::steady_clock::now();
    if (reference_) reference();
    seconds_[2] = seconds_since(t3);
  });
  double faces_s = 0, face_on_face_s = 0;
  try {
    const auto t1 = std::chrono::steady_clock::now();
    faces();
    faces_s = seconds_since(t1);
    boundary_known.set_value();
    const auto t2 = std::chrono::steady_clock::now();
    face_on_face_ = detail::coincident_boundary_faces(boundary_, solids_, nodes_, out_.tol);
    face_on_face_s = seconds_since(t2);
  } catch (...) {
    try {
      boundary_known.set_exception(std::current_exception());
    } catch (const std::future_error&) {  // already set: faces() had finished
    }
    second.wait();
    throw;
  }
  second.get();
  add(std::move(element_check_));
  for (CheckResult& c : face_checks_) add(std::move(c));
  add(std::move(node_check_));
  add(std::move(face_on_face_));
  for (CheckResult& c : reference_checks_) add(std::move(c));
  out_.timings_s.insert(out_.timings_s.end(), {{"elements", seconds_[0]}, {"faces", faces_s}, {"nodes", seconds_[1]},
                                               {"face_on_face", face_on_face_s}});
  if (reference_) out_.timings_s.emplace_back("reference", seconds_[2]);
  out_.timings_s.emplace_back("checks", seconds_since(t0));
  return std::move(out_);
}

}  // namespace

bool MeshCheck::valid() const {
  return std::all_of(checks.begin(), checks.end(), [](const CheckResult& c) { return c.ok(); });
}

const CheckResult& MeshCheck::check(const std::string& name) const {
  for (const CheckResult& c : checks)
    if (c.name == name) return c;
  throw ContractError("MeshCheck::check: no check named " + name);
}

std::size_t MeshCheck::solids() const { return elements[0] + elements[1] + elements[2] + elements[3]; }

MeshCheck check_mesh(const Mesh& mesh, const std::vector<std::string>& parse_errors, const MeshCheckOptions& options) {
  return Checker(mesh.nodes, mesh.elements, options, nullptr).run(parse_errors);
}

MeshCheck check_mesh(const Mesh& mesh, const std::vector<std::string>& parse_errors, const MeshCheckOptions& options,
                     const ReferenceSurface& reference) {
  return Checker(mesh.nodes, mesh.elements, options, &reference).run(parse_errors);
}

MeshCheck check_mesh(const std::vector<Node>& nodes, const std::vector<Element>& elements,
                     const MeshCheckOptions& options, const ReferenceSurface& reference) {
  return Checker(nodes, elements, options, &reference).run({});
}

}  // namespace vtm::hexmesh

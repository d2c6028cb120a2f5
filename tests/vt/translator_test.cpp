// SPDX-License-Identifier: AGPL-3.0-or-later
// The translator's edge twins across a translation (Translator::translated_edges): the edges
// of a sweep's target that its source's edges move onto, when the two ends' polylines trace
// one curve through different points, and for closed edges, whose ends tell no sense.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "kernel/model.h"
#include "vt/analysis_topology.h"
#include "vt/translator.h"

using namespace vtm;
using namespace vtm::vt;
using kernel::Vec3;

namespace {

/// Points of a half-hexagon of radius r round the origin at height z, from (r, 0) to (-r, 0).
std::vector<Vec3> half_hexagon(double z, double r = 1) {
  std::vector<Vec3> out;
  for (int k = 0; k <= 3; ++k) {
    const double a = k * std::numbers::pi / 3;
    out.push_back({r * std::cos(a), r * std::sin(a), z});
  }
  return out;
}

/// A full hexagon (closed: first point repeated), counter-clockwise, or clockwise.
std::vector<Vec3> hexagon(double z, bool ccw) {
  std::vector<Vec3> out;
  for (int k = 0; k <= 6; ++k) {
    const double a = (ccw ? 1 : -1) * k * std::numbers::pi / 3;
    out.push_back({3 + std::cos(a), std::sin(a), z});
  }
  return out;
}

struct Ends {
  AnalysisTopology t;
  AFaceId bottom{0}, top{1};
  AEdgeId chord0{0}, arc0{1}, ring0{2}, chord1{3}, arc1{4}, ring1{5};
};

/// Two half-disks, at z = 0 and z = 1, each a chord and an arc between the same two vertices
/// (so the ends alone cannot tell the chord's image from the arc's), each with a hexagonal
/// hole of one closed edge, the top's running the other way. The top arc passes through one
/// more point than the bottom arc and cuts a corner of it by `cut`.
Ends half_disks(double cut) {
  AnalysisTopology::Parts p;
  for (double z : {0.0, 1.0})
    for (Vec3 v : {Vec3{1, 0, z}, Vec3{-1, 0, z}, Vec3{4, 0, z}}) {
      AVertex a;
      a.point = v;
      p.vertices.push_back(a);
    }
  auto edge = [&](std::uint32_t from, std::uint32_t to, std::vector<Vec3> poly) {
    AEdge e;
    e.start = AVertexId(from), e.end = AVertexId(to), e.polyline = std::move(poly);
    p.edges.push_back(e);
  };
  auto arc1 = half_hexagon(1);
  const Vec3 corner = arc1[1];
  arc1[1] = corner + cut * (arc1[2] - corner);                 // a point just past the corner
  arc1.insert(arc1.begin() + 1, arc1[0] + 0.5 * (arc1[1] - arc1[0]));  // and one more on the way
  edge(1, 0, {{-1, 0, 0}, {1, 0, 0}});
  edge(0, 1, half_hexagon(0));
  edge(2, 2, hexagon(0, true));
  edge(4, 3, {{-1, 0, 1}, {1, 0, 1}});
  edge(3, 4, arc1);
  edge(5, 5, hexagon(1, false));
  for (std::uint32_t e0 : {0u, 3u}) {
    AFace f;
    f.loops = {ALoop{{{AEdgeId(e0)}, {AEdgeId(e0 + 1)}}}, ALoop{{{AEdgeId(e0 + 2)}}}};
    f.surface = kernel::Plane{{0, 0, e0 == 0 ? 0.0 : 1.0}, {0, 0, 1}};
    p.faces.push_back(f);
  }
  return {AnalysisTopology::from_parts(std::move(p))};
}

}  // namespace

TEST_CASE("vt/translator: the arc whose top polyline cuts a corner is still the bottom arc's twin", "[vt][unit]") {
  const kernel::Model design;
  for (double cut : {0.0, 1e-5, 1e-4}) {
    INFO("the top arc cuts the corner by " << cut);
    const Ends e = half_disks(cut);
    const Translator tr(design, e.t);
    // The midpoints of the two arcs differ by far more than the tolerance once a corner is cut.
    if (cut > 0) CHECK(kernel::distance(tr.edge_midpoint(e.arc0) + Vec3{0, 0, 1}, tr.edge_midpoint(e.arc1)) > 1e-7);
    const auto twins = tr.translated_edges(e.bottom, e.top, {0, 0, 1}, 1e-9);
    REQUIRE(twins.size() == 3);
    CHECK(twins[0].edge == e.chord0);
    CHECK(twins[0].image == e.chord1);  // not the arc between the same two vertices
    CHECK(twins[0].same_sense);
    CHECK(twins[1].edge == e.arc0);
    CHECK(twins[1].image == e.arc1);
    CHECK(twins[1].same_sense);
    CHECK(twins[2].edge == e.ring0);
    CHECK(twins[2].image == e.ring1);
    CHECK_FALSE(twins[2].same_sense);  // the top ring runs the other way round
  }
}

TEST_CASE("vt/translator: edges that are not the images under the shift have no twin", "[vt][unit]") {
  const kernel::Model design;
  const Ends e = half_disks(0);
  const Translator tr(design, e.t);
  CHECK(tr.translated_edges(e.bottom, e.top, {0, 0, 1.001}, 1e-9).empty());
  CHECK(tr.translated_edges(e.bottom, e.top, {0.01, 0, 1}, 1e-9).empty());
  // A corner cut by a tenth of the arc's length is another curve.
  const Ends far = half_disks(0.3);
  const Translator tf(design, far.t);
  const auto twins = tf.translated_edges(far.bottom, far.top, {0, 0, 1}, 1e-9);
  REQUIRE(twins.size() == 2);
  CHECK(twins[0].image == far.chord1);
  CHECK(twins[1].image == far.ring1);
}

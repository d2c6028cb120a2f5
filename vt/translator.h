// SPDX-License-Identifier: AGPL-3.0-or-later
/// The VT translator (paper §3.2, §3.3): geometric queries on ANALYSIS entities, answered
/// from their hosts in the design model plus the virtual geometry of parasite entities, so
/// that reasoners never look at the design model directly and can run one after another on
/// a model that is already virtually decomposed.
///
/// Limitations: areas, centroids and containment of split faces are exact for planar faces
/// (from their loops); a curved face reports its design face's attributes while it is
/// unsplit, and the polygon of its loops once split.
#pragma once

#include <vector>

#include "kernel/model.h"
#include "vt/analysis_topology.h"

namespace vtm::vt {

class Translator {
 public:
  /// Both must outlive the translator.
  Translator(const kernel::Model& design, const AnalysisTopology& analysis) : design_(design), t_(analysis) {}
  /// The design model the analysis entities are translated onto.
  const kernel::Model& design() const { return design_; }

  kernel::Vec3 point(AVertexId v) const { return t_.vertex(v).point; }
  double edge_length(AEdgeId e) const;
  kernel::Vec3 edge_midpoint(AEdgeId e) const;                 // at half the arc length
  /// The point at arc-length fraction s in [0, 1] along the edge.
  kernel::Vec3 edge_point(AEdgeId e, double s) const;

  /// One closed ring of points per loop of f, in loop order (first point not repeated).
  std::vector<std::vector<kernel::Vec3>> face_rings(AFaceId f) const;
  /// Unit normal pointing out of the face's cells[0] body (from its loops and surface).
  kernel::Vec3 face_normal(AFaceId f, kernel::Vec3 near) const;
  double face_area(AFaceId f) const;
  kernel::Vec3 face_centroid(AFaceId f) const;
  /// Whether p (on the face's surface) lies inside the face: planar faces only.
  bool face_contains(AFaceId f, kernel::Vec3 p) const;

  /// An edge of face `from` and its image on face `to` under a translation (the edge of a
  /// sweep's target that its source edge is moved onto): the ends and the arc-length
  /// midpoints match within tol or kMidpointSlack of the edge's length, whichever is larger
  /// (two polylines of one curve need not pass through the same points: a hole's side split
  /// at two levels at different facet points, a vertex that split_edge put on the closest
  /// point of the other level's polyline, off the exact image); `same_sense` when start goes onto
  /// start (for a closed edge, whose ends say nothing, when its quarter point goes onto the
  /// image's). At most one image per edge: the one with the closest midpoint.
  static constexpr double kMidpointSlack = 1e-4;
  struct EdgeTwin {
    AEdgeId edge, image;
    bool same_sense = true;
  };
  std::vector<EdgeTwin> translated_edges(AFaceId from, AFaceId to, kernel::Vec3 shift, double tol) const;

  /// Whether f is a design face as the design has it (original, hosted by a design face):
  /// its facets are the design face's triangles.
  bool is_design_face(AFaceId f) const;

 private:
  /// Whether closed edge a moved by shift runs the way of closed edge b.
  bool closed_same_sense(AEdgeId a, AEdgeId b, kernel::Vec3 shift) const;
  const kernel::Model& design_;
  const AnalysisTopology& t_;
};

}  // namespace vtm::vt

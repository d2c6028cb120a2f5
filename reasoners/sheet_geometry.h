// SPDX-License-Identifier: AGPL-3.0-or-later
/// Geometric helpers of the thin-sheet reasoner on the analysis topology: a plane's 2D frame,
/// faces as 2D polygons, and finding or making the vertices, faces and edge paths that a
/// cutting sheet needs. Everything goes through the analysis topology and the VT translator.
#pragma once

#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "kernel/model.h"
#include "kernel/planar_geometry.h"
#include "kernel/polyline.h"
#include "kernel/vec3.h"
#include "vt/analysis_topology.h"
#include "vt/translator.h"

namespace vtm::reasoners {

/// A reasoner declines a cut (the geometry does not allow the cut it plans): the pair or
/// cell is left residual with this reason. Anything else thrown while cutting — a
/// ContractError of an operator, InvalidTopology — is a bug and propagates (vtmesh exits 4).
struct Refusal : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// An orthonormal frame of a plane: origin o, normal n, in-plane axes u, v (u x v = n).
struct Frame {
  kernel::Vec3 o, n, u, v;
  kernel::Point2 to2(kernel::Vec3 p) const { return {kernel::dot(p - o, u), kernel::dot(p - o, v)}; }
  kernel::Vec3 to3(kernel::Point2 q, double offset = 0) const { return o + q[0] * u + q[1] * v + offset * n; }
  friend bool operator==(const Frame&, const Frame&) = default;
};

/// Whether face f bounds cell c (either side).
bool bounds(const vt::AnalysisTopology& t, vt::AFaceId f, vt::ABodyId c);

/// The range [min, max] of dot(q, d) over the points q of face f's boundary polylines.
std::pair<double, double> extent_along(const vt::AnalysisTopology& t, vt::AFaceId f, kernel::Vec3 d);

/// The same over every face of cell c.
std::pair<double, double> cell_extent_along(const vt::AnalysisTopology& t, vt::ABodyId c, kernel::Vec3 d);

/// d or -d, whichever has its largest component positive: one direction for both (layers and
/// sweeps along d and -d are the same).
kernel::Vec3 canonical_direction(kernel::Vec3 d);

/// The alive cell, lowest id first, whose faces use every edge of a cutting sheet that is not
/// an orphan (orphans run through the cell's inside) and that the sheet separates; if none
/// it separates, the first whose faces use them; invalid if none. (A sheet whose edges lie
/// on faces between two cells touches both.)
vt::ABodyId cell_holding(const vt::AnalysisTopology& t, const std::vector<vt::CutPiece>& sheet);

/// What cut_sheets did: the bodies its splits made (both sides of each, in order), and why
/// it stopped early, if it did.
struct SheetCuts {
  std::vector<vt::ABodyId> made;
  bool homeless = false;   // a sheet lies in no cell (cell_holding invalid)
  bool leftover = false;   // pieces are left that separate no cell, alone or together
};

/// Cuts the cells along `groups` of cutting pieces, in order (a group: pieces forming one
/// connected sheet, e.g. sharing orphan edges). Each group splits the cell holding it; a group
/// that does not separate its cell alone is cut together with the next one (a ring-shaped
/// cell needs two cuts). Where the gathered pieces do not separate their cell but some of
/// them do alone (together they would pinch the rest at an edge they share: vt's split_body
/// refuses), those are cut one at a time first. Stops at the first homeless sheet.
SheetCuts cut_sheets(vt::AnalysisTopology& t, const std::vector<std::vector<vt::CutPiece>>& groups);

/// How far an edge's polyline strays from a course a sweep along unit d can take: 0 when all
/// its points lie within tol of its start's height along d (a level edge); else how far they
/// leave the line through its start along d (0 for an edge climbing straight along d).
double off_course(const std::vector<kernel::Vec3>& poly, kernel::Vec3 d, double tol);

/// Face x's normal near `near`, pointing out of `cell` (x bounds it).
kernel::Vec3 outward_normal(const vt::AnalysisTopology& t, const vt::Translator& tr, vt::AFaceId x, vt::ABodyId cell,
                            kernel::Vec3 near);

/// u is the cross product of n with the coordinate axis least aligned with n (deterministic).
Frame frame_of(kernel::Vec3 origin, kernel::Vec3 normal);

/// The face's loops projected into the frame (outer first).
kernel::Polygon2 face_polygon(const vt::Translator& tr, vt::AFaceId f, const Frame& fr);

/// The boundary edge of face f (lying in the frame's plane shifted by `offset` along n)
/// whose polyline holds the 2D segment [a, b] within tol; invalid if none.
vt::AEdgeId boundary_edge_holding(const vt::AnalysisTopology& t, vt::AFaceId f, const Frame& fr, double offset,
                                  kernel::Point2 a, kernel::Point2 b, double tol);

/// The reasoners' geometric tolerance: 1e-6 of the model's bounding-box diagonal.
double model_tolerance(const kernel::Model& m);

/// An area as a sort key, at 1e-9 of `largest` (the largest area sorted): faces whose areas
/// differ by less (faces that mirror each other, whose areas the booleans give in different
/// last bits) sort alike, and then by id.
long long area_key(double area, double largest);

using kernel::dist_to_polyline;  // kernel/polyline.h

/// The alive vertex at p, or one made by splitting the alive edge through p (split_edge).
/// Pre: p is a vertex or lies on an alive edge (else ContractError).
vt::AVertexId ensure_vertex(vt::AnalysisTopology& t, kernel::Vec3 p, double tol);

/// The oriented edge run the other way; a chain of them from its end back to its start.
vt::AOrientedEdge reversed(vt::AOrientedEdge oe);
std::vector<vt::AOrientedEdge> reversed(std::vector<vt::AOrientedEdge> path);

/// Whether face f is a plane normal to unit d (a "level" face of a cell layered along d).
bool is_level(const vt::AnalysisTopology& t, vt::AFaceId f, kernel::Vec3 d);

/// The vertex of face f's loops at p, or one made by splitting f's boundary edge through p
/// (split_edge); nullopt when p lies on none of f's loops (within tol).
std::optional<vt::AVertexId> vertex_on_face(vt::AnalysisTopology& t, vt::AFaceId f, kernel::Vec3 p, double tol);

/// The alive face of `cell` on `plane_of`'s surface (the same plane, or the same curved
/// surface) whose loops pass through both vertices.
std::optional<vt::AFaceId> face_through(const vt::AnalysisTopology& t, vt::ABodyId cell, const kernel::Surface& plane_of,
                                        vt::AVertexId a, vt::AVertexId b, double tol);

/// split_face(f, a, b) as a reasoner plans it, or a Refusal when the operator's precondition
/// does not hold for this geometry: a == b, a vertex twice on one loop, a face with several
/// loops that is neither planar nor cylindrical, or a cut whose middle lies on the face's
/// boundary (it would run along boundary edges and cut off a face of no area), or a cut
/// through a vertex of f's loops other than a and b (one face's loop would run out along a
/// line and back).
vt::SplitFaceResult split_or_refuse(vt::AnalysisTopology& t, vt::AFaceId f, vt::AVertexId a, vt::AVertexId b,
                                    std::vector<kernel::Vec3> path = {});

/// The chain of edges from a to b along the straight segment between them, on the faces of
/// `cell` on `surface`: cut at every vertex of those faces that lies on the segment, each piece
/// the edges already there along it or a new parasite edge (split_or_refuse on the face
/// holding both its ends). A single cut through such a vertex would leave a face whose loop
/// runs out along the segment and back. Refusal if no face holds a piece.
std::vector<vt::AOrientedEdge> straight_path(vt::AnalysisTopology& t, vt::ABodyId cell, const kernel::Surface& surface,
                                             vt::AVertexId a, vt::AVertexId b, double tol);

/// A chain of alive edges from a to b whose points all lie within tol of `path` (a polyline),
/// oriented from a to b; empty if there is none. Breadth-first over edges, ascending ids.
std::vector<vt::AOrientedEdge> edge_path(const vt::AnalysisTopology& t, vt::AVertexId a, vt::AVertexId b,
                                         const std::vector<kernel::Vec3>& path, double tol);

/// The closed chain of alive edges along `ring` (a closed polyline, first point not repeated),
/// in the ring's direction, starting at the lowest-id vertex on it; empty if there is none.
std::vector<vt::AOrientedEdge> ring_path(const vt::AnalysisTopology& t, const std::vector<kernel::Vec3>& ring, double tol);

}  // namespace vtm::reasoners

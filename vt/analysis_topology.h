// SPDX-License-Identifier: AGPL-3.0-or-later
/// The analysis topology: the cellular model that the decomposition works on, kept apart
/// from the design model and linked to it by the virtual-topology relation (paper §3.1, §3.3).
///
/// It starts as a copy of the design topology (every entity Original, hosted by its design
/// entity). Split operators insert a parasite entity on a host of higher dimension and
/// replace the host by its subsets; merge operators remove an entity shared by two hosts and
/// replace them by their superset:
///
///   split_edge(e, p)        parasite vertex v on e       -> subset edges  e1 = [start, v], e2 = [v, end]
///   split_face(f, a, b, c)  parasite edge from a to b    -> subset faces  (a, b on one loop of f)
///   split_body(b, pieces)   parasite faces (the pieces of one cutting sheet) -> subset bodies
///   add_orphan_edge(a, b)   an edge inside a body joining two pieces of a cutting sheet
///   imprint_loop(f, ring)   a closed chain of parasite edges inside f -> subset faces (inside, outside)
///   merge_edges(v)          removes v bounding two edges -> superset edge
///   merge_faces(e)          removes e between two faces  -> superset face
///   merge_bodies(f)         removes f between two bodies -> superset body
///
/// A replaced entity is not erased: it stays as a tombstone (is_alive() false) so that ids
/// are never reused and every VT record keeps pointing at something. Every operation appends
/// records to history(): (operation, kind, virtual entity, host entity, orientation).
/// After each operator the topology is valid (check_valid(); tests check it after every
/// operator).
///
/// Orientation conventions, as in kernel::Model: a loop runs with its face on the left seen
/// from the face's outer side; a face's `cells[0]` is the body its normal points out of,
/// `cells[1]` the body on the other side (invalid on the model's boundary).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "kernel/error.h"
#include "kernel/id.h"
#include "kernel/model.h"
#include "kernel/surface.h"
#include "kernel/vec3.h"
#include "vt/cds.h"

namespace vtm::vt {

/// Thrown by an operator that left the topology invalid while checking is on (set_checking):
/// a bug in the operator or its caller, never an anticipated failure.
struct InvalidTopology : ContractError {
  using ContractError::ContractError;
};

using AVertexId = vtm::Id<struct AVertexTag>;
using AEdgeId = vtm::Id<struct AEdgeTag>;
using AFaceId = vtm::Id<struct AFaceTag>;
using ABodyId = vtm::Id<struct ABodyTag>;

/// The entity an analysis entity lies on or was cut from: a design entity for Original
/// entities, an analysis entity of the same dimension (Subset, Superset) or of a higher one
/// (Parasite). `dim` is the host's dimension; `design` tells which id space `id` is in.
struct Host {
  int dim = -1;          // -1: no host (an orphan)
  std::uint32_t id = 0;
  bool design = false;   // true: a kernel::Model id; false: an analysis id
  friend bool operator==(const Host&, const Host&) = default;
};

struct AOrientedEdge {
  AEdgeId edge;
  kernel::Sense sense = kernel::Sense::Forward;
  friend bool operator==(const AOrientedEdge&, const AOrientedEdge&) = default;
};
struct AOrientedFace {
  AFaceId face;
  kernel::Sense sense = kernel::Sense::Forward;  // Forward: the face normal points out of the body
  friend bool operator==(const AOrientedFace&, const AOrientedFace&) = default;
};

struct AVertex {
  kernel::Vec3 point;
  Kind kind = Kind::Original;
  Host host;
  bool alive = true;
  friend bool operator==(const AVertex&, const AVertex&) = default;
};

struct AEdge {
  AVertexId start, end;
  std::vector<kernel::Vec3> polyline;  // from start to end (virtual geometry for parasites)
  Kind kind = Kind::Original;
  Host host;
  bool alive = true;
  friend bool operator==(const AEdge&, const AEdge&) = default;
};

struct ALoop {
  std::vector<AOrientedEdge> edges;
  friend bool operator==(const ALoop&, const ALoop&) = default;
};

struct AFace {
  std::vector<ALoop> loops;            // outer loop first
  std::array<ABodyId, 2> cells;        // see the header comment
  kernel::Surface surface = kernel::FreeForm{};  // the host's surface, or a parasite face's own
  kernel::Sense sense = kernel::Sense::Forward;  // Forward: the surface's own normal agrees with
                                                 // the normal of the loops (right-hand rule)
  Kind kind = Kind::Original;
  Host host;
  bool alive = true;
  friend bool operator==(const AFace&, const AFace&) = default;
};

struct ABody {
  std::vector<AOrientedFace> faces;
  Kind kind = Kind::Original;
  Host host;
  bool alive = true;
  friend bool operator==(const ABody&, const ABody&) = default;
};

/// One row of the virtual-topology relation (§3.3).
struct VtRecord {
  std::uint32_t operation = 0;
  VtOperation kind = VtOperation::SplitEdge;
  int virtual_dim = 0;
  std::uint32_t virtual_id = 0;   // analysis id of the parasite / subset / superset entity
  Host host;                      // analysis entity it relates to (or none for an orphan)
  int orientation = +1;
  friend bool operator==(const VtRecord&, const VtRecord&) = default;
};

struct SplitEdgeResult {
  AVertexId vertex;
  std::array<AEdgeId, 2> edges;   // [start, vertex], [vertex, end]
};
struct SplitFaceResult {
  AEdgeId edge;                   // the parasite edge, from a to b
  std::array<AFaceId, 2> faces;   // faces[0] uses the parasite edge Forward
};
struct SplitBodyResult {
  AFaceId face;                   // the (first) parasite face
  std::vector<AFaceId> faces;     // all parasite faces, one per piece
  std::array<ABodyId, 2> bodies;  // bodies[0] = the first face's cells[0] (its normal points out of it)
};

/// One planar (or curved) piece of a cutting sheet: its loops (outer first) and geometry.
struct CutPiece {
  std::vector<ALoop> loops;
  kernel::Surface surface;
};

class AnalysisTopology {
 public:
  /// Every entity, dead ones included, and the history: what the CDS stores.
  struct Parts {
    std::vector<AVertex> vertices;
    std::vector<AEdge> edges;
    std::vector<AFace> faces;
    std::vector<ABody> bodies;
    std::vector<VtRecord> history;
    friend bool operator==(const Parts&, const Parts&) = default;
  };
  Parts parts() const { return {vertices_, edges_, faces_, bodies_, history_}; }
  /// Pre: parts as parts() returns them (ids referring within range; else ContractError).
  static AnalysisTopology from_parts(Parts parts);

  /// §3.1: the analysis topology starts as a copy of the design topology.
  static AnalysisTopology from_design(const kernel::Model& model);

  // --- operators (§3.3); each validates its preconditions (ContractError) -----------------
  /// Pre: e alive, p strictly inside e's polyline (projected onto it).
  SplitEdgeResult split_edge(AEdgeId e, kernel::Vec3 p);
  /// Pre: f alive, a != b on loops of f, `path` runs from a's point to b's point on f
  /// (interior points only, may be empty for a straight segment). On one loop the parasite
  /// edge splits f in two: a chord of a plane's outer loop into two faces that take the other
  /// loops where they lie; a chord of an inner loop (a hole's ring, on a plane), or of any loop
  /// of a cylinder with several loops, closes off a disk and leaves the rest of f with the
  /// cut loop replaced. Between two loops it is a bridge that joins them into one loop (using
  /// the parasite edge both ways): f is replaced by one subset, faces[1] invalid.
  SplitFaceResult split_face(AFaceId f, AVertexId a, AVertexId b, std::vector<kernel::Vec3> path = {});
  /// split_face's precondition on a cylindrical face with several loops: the cut from a to b
  /// along `path` closes off exactly one disk (true for any other face).
  bool cylinder_cut_closes_disk(AFaceId f, AVertexId a, AVertexId b, const std::vector<kernel::Vec3>& path) const;
  /// Pre: b alive; `loop` is a closed chain of alive edges, each bounding a face of b, that
  /// separates b's faces into two groups; `surface` is the parasite face's geometry.
  SplitBodyResult split_body(ABodyId b, std::vector<AOrientedEdge> loop, kernel::Surface surface);
  /// The general form: a cutting sheet of several pieces that meet along orphan edges.
  /// Pre: every loop is a closed chain of alive edges; together the pieces separate b's faces.
  SplitBodyResult split_body(ABodyId b, std::vector<CutPiece> pieces);
  /// Whether the pieces together separate b's faces into two groups (split_body's
  /// precondition; a single cut through a ring-shaped body does not).
  bool separates(ABodyId b, const std::vector<CutPiece>& pieces) const;
  /// Imprints a closed ring inside a planar face, or round a cylindrical one (the loops on
  /// the ring's left, seen from outside, go to faces[0]): parasite vertices at ring[k] for every k in
  /// `breaks` (at least one), parasite edges between them along the ring, and f replaced by
  /// the subset inside the ring (faces[0], whose outer loop runs along the ring) and the subset
  /// outside (faces[1], f's loops plus the ring as an inner loop). f's inner loops inside the
  /// ring move to faces[0]. Pre: the ring is simple, counter-clockwise seen from f's outer
  /// side, strictly inside f and crossing none of its loops.
  struct ImprintResult {
    std::vector<AVertexId> vertices;   // one per break, in ring order
    std::vector<AEdgeId> edges;        // edges[k] runs from vertices[k] to vertices[k + 1]
    std::array<AFaceId, 2> faces;
  };
  ImprintResult imprint_loop(AFaceId f, const std::vector<kernel::Vec3>& ring, const std::vector<std::size_t>& breaks);
  /// An orphan edge (no host, §3.3) from a to b through the interior of a body; it bounds
  /// only parasite faces once the body is split. Pre: a != b alive.
  AEdgeId add_orphan_edge(AVertexId a, AVertexId b, std::vector<kernel::Vec3> path = {});
  /// Pre: v alive, bounding exactly two alive edges that are not the same edge.
  AEdgeId merge_edges(AVertexId v);
  /// Pre: e alive, bounding exactly two distinct alive faces, each using it once.
  AFaceId merge_faces(AEdgeId e);
  /// Pre: f alive, between two distinct alive bodies.
  ABodyId merge_bodies(AFaceId f);

  // --- queries -----------------------------------------------------------------------------
  const AVertex& vertex(AVertexId id) const;
  const AEdge& edge(AEdgeId id) const;
  const AFace& face(AFaceId id) const;
  const ABody& body(ABodyId id) const;
  std::size_t vertex_count() const { return vertices_.size(); }  // alive and dead
  std::size_t edge_count() const { return edges_.size(); }
  std::size_t face_count() const { return faces_.size(); }
  std::size_t body_count() const { return bodies_.size(); }
  std::vector<AVertexId> vertices() const;  // alive, ascending
  std::vector<AEdgeId> edges() const;
  std::vector<AFaceId> faces() const;
  std::vector<ABodyId> bodies() const;
  /// Alive faces whose loops use e, ascending.
  std::vector<AFaceId> faces_of(AEdgeId e) const;
  /// Alive edges with v as an end, ascending.
  std::vector<AEdgeId> edges_of(AVertexId v) const;
  const std::vector<VtRecord>& history() const { return history_; }
  /// The design entity an analysis entity descends from (following hosts), if any.
  Host design_host(int dim, std::uint32_t id) const;

  /// Every violation: dead entities referenced, open loops, edges not used once Forward and
  /// once Reversed by the faces of each body, faces not listed by their cells, Euler–Poincaré
  /// on every body's closed shell.
  std::vector<std::string> check_valid() const;

  /// Debug and test aid: when on, every operator runs check_valid() when it is done and
  /// throws InvalidTopology naming the operator and the first violation.
  void set_checking(bool on) { checking_ = on; }

  friend bool operator==(const AnalysisTopology& a, const AnalysisTopology& b) {
    return a.vertices_ == b.vertices_ && a.edges_ == b.edges_ && a.faces_ == b.faces_ && a.bodies_ == b.bodies_ &&
           a.history_ == b.history_;
  }

  /// The vertex an oriented edge runs from, and to.
  AVertexId start_of(const AOrientedEdge& oe) const;
  AVertexId end_of(const AOrientedEdge& oe) const;

 private:
  /// Side (0 or 1) of each of b's faces after cutting along the pieces' edges, such that both
  /// sides with the pieces are closed, consistently oriented shells: faces at an uncut edge
  /// on one side, faces at an edge a piece runs along once on the sides its loop's sense gives
  /// (a 2-colouring, kernel::ParityUnionFind). b's first face is on side 0; a group of faces
  /// tied to it by no edge goes to side 1. All 0 (nothing separated) when the constraints
  /// contradict each other (one cut through a ring-shaped body), when a piece is tied to no
  /// face, or when a side with the pieces would not be a closed shell with every edge used
  /// once each way (two pieces meeting at an edge of b's faces pinch the rest there).
  std::vector<int> sides_of_cut(ABodyId b, const std::vector<CutPiece>& pieces) const;
  void after_operation(const char* op) const;
  AVertexId add_vertex(AVertex v);
  AEdgeId add_edge(AEdge e);
  AFaceId add_face(AFace f);
  ABodyId add_body(ABody b);
  void record(VtOperation kind, int dim, std::uint32_t id, Host host, int orientation);
  void replace_edge_in_loops(AEdgeId old, const std::vector<AEdgeId>& by);
  void replace_face_in_bodies(AFaceId old, const std::vector<AFaceId>& by);
  SplitFaceResult bridge_loops(AFaceId f, AVertexId a, AVertexId b, std::vector<kernel::Vec3> path);

  std::vector<AVertex> vertices_;
  std::vector<AEdge> edges_;
  std::vector<AFace> faces_;
  std::vector<ABody> bodies_;
  std::vector<VtRecord> history_;
  /// Per edge, the faces whose loops have used it (a superset: faces_of filters the dead and
  /// those that no longer use it). Kept by add_face and the operators that rewrite loops.
  std::vector<std::vector<AFaceId>> users_;
  bool uses(AFaceId f, AEdgeId e) const;
  std::uint32_t operations_ = 0;
  bool checking_ = false;
};

/// Empty when b is a's structure: as many entities of each dimension, dead ones included,
/// each with the same kind, host and liveness, and, when alive, the same boundary (edge ends;
/// face loops, cells, sense and kind of surface; body faces). Else the first difference, in
/// words. Geometry (points, polylines, surfaces' positions) is not compared; nor is the
/// boundary of a dead entity (the CDS keeps none, vt/analysis_cds.h).
std::string structure_gap(const AnalysisTopology& a, const AnalysisTopology& b);

}  // namespace vtm::vt

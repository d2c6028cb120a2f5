// SPDX-License-Identifier: AGPL-3.0-or-later
/// Design classification (paper §4.1.1–§4.1.4): which entities of the design stored in a CDS
/// survive in a new design, and how.
///
/// Every Design entity of the stored CDS (vertex, edge, loop, face, shell, body) is
///   Original    matched in the new design, geometric attributes unchanged within tolerance,
///               and (faces, loops, shells, bodies) every bounding entity Original;
///   Modified    matched, but its attributes moved or its boundary changed;
///   Deprecated  no match.
/// Every entity of the new design is matched to one stored entity (same class) or is New.
/// Matching is one to one per type.
///
/// Tolerance: tol = 1e-9 x the diagonal of the box holding both designs' vertices and edge
/// polylines (lengths within tol, areas within tol x diagonal): an unchanged part, whose
/// geometry is computed again from the same exact CSG evaluation, classifies all Original.
///
/// Method, lower dimensions first (§4.1):
///  S1 edges (§4.1.1). The kernel's names do not persist: primitives are numbered per kind in
///     their CSG list, so removing the first of two holes or inserting a block before the others
///     renames the rest, and an edge's name embeds its two faces' names, so a face split renames
///     its edges. Hence, in order, each stage among the edges still unmatched:
///     (a) geometry: same midpoint, same end points (either order) and same length -> Original,
///         whatever the names (ties: same name first, then lower id);
///     (b) name: the same name, and the faces on both sides still alike (they share a primitive
///         face of their provenance) -> Modified (a parameter change moved it);
///     (c) provenance: the faces on both sides alike, nearest midpoint first -> Modified (an edge
///         renamed by a face split or merge, e.g. the piece of a split edge).
///     In (b) and (c) "alike" is judged first by the faces the edges of (a) tie together: a face
///     that (a) already pairs is alike only its partner (so a moved circle that took a removed
///     hole's name is not paired with that hole's circle); other faces by shared provenance.
///     An edge whose two faces are no longer adjacent has no candidate in (b) or (c) and is
///     Deprecated whatever its name (Figure 7, e1). New edges are grouped by the faces they
///     bound (new_edges_by_face).
///  S2 vertices (§4.1.2), which have no names: each matched edge votes for the new vertex at its
///     corresponding end; the most votes win (then the nearest point). A vertex no edge speaks
///     for is matched only to a new vertex at exactly its point. Same point -> Original, moved ->
///     Modified. An edge matched by geometry whose ends did not follow it becomes Modified.
///  S3 faces (§4.1.3), from their boundaries: each matched edge votes for the new face on the
///     same side of it (the loop orientations, corrected for an edge that runs the other way);
///     the most votes win (then the same name, then the nearest centroid). A face with fewer than
///     two live (not deprecated) edges is Deprecated, unless its live edge is closed (deviation:
///     the paper's kernel splits a circle into two edges, ours keeps one closed edge that bounds
///     a disk by itself, e.g. a boss top that lost its hole); a face with no edge at all (a sphere) is
///     matched by name and surface kind. A stored face that voted for two or more new faces
///     was split (Figure 8, f2: the matched piece Modified, the others New); two or more stored
///     faces that voted for one new face were merged (f1 and f3: one Modified, the others
///     Deprecated). Faces whose boundary lost edges are recorded as open loops with their open
///     ends.
///     Loops are matched within matched faces by their edges, shells by their faces.
///  S4 bodies (§4.1.4), through their shells: Original when all their shells are; a matched
///     body with a deprecated or new face is listed in topology_modified_bodies ("modified
///     topology"). Invalid bodies (a broken meshing strategy) are not decided here (§4.4).
///
/// Complexity: O(n log n) in the entities of both designs for the geometric stage (spatial
/// hashing of midpoints and points); stage (c) looks, for each edge left unmatched, through the
/// shortest list of unmatched edges on the partners of its faces. Measured: 3 ms for a plate with
/// 144 holes (1321 entities) made thicker with its first hole removed (Release, one core).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "vt/cds.h"

namespace vtm::vt {

enum class DesignChange : std::uint8_t { Original, Modified, New, Deprecated };

std::string_view to_string(DesignChange c);  // "original", "modified", "new", "deprecated"

/// A Design entity of the stored CDS: its class and the new design's entity it matches
/// (an entity id of `fresh`; invalid when Deprecated).
struct StoredEntityClass {
  EntityId stored;
  EntityType type = EntityType::Vertex;
  DesignChange change = DesignChange::Deprecated;
  EntityId fresh;
  friend bool operator==(const StoredEntityClass&, const StoredEntityClass&) = default;
};

/// An entity of the new design: its kernel id (design_index), its class and the stored entity
/// it matches (invalid when New).
struct FreshEntityClass {
  EntityId fresh;
  EntityType type = EntityType::Vertex;
  std::uint32_t design_index = kNoIndex;
  DesignChange change = DesignChange::New;
  EntityId stored;
  friend bool operator==(const FreshEntityClass&, const FreshEntityClass&) = default;
};

/// How many entities of one type fall in each class: original, modified and deprecated count
/// the stored design, added counts the new entities of the new design.
struct ChangeCounts {
  std::size_t original = 0, modified = 0, added = 0, deprecated = 0;
  friend bool operator==(const ChangeCounts&, const ChangeCounts&) = default;
};

/// A stored face that became several new faces (Figure 8, f2): `fresh_faces`, ascending id,
/// all the new faces it voted for; the one it matched is among them.
struct FaceSplit {
  EntityId stored_face;
  std::vector<EntityId> fresh_faces;
  friend bool operator==(const FaceSplit&, const FaceSplit&) = default;
};

/// Several stored faces (ascending id) that became one new face (Figure 8, f1 and f3); the
/// boundary entities of the deprecated ones are the candidates that complete it (§4.1.3).
struct FaceMerge {
  std::vector<EntityId> stored_faces;
  EntityId fresh_face;
  friend bool operator==(const FaceMerge&, const FaceMerge&) = default;
};

/// A loop of a surviving stored face that lost edges (§4.1.3): its edges that are not
/// deprecated, in loop order, and its open ends (vertices that bound one of them only once).
struct OpenLoop {
  EntityId face;
  EntityId loop;
  std::vector<EntityId> live_edges;
  std::vector<EntityId> open_ends;  // ascending
  friend bool operator==(const OpenLoop&, const OpenLoop&) = default;
};

/// New edges of the new design grouped by a new-design face they bound (§4.1.1).
struct NewEdgesOfFace {
  EntityId fresh_face;
  std::vector<EntityId> edges;  // ascending
  friend bool operator==(const NewEdgesOfFace&, const NewEdgesOfFace&) = default;
};

struct DesignClassification {
  double tolerance = 0;                     // tol above
  std::vector<StoredEntityClass> stored;    // every Design entity of the stored CDS, ascending id
  std::vector<FreshEntityClass> fresh;      // every Design entity of the new design, ascending id
  std::array<ChangeCounts, 6> counts;       // by EntityType (vertex, edge, loop, face, shell, body)
  std::vector<FaceSplit> splits;            // ascending stored face
  std::vector<FaceMerge> merges;            // ascending new face
  std::vector<OpenLoop> open_loops;         // ascending (face, loop)
  std::vector<NewEdgesOfFace> new_edges_by_face;      // ascending new face
  std::vector<EntityId> topology_modified_bodies;     // stored bodies, ascending
  friend bool operator==(const DesignClassification&, const DesignClassification&) = default;
};

/// Classifies the design held by `stored` against the new design `fresh` (paper §4.1).
/// `fresh` is make_cds of the new model (only its design entities and design_topology are read);
/// `stored` is any CDS (its Analysis entities and relations are ignored).
/// Pre: both design topologies are consistent (check_valid), else ContractError.
/// Post: every Design entity of each appears exactly once in the result; matches are one to
/// one and join entities of the same type; counts agree with the lists. Deterministic.
DesignClassification classify_design(const Cds& stored, const Cds& fresh);

/// The class of stored entity `id` / new-design entity `id`. Pre: listed (else ContractError).
const StoredEntityClass& stored_class(const DesignClassification& c, EntityId id);
const FreshEntityClass& fresh_class(const DesignClassification& c, EntityId id);
const ChangeCounts& counts_of(const DesignClassification& c, EntityType t);

/// True when nothing changed: every stored entity Original and nothing New.
bool is_unchanged(const DesignClassification& c);

}  // namespace vtm::vt

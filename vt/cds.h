// SPDX-License-Identifier: AGPL-3.0-or-later
/// The Common Data Structure (CDS): the relations that carry a virtually decomposed model from
/// one step of the workflow to the next, as plain values (paper §3.1, Figure 1).
///
///   entity             every design and analysis entity: id, type, name, kind, origin and the
///                      geometric attributes used to track it across design changes (§4.1)
///   design_topology    cellular model of the design: bounded cell <- bounding cell (+ orientation)
///   analysis_topology  the same for the decomposed model; a copy of the design at first (§3.1)
///   vt_relation        history of virtual split / merge operations: virtual -> host (§3.3)
///   recipe             meshing recipe: (entity, key) -> value, e.g. edge divisions, a
///                      cell's strategy, a paved face (§3.4)
///   collectors         mesh collectors: analysis cell or face -> property id, element ids and
///                      node ids (§5)
///   bands              the layers of each swept cell between heights (§3.4)
/// and the element size the mesh was made with.
///
/// Entity types and their topological dimension. Loops and shells are entities too: they hold
/// the order and orientation of a face's edges and of a body's faces, so that the design can be
/// rebuilt from the CDS and compared with a new design (§4.1).
///
///   type    dim  bounded by (design_topology row: bounded <- bounding)
///   vertex  0    -
///   edge    1    vertex  (position 0: role Start, orientation -1; position 1: End, +1)
///   loop    1    edge    (position = index in the loop, orientation +1 Forward / -1 Reversed)
///   face    2    loop    (position = loop index, outer loop first; role Outer / Inner, +1)
///   shell   2    face    (position = index in the shell, orientation +1 if the face normal
///                         points out of the solid, else -1)
///   body    3    shell   (position = shell index, outer shell first; role Outer / Inner, +1)
///
/// Identity (§4: a design change is traced by what keeps its id). Ids are unique across types
/// and never reused: Cds::last_id is the largest id ever issued, every entity's id is at most
/// last_id, and a new entity gets issue_entity_id() = last_id + 1 even when the entity that held
/// last_id is gone. Ids carry no meaning beyond identity: code finds an entity's place in a
/// topology through its explicit indices, never by arithmetic on ids:
///   design_index    the kernel id (vertex, edge, loop, face, shell or body id) of a Design
///                   entity in the current design; kNoIndex for Analysis entities
///   analysis_index  the entity's index in the analysis topology (vt::AnalysisTopology: vertex,
///                   edge, face, body vectors, dead entities included); kNoIndex for loops,
///                   shells and design entities that the analysis topology never held
/// Per type, the design indices of the Design entities are exactly 0..n-1 (the current
/// design) and the analysis indices exactly 0..m-1 (checked by check_valid).
/// make_cds numbers a first design from 1 in the order vertices, edges, loops, faces, shells,
/// bodies, each in kernel id order; later ids come from the change that makes them. Names: edges, faces and bodies carry
/// the kernel name; vertices, loops and shells have none (empty; §4.1.2: vertices are tracked
/// through their edges). Non-empty names are unique per (type, origin).
///
/// Membership: an entity of origin Design belongs to the design topology; it belongs to the
/// analysis topology while an analysis_topology row mentions it. Entities of origin Analysis
/// (virtual entities: parasite, subset, superset, orphan) appear only in the analysis topology.
///
/// Canonical order (checked by check_valid; the SQLite store reads rows back in this order):
///   parameters by name; reasoners in run order; entities by id; topology rows by
///   (bounded, position); vt_relation by (operation, virtual_entity, host, no host last);
///   recipe by (entity, key); collectors by cell; bands by (cell, position); files by name.
///
/// Source: paper §3.1 (relations), §3.3 (virtual entity kinds), §3.4 (recipe), §4.1 (name and
/// geometric attributes), §5 (mesh collectors). Deviations: geometry that the paper keeps in
/// neutral files (edge polylines, face triangle patches) is stored in the entity relation, so
/// that one file holds a whole run.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "kernel/id.h"
#include "kernel/model.h"
#include "kernel/surface.h"
#include "kernel/vec3.h"

namespace vtm::vt {

/// The schema of the CDS this build reads and writes. Version 2 added persistent identity
/// (Cds::last_id, Entity::design_index and analysis_index); version 1 is refused.
inline constexpr int kSchemaVersion = 2;

/// Entity::design_index / analysis_index of an entity that has no such index.
inline constexpr std::uint32_t kNoIndex = 0xFFFFFFFF;

using EntityId = vtm::Id<struct CdsEntityTag>;

enum class EntityType : std::uint8_t { Vertex, Edge, Loop, Face, Shell, Body };
/// §3.3: Original entities come from the design; the others are virtual.
enum class Kind : std::uint8_t { Original, Parasite, Subset, Superset, Orphan };
/// Design: extracted from the kernel model. Analysis: created by a VT operation.
enum class Origin : std::uint8_t { Design, Analysis };
/// The role of a bounding cell, where the position alone does not tell it.
enum class Role : std::uint8_t { None, Outer, Inner, Start, End };
/// The VT operators of §3.3.
enum class VtOperation : std::uint8_t {
  SplitEdge, SplitFace, SplitBody, MergeEdges, MergeFaces, MergeBodies
};

/// Topological dimension: vertex 0, edge and loop 1, face and shell 2, body 3.
int dimension(EntityType t);

std::string_view to_string(EntityType t);   // "vertex", "edge", "loop", "face", "shell", "body"
std::string_view to_string(Kind k);         // "original", "parasite", "subset", ...
std::string_view to_string(Origin o);       // "design", "analysis"
std::string_view to_string(Role r);         // "none", "outer", "inner", "start", "end"
std::string_view to_string(VtOperation op); // "split_edge", ..., "merge_bodies"
/// Inverses of to_string; std::nullopt for an unknown word.
std::optional<EntityType> entity_type_from_string(std::string_view s);
std::optional<Kind> kind_from_string(std::string_view s);
std::optional<Origin> origin_from_string(std::string_view s);
std::optional<Role> role_from_string(std::string_view s);
std::optional<VtOperation> vt_operation_from_string(std::string_view s);

struct VertexGeometry {
  kernel::Vec3 point;
  friend bool operator==(const VertexGeometry&, const VertexGeometry&) = default;
};

struct EdgeGeometry {
  EntityId start, end;                  // vertex entities; equal for a closed edge
  kernel::Vec3 midpoint;                // at half the arc length
  double length = 0;
  std::vector<kernel::Vec3> polyline;   // from start to end
  friend bool operator==(const EdgeGeometry&, const EdgeGeometry&) = default;
};

/// A face's triangulated patch with its own point list (indices into points, counter-clockwise
/// seen from outside).
struct Patch {
  std::vector<kernel::Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  friend bool operator==(const Patch&, const Patch&) = default;
};

struct FaceGeometry {
  double area = 0;
  kernel::Vec3 centroid;
  kernel::Surface surface = kernel::FreeForm{};
  std::vector<std::string> provenance;  // primitive faces merged into this face (kernel::Face)
  Patch patch;
  friend bool operator==(const FaceGeometry&, const FaceGeometry&) = default;
};

/// monostate for loops, shells and bodies; otherwise the alternative matching the type.
using Geometry = std::variant<std::monostate, VertexGeometry, EdgeGeometry, FaceGeometry>;

struct Entity {
  EntityId id;
  EntityType type = EntityType::Vertex;
  std::string name;                     // empty: no name attribute
  Kind kind = Kind::Original;
  Origin origin = Origin::Design;
  Geometry geometry;
  std::uint32_t design_index = kNoIndex;    // see "Identity" above
  std::uint32_t analysis_index = kNoIndex;

  /// The geometric attributes. Pre: the entity has that type (else ContractError).
  const VertexGeometry& vertex() const;
  const EdgeGeometry& edge() const;
  const FaceGeometry& face() const;
  friend bool operator==(const Entity&, const Entity&) = default;
};

/// One row of a topology relation: `bounding` is part of the boundary of `bounded`
/// (see the table at the top of this file).
struct TopologyRow {
  EntityId bounded;
  EntityId bounding;
  int orientation = +1;                 // +1 or -1
  Role role = Role::None;
  std::uint32_t position = 0;           // index in the bounded entity's ordered boundary
  friend bool operator==(const TopologyRow&, const TopologyRow&) = default;
};

/// One row of the virtual-topology relation (§3.3): operation `operation` of kind `kind`
/// links the virtual entity to its host. A split links the parasite and each subset to the
/// split host; a merge links the superset to each merged host; an orphan has no host
/// (invalid id). Orientation: +1 if the virtual entity runs / faces like its host, else -1.
struct VtRow {
  std::uint32_t operation = 0;          // operations are numbered in the order applied
  VtOperation kind = VtOperation::SplitFace;
  EntityId virtual_entity;
  EntityId host;                        // invalid for an orphan
  int orientation = +1;
  friend bool operator==(const VtRow&, const VtRow&) = default;
};

/// A recipe value keeps its type: integers (edge divisions), reals (target sizes), text
/// (strategy names, "hard" / "soft", lists of entity ids).
using RecipeValue = std::variant<std::int64_t, double, std::string>;

/// One meshing attribute (§3.4, §3.6), e.g. (edge 17, "divisions", 8), (edge 17, "goal",
/// "hard"), (body 40, "strategy", "sweep"), (body 40, "source", "23").
struct RecipeRow {
  EntityId entity;
  std::string key;
  RecipeValue value;
  friend bool operator==(const RecipeRow&, const RecipeRow&) = default;
};

/// A mesh collector (§5): the elements of one analysis cell (a body, in mesh.bdf) or of one
/// interface (a face, in interfaces.bdf), under one Nastran property id, unique among the
/// collectors of its deck. Element ids lie in [first_element, last_element];
/// element_count <= last - first + 1 (0 for an empty collector, with first = last = 0).
/// `nodes`: the ids of the nodes its elements use, strictly ascending: for a face, the
/// interface nodes that an update freezes and reads back by id (§5.3).
struct CollectorRow {
  EntityId cell;
  std::uint32_t property_id = 0;
  std::uint32_t first_element = 0;
  std::uint32_t last_element = 0;
  std::uint32_t element_count = 0;
  std::vector<std::uint32_t> nodes;
  friend bool operator==(const CollectorRow&, const CollectorRow&) = default;
};

/// A band of a swept cell (§3.4): `layers` element layers between the heights `from` < `to`
/// above the cell's source; position 0, 1, ... from the source up.
struct BandRow {
  EntityId cell;
  std::uint32_t position = 0;
  double from = 0, to = 0;
  std::int64_t layers = 0;
  friend bool operator==(const BandRow&, const BandRow&) = default;
};

/// A model parameter of the run (an OpenSCAD -D override): name = value text.
struct Parameter {
  std::string name;
  std::string value;
  friend bool operator==(const Parameter&, const Parameter&) = default;
};

/// A deck of the run and the hash of its bytes as written (io/file_hash.h): `vtmesh update`
/// splices only into a deck that still has that hash (one edited by hand is left alone).
struct RunFile {
  std::string name;                     // "mesh.bdf", "interfaces.bdf"
  std::string hash;
  friend bool operator==(const RunFile&, const RunFile&) = default;
};

struct Cds {
  int schema_version = kSchemaVersion;
  std::string source_hash;                  // hash of the model source and its parameters
  std::uint32_t last_id = 0;                // the largest entity id ever issued (0: none)
  std::vector<Parameter> parameters;
  std::vector<std::string> reasoners;       // the decomposition reasoner sequence (§3.6)
  std::vector<Entity> entities;
  std::vector<TopologyRow> design_topology;
  std::vector<TopologyRow> analysis_topology;
  std::vector<VtRow> vt_relation;
  std::vector<RecipeRow> recipe;
  std::vector<CollectorRow> collectors;
  std::vector<BandRow> bands;
  double size = 0;                          // the element size of the mesh (0: no mesh)
  std::vector<RunFile> files;               // the decks written with this CDS, by name
  friend bool operator==(const Cds&, const Cds&) = default;
};

/// Extracts the design topology of `model` into a new CDS (§3.1): every vertex, edge, loop,
/// face, shell and body becomes an Original / Design entity with its name and geometric
/// attributes, and every boundary relation becomes a design_topology row. The analysis
/// topology is an exact copy of the design topology; the other relations are empty.
/// Pre: the model's ids refer to existing entities (else ContractError).
/// Post: check_valid(result) is empty for a consistent model; rows in canonical order.
/// Complexity: O(n log n) in the number of entities and rows.
Cds make_cds(const kernel::Model& model, std::string source_hash);

/// Every violation of the CDS invariants, one message each (empty: valid): dangling ids,
/// duplicate ids, ids above last_id, duplicate names per (type, origin), rows that join the
/// wrong types or roles, kinds inconsistent with origins, geometry not matching the type,
/// non-finite numbers, design or analysis indices that are missing, repeated or not 0..n-1
/// per type, rows out of canonical order.
std::vector<std::string> check_valid(const Cds& cds);

/// The canonical order of each relation as a strict "less" (see the top of this file).
bool canonical_less(const Parameter& a, const Parameter& b);
bool canonical_less(const Entity& a, const Entity& b);
bool canonical_less(const TopologyRow& a, const TopologyRow& b);
bool canonical_less(const VtRow& a, const VtRow& b);
bool canonical_less(const RecipeRow& a, const RecipeRow& b);
bool canonical_less(const CollectorRow& a, const CollectorRow& b);
bool canonical_less(const BandRow& a, const BandRow& b);
bool canonical_less(const RunFile& a, const RunFile& b);

/// `cds` with every relation (but the reasoner sequence) sorted into canonical order, for
/// code that appends rows. Stable: rows with equal keys keep their relative order.
Cds sorted(Cds cds);

/// The entity with id `id`. Pre: it exists (else ContractError). O(log n).
const Entity& entity(const Cds& cds, EntityId id);
bool has_entity(const Cds& cds, EntityId id);
/// The id the next new entity gets: last_id + 1 (1 for an empty CDS). Ids of removed entities
/// are never given out again.
/// Pre: last_id is at least every entity's id (else ContractError), and ids are not exhausted.
EntityId next_entity_id(const Cds& cds);
/// next_entity_id(cds), and records it as issued (last_id grows by one).
EntityId issue_entity_id(Cds& cds);

}  // namespace vtm::vt

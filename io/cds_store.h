// SPDX-License-Identifier: AGPL-3.0-or-later
/// The CDS store: one SQLite file per run holding every relation of the CDS (paper §3.1:
/// "an external SQL relational database"; architecture: "CDS").
///
/// Schema version 2 (all ids are vt::EntityId values; "-" = NULL where the type has no such
/// attribute; every REAL array is a BLOB of little-endian IEEE doubles, x y z per point):
///
///   meta(key PRIMARY KEY, value)   'application' = 'vtmesh-cds', 'schema_version' = '2',
///                                  'source_hash' = Cds::source_hash,
///                                  'last_id' = Cds::last_id (decimal),
///                                  'size' = Cds::size (the shortest decimal that reads back),
///                                  'hash <file>' = the hash of each of Cds::files
///   parameter(name PRIMARY KEY, value)
///   reasoner(position PRIMARY KEY, name)
///   entity(id PRIMARY KEY, type, name, kind, origin,          -- enum words of vt/cds.h
///          point_x, point_y, point_z,                           -- vertex
///          start_vertex, end_vertex, mid_x, mid_y, mid_z, length, polyline,       -- edge
///          area, centroid_x, centroid_y, centroid_z, surface_kind, surface_params,  -- face
///          provenance, patch_points, patch_triangles,
///          design_index, analysis_index)                     -- NULL: vt::kNoIndex
///        surface_kind: kernel::surface_kind(); surface_params: BLOB of doubles, in order
///          plane: origin, normal; cylinder: origin, axis, radius; cone: apex, axis,
///          half_angle; sphere: center, radius; torus: center, axis, major, minor radius;
///          freeform: empty
///        provenance: JSON array of strings; patch_triangles: BLOB of little-endian uint32
///   design_topology(bounded, position, bounding, orientation, role)
///                                   PRIMARY KEY(bounded, position)
///   analysis_topology(...the same columns...)
///   vt_relation(operation, kind, virtual_entity, host, orientation)  host NULL for an orphan
///   recipe(entity, key, value)      value keeps its SQLite type: INTEGER, REAL or TEXT
///   collector(cell PRIMARY KEY, property_id, first_element, last_element, element_count,
///             nodes)                 nodes: BLOB of little-endian uint32 node ids
///   band(cell, position, from_height, to_height, layers)   PRIMARY KEY(cell, position)
///
/// The file header also carries PRAGMA application_id = 0x56544D43 ("VTMC") and
/// user_version = schema version, so that `file` or a hex dump identifies it.
///
/// Limitations: -0.0 in a REAL column reads back as +0.0 (equal under ==), because SQLite
/// stores integral REAL values as integers.
///
/// Source: paper §3.1, §5; house style §5 (failure kinds), §10 (deterministic outputs).
/// Deviations: none.
#pragma once

#include <filesystem>

#include "vt/cds.h"

namespace vtm::io {

/// Writes `cds` as a new SQLite file at `file`, atomically: the database is built in
/// `file` + ".tmp" (same folder) in one transaction and then renamed over `file`, so `file`
/// is either left as it was or holds the complete new CDS. A stale ".tmp" file is replaced.
/// The output is deterministic: the same Cds gives a byte-identical file.
/// Pre: check_valid(cds) is empty (else ContractError; nothing is written).
/// Throws IoError (naming the file) if the folder cannot be written, SQLite fails or the
/// rename fails; `file` is then untouched and the ".tmp" file removed.
void write_cds(const std::filesystem::path& file, const vt::Cds& cds);

/// Reads a CDS written by write_cds; the result equals the Cds that was written.
/// Throws InputError naming the file if it does not exist, is not a SQLite database, is a
/// SQLite database of another application (application id, meta or tables missing), has a
/// schema version this build does not read (version 1, before persistent ids, is named as
/// written by an older vtmesh), or holds rows that break check_valid.
/// Throws IoError if the file exists but cannot be opened or read.
vt::Cds read_cds(const std::filesystem::path& file);

}  // namespace vtm::io

// SPDX-License-Identifier: AGPL-3.0-or-later
/// Byte encodings of the CDS attributes that the SQLite store keeps in BLOB and TEXT columns
/// (layout in io/cds_store.h). Internal to io/: no SQLite here, so it is testable alone.
///
/// Arrays of numbers are little-endian on every host (IEEE doubles, uint32 indices); a
/// decoder returns std::nullopt for bytes of the wrong length or an unknown surface kind.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kernel/surface.h"
#include "kernel/vec3.h"

namespace vtm::io::detail {

std::string encode_points(const std::vector<kernel::Vec3>& points);
std::optional<std::vector<kernel::Vec3>> decode_points(std::string_view bytes);

std::string encode_triangles(const std::vector<std::array<std::uint32_t, 3>>& triangles);
std::optional<std::vector<std::array<std::uint32_t, 3>>> decode_triangles(std::string_view bytes);

/// A list of ids (node ids of a collector) as little-endian uint32.
std::string encode_ids(const std::vector<std::uint32_t>& ids);
std::optional<std::vector<std::uint32_t>> decode_ids(std::string_view bytes);

/// The parameters of a surface as doubles, in the order listed in io/cds_store.h.
std::string encode_surface_params(const kernel::Surface& surface);
/// `kind` as given by kernel::surface_kind().
std::optional<kernel::Surface> decode_surface(std::string_view kind, std::string_view params);

/// A JSON array of strings.
std::string encode_strings(const std::vector<std::string>& strings);
std::optional<std::vector<std::string>> decode_strings(std::string_view json);

}  // namespace vtm::io::detail

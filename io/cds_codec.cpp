// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/cds_codec.h"

#include <bit>
#include <nlohmann/json.hpp>

#include "kernel/error.h"

namespace vtm::io::detail {
namespace {

void put_u64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}
void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}
std::uint64_t get_u64(std::string_view b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(b[at + i])) << (8 * i);
  return v;
}
std::uint32_t get_u32(std::string_view b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i)
    v |= static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + i])) << (8 * i);
  return v;
}

std::string encode_doubles(const std::vector<double>& values) {
  std::string out;
  out.reserve(8 * values.size());
  for (double d : values) put_u64(out, std::bit_cast<std::uint64_t>(d));
  return out;
}
std::optional<std::vector<double>> decode_doubles(std::string_view bytes) {
  if (bytes.size() % 8 != 0) return std::nullopt;
  std::vector<double> out;
  for (std::size_t at = 0; at < bytes.size(); at += 8)
    out.push_back(std::bit_cast<double>(get_u64(bytes, at)));
  return out;
}

using kernel::Vec3;
Vec3 vec(const std::vector<double>& d, std::size_t at) { return {d[at], d[at + 1], d[at + 2]}; }
void push(std::vector<double>& d, Vec3 v) { d.insert(d.end(), {v.x, v.y, v.z}); }

}  // namespace

std::string encode_points(const std::vector<Vec3>& points) {
  std::vector<double> d;
  d.reserve(3 * points.size());
  for (const Vec3& p : points) push(d, p);
  return encode_doubles(d);
}

std::optional<std::vector<Vec3>> decode_points(std::string_view bytes) {
  const auto d = decode_doubles(bytes);
  if (!d || d->size() % 3 != 0) return std::nullopt;
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < d->size(); i += 3) out.push_back(vec(*d, i));
  return out;
}

std::string encode_triangles(const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  std::string out;
  out.reserve(12 * triangles.size());
  for (const auto& t : triangles)
    for (std::uint32_t v : t) put_u32(out, v);
  return out;
}

std::optional<std::vector<std::array<std::uint32_t, 3>>> decode_triangles(std::string_view bytes) {
  if (bytes.size() % 12 != 0) return std::nullopt;
  std::vector<std::array<std::uint32_t, 3>> out;
  for (std::size_t at = 0; at < bytes.size(); at += 12)
    out.push_back({get_u32(bytes, at), get_u32(bytes, at + 4), get_u32(bytes, at + 8)});
  return out;
}

std::string encode_ids(const std::vector<std::uint32_t>& ids) {
  std::string out;
  out.reserve(4 * ids.size());
  for (std::uint32_t v : ids) put_u32(out, v);
  return out;
}
std::optional<std::vector<std::uint32_t>> decode_ids(std::string_view bytes) {
  if (bytes.size() % 4 != 0) return std::nullopt;
  std::vector<std::uint32_t> out;
  out.reserve(bytes.size() / 4);
  for (std::size_t at = 0; at < bytes.size(); at += 4) out.push_back(get_u32(bytes, at));
  return out;
}

std::string encode_surface_params(const kernel::Surface& surface) {
  struct Visitor {
    std::vector<double> operator()(const kernel::Plane& p) const {
      std::vector<double> d;
      push(d, p.origin);
      push(d, p.normal);
      return d;
    }
    std::vector<double> operator()(const kernel::Cylinder& c) const {
      std::vector<double> d;
      push(d, c.origin);
      push(d, c.axis);
      d.push_back(c.radius);
      return d;
    }
    std::vector<double> operator()(const kernel::Cone& c) const {
      std::vector<double> d;
      push(d, c.apex);
      push(d, c.axis);
      d.push_back(c.half_angle);
      return d;
    }
    std::vector<double> operator()(const kernel::Sphere& s) const {
      std::vector<double> d;
      push(d, s.center);
      d.push_back(s.radius);
      return d;
    }
    std::vector<double> operator()(const kernel::Torus& t) const {
      std::vector<double> d;
      push(d, t.center);
      push(d, t.axis);
      d.insert(d.end(), {t.major_radius, t.minor_radius});
      return d;
    }
    std::vector<double> operator()(const kernel::FreeForm&) const { return {}; }
  };
  return encode_doubles(std::visit(Visitor{}, surface));
}

std::optional<kernel::Surface> decode_surface(std::string_view kind, std::string_view params) {
  const auto d = decode_doubles(params);
  if (!d) return std::nullopt;
  const std::size_t n = d->size();
  if (kind == "plane" && n == 6) return kernel::Plane{vec(*d, 0), vec(*d, 3)};
  if (kind == "cylinder" && n == 7) return kernel::Cylinder{vec(*d, 0), vec(*d, 3), (*d)[6]};
  if (kind == "cone" && n == 7) return kernel::Cone{vec(*d, 0), vec(*d, 3), (*d)[6]};
  if (kind == "sphere" && n == 4) return kernel::Sphere{vec(*d, 0), (*d)[3]};
  if (kind == "torus" && n == 8) return kernel::Torus{vec(*d, 0), vec(*d, 3), (*d)[6], (*d)[7]};
  if (kind == "freeform" && n == 0) return kernel::FreeForm{};
  return std::nullopt;
}

std::string encode_strings(const std::vector<std::string>& strings) {
  try {
    return nlohmann::json(strings).dump();
  } catch (const nlohmann::json::exception& e) {
    throw ContractError(std::string("CDS store: a provenance name is not valid UTF-8: ") +
                        e.what());
  }
}

std::optional<std::vector<std::string>> decode_strings(std::string_view json) {
  const nlohmann::json j = nlohmann::json::parse(json, nullptr, false);
  if (j.is_discarded() || !j.is_array()) return std::nullopt;
  std::vector<std::string> out;
  for (const nlohmann::json& s : j) {
    if (!s.is_string()) return std::nullopt;
    out.push_back(s.get<std::string>());
  }
  return out;
}

}  // namespace vtm::io::detail

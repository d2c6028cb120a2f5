// SPDX-License-Identifier: AGPL-3.0-or-later
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <string_view>

#include "io/stl.h"
#include "kernel/error.h"

namespace vtm::io {
namespace {

using kernel::Vec3;

[[noreturn]] void bad(const std::filesystem::path& file, const std::string& cause) {
  throw InputError(fmt::format("read_stl: '{}': {}", file.string(), cause));
}

std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(fmt::format("read_stl: cannot open '{}'", file.string()));
  std::string data{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw IoError(fmt::format("read_stl: cannot read '{}'", file.string()));
  return data;
}

// Welds corners by exact coordinates (a sorted map: deterministic, O(n log n)).
class Welder {
 public:
  std::uint32_t add(Vec3 p) {
    const auto [it, inserted] = index_.try_emplace(p, static_cast<std::uint32_t>(out_.points.size()));
    if (inserted) out_.points.push_back(p);
    return it->second;
  }
  void triangle(Vec3 a, Vec3 b, Vec3 c) { out_.triangles.push_back({add(a), add(b), add(c)}); }
  StlSurface take() { return std::move(out_); }

 private:
  std::map<Vec3, std::uint32_t> index_;
  StlSurface out_;
};

float float_at(const std::string& data, std::size_t at) {
  float f = 0;
  std::memcpy(&f, data.data() + at, sizeof f);  // little-endian hosts only (x86, arm64)
  return f;
}

std::optional<std::uint32_t> binary_count(const std::string& data) {
  if (data.size() < 84) return std::nullopt;
  std::uint32_t n = 0;
  std::memcpy(&n, data.data() + 80, sizeof n);
  if (data.size() != 84 + 50ull * n) return std::nullopt;
  return n;
}

void read_binary(const std::filesystem::path& file, const std::string& data, std::uint32_t n, Welder& w) {
  for (std::uint32_t t = 0; t < n; ++t) {
    const std::size_t at = 84 + 50ull * t + 12;  // skip the normal
    std::array<Vec3, 3> v;
    for (int k = 0; k < 3; ++k) {
      v[k] = {float_at(data, at + 12 * k), float_at(data, at + 12 * k + 4), float_at(data, at + 12 * k + 8)};
      if (!std::isfinite(v[k].x) || !std::isfinite(v[k].y) || !std::isfinite(v[k].z))
        bad(file, fmt::format("triangle {} has a non-finite corner", t + 1));
    }
    w.triangle(v[0], v[1], v[2]);
  }
}

std::string_view next_word(std::string_view& s) {
  std::size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  std::size_t j = i;
  while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
  const std::string_view word = s.substr(i, j - i);
  s.remove_prefix(j);
  return word;
}

bool is_vertex(std::string_view w) {
  if (w.size() != 6) return false;
  for (std::size_t i = 0; i < 6; ++i)
    if (std::tolower(static_cast<unsigned char>(w[i])) != "vertex"[i]) return false;
  return true;
}

void read_ascii(const std::filesystem::path& file, std::string_view text, Welder& w) {
  std::vector<Vec3> corners;
  std::size_t line = 0;
  while (!text.empty()) {
    const std::size_t eol = std::min(text.find('\n'), text.size());
    std::string_view rest = text.substr(0, eol);
    text.remove_prefix(std::min(eol + 1, text.size()));
    ++line;
    if (!is_vertex(next_word(rest))) continue;
    double xyz[3];
    for (double& c : xyz) {
      const std::string_view word = next_word(rest);
      const auto r = std::from_chars(word.data(), word.data() + word.size(), c);
      if (r.ec != std::errc() || r.ptr != word.data() + word.size() || !std::isfinite(c))
        bad(file, fmt::format("line {}: vertex coordinate '{}' is not a finite number", line, word));
    }
    corners.push_back({xyz[0], xyz[1], xyz[2]});
  }
  if (corners.size() % 3 != 0)
    bad(file, fmt::format("ASCII STL with {} vertices (not a multiple of 3)", corners.size()));
  for (std::size_t i = 0; i < corners.size(); i += 3) w.triangle(corners[i], corners[i + 1], corners[i + 2]);
}

}  // namespace

StlSurface read_stl(const std::filesystem::path& file) {
  const std::string data = read_all(file);
  Welder w;
  if (const auto n = binary_count(data))
    read_binary(file, data, *n, w);
  else
    read_ascii(file, data, w);
  StlSurface s = w.take();
  if (s.triangles.empty()) bad(file, "no triangle");
  return s;
}

}  // namespace vtm::io

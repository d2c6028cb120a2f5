// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/file_hash.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <vector>

#include "kernel/error.h"

namespace vtm::io {

std::string Fnv1a64::hex() const {
  std::array<char, 17> text{};
  std::snprintf(text.data(), text.size(), "%016llx", static_cast<unsigned long long>(h_));
  return std::string(text.data(), 16);
}

std::string file_hash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError("cannot open " + file.string() + " to hash it");
  Fnv1a64 h;
  std::vector<char> block(1 << 20);
  while (in) {
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    h.feed(std::string_view(block.data(), static_cast<std::size_t>(in.gcount())));
  }
  if (in.bad()) throw IoError("cannot read " + file.string() + " to hash it");
  return h.hex();
}

}  // namespace vtm::io

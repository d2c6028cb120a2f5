// SPDX-License-Identifier: AGPL-3.0-or-later
/// FNV-1a 64: the hash vtmesh records of a model's source (io/openscad.h model_source_hash)
/// and of the decks of a run (so that `vtmesh update` finds a deck edited since it was
/// written, and never splices into it).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace vtm::io {

/// The running hash: feed bytes in any number of pieces; the same bytes give the same hex().
class Fnv1a64 {
 public:
  void feed(std::string_view bytes) {
    for (const char c : bytes) {
      h_ ^= static_cast<unsigned char>(c);
      h_ *= 0x100000001b3ULL;  // FNV-1a 64 prime
    }
  }
  /// 16 lowercase hex digits.
  std::string hex() const;

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;  // FNV-1a 64 offset basis
};

/// The hash of a file's bytes, read in blocks. Throws IoError naming the file if it cannot be
/// opened or read.
std::string file_hash(const std::filesystem::path& file);

}  // namespace vtm::io

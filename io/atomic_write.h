// SPDX-License-Identifier: AGPL-3.0-or-later
/// Atomic replacement of one output file (architecture: "Failure": a failed write leaves the
/// run folder exactly as it was).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace vtm::io {

/// Calls `write(tmp)` with tmp = `file` + ".tmp" in the same folder, then renames tmp over
/// `file` (atomic on POSIX: readers see the old file or the complete new one).
/// `companions` are suffixes of files that the writer may create next to tmp (e.g. SQLite's
/// "-journal"); like tmp itself they are removed before the call if a crashed earlier write
/// left them, and after a failure.
/// Pre: `write` creates tmp and throws on failure.
/// Throws IoError naming `operation` and `file` if the folder does not exist, a stale path is
/// not a regular file or cannot be removed, or the rename fails; rethrows what `write`
/// throws. On every failure `file` is untouched and tmp is removed.
void write_atomically(const std::filesystem::path& file, const std::string& operation,
                      const std::function<void(const std::filesystem::path& tmp)>& write,
                      const std::vector<std::string>& companions = {});

/// write_atomically of a text file holding exactly `text` (e.g. a JSON report).
/// Throws IoError naming `operation` and `file` if it cannot be written; `file` is then
/// untouched.
void write_text_atomically(const std::filesystem::path& file, std::string_view text, const std::string& operation);

}  // namespace vtm::io

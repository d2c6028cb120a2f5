// SPDX-License-Identifier: AGPL-3.0-or-later
#include "io/atomic_write.h"

#include <fcntl.h>
#include <fstream>
#include <unistd.h>

#include "kernel/error.h"

namespace vtm::io {
namespace {

namespace fs = std::filesystem;

fs::path with_suffix(const fs::path& file, const std::string& suffix) {
  fs::path p = file;
  p += suffix;
  return p;
}

// Removes what a crashed earlier write may have left; refuses to remove anything else.
void remove_stale(const fs::path& stale, const std::string& context) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(stale, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_regular_file(st))
    throw IoError(context + "temporary path '" + stale.string() + "' exists and is not a file");
  if (!fs::remove(stale, ec))
    throw IoError(context + "cannot remove stale '" + stale.string() + "': " + ec.message());
}

// Makes the rename durable; best effort, since the new file is already in place.
void sync_folder(const fs::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void write_atomically(const fs::path& file, const std::string& operation,
                      const std::function<void(const fs::path& tmp)>& write,
                      const std::vector<std::string>& companions) {
  const std::string context = operation + ": '" + file.string() + "': ";
  const fs::path folder = file.parent_path();
  std::error_code ec;
  if (!folder.empty() && !fs::is_directory(folder, ec))
    throw IoError(context + "folder '" + folder.string() + "' does not exist");
  const fs::path tmp = with_suffix(file, ".tmp");
  std::vector<fs::path> leftovers{tmp};
  for (const std::string& suffix : companions) leftovers.push_back(with_suffix(tmp, suffix));
  for (const fs::path& p : leftovers) remove_stale(p, context);
  const auto clean_up = [&] {
    for (const fs::path& p : leftovers) fs::remove(p, ec);
  };
  try {
    write(tmp);
  } catch (...) {
    clean_up();
    throw;
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    clean_up();
    throw IoError(context + "cannot rename '" + tmp.string() + "' to it: " + ec.message());
  }
  sync_folder(folder);
}

void write_text_atomically(const fs::path& file, std::string_view text, const std::string& operation) {
  write_atomically(file, operation, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (!out.flush()) throw IoError(operation + ": cannot write '" + tmp.string() + "'");
  });
}

}  // namespace vtm::io

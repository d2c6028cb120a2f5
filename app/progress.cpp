// SPDX-License-Identifier: AGPL-3.0-or-later
#include "app/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <iostream>

namespace vtm::app {

Progress Progress::on_terminal(int stages) { return Progress(std::cerr, isatty(STDERR_FILENO) == 1, stages); }

void Progress::stage(const std::string& what) {
  ++done_;
  if (!enabled_) return;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  // Carriage return and erase-line: the status line is rewritten in place.
  out_ << fmt::format("\r\x1b[Kvtmesh: [{}/{}] {} ... {:.1f} s", done_, stages_, what, s) << std::flush;
  shown_ = true;
}

void Progress::finish() {
  if (enabled_ && shown_) out_ << "\r\x1b[K" << std::flush;
  shown_ = false;
}

}  // namespace vtm::app

// SPDX-License-Identifier: AGPL-3.0-or-later
#include "kernel/build_model.h"
#include "kernel/mesh_cleanup.h"

#include <chrono>
#include <string>

#include "kernel/boolean_eval.h"
#include "kernel/csg_tree.h"
#include "kernel/error.h"
#include "kernel/point_snap.h"
#include "kernel/solid_program.h"

namespace vtm::kernel {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

BuildResult build_model(std::string_view csg_text, std::string_view source, const BrepOptions& options) {
  BuildResult r;
  auto t0 = std::chrono::steady_clock::now();
  const CsgNode root = parse_csg(csg_text, source);  // messages already name the source
  r.timings.parse_s = seconds_since(t0);
  try {
    t0 = std::chrono::steady_clock::now();
    SolidProgram program = flatten_csg(root);
    snap_points(program);  // faces meant to coincide, a rounding apart, meet exactly
    r.primitives = program.leaves.size();
    r.timings.flatten_s = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const TriangleSoup soup = canonical_order(evaluate_booleans(program));  // the same bytes every run
    r.timings.boolean_s = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    r.model = build_brep(soup, program, options);
    r.timings.brep_s = seconds_since(t0);
  } catch (const InputError& e) {
    throw InputError(std::string(source) + ": " + e.what());
  }
  return r;
}

}  // namespace vtm::kernel

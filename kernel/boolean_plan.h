// SPDX-License-Identifier: AGPL-3.0-or-later
/// The order of work for one n-ary boolean node: which operands need a corefinement with the
/// accumulator, which can be gathered into one corefinement, and which need none at all.
/// Decided from bounding boxes only, so it is cheap, deterministic and exact-safe: a box here
/// always encloses its solid (it may be larger, never smaller).
///
/// Folding a node left to right costs one corefinement per operand on an accumulator that
/// grows. But solids whose boxes are apart do not meet, so:
///  - union: an operand apart from the accumulator is simply added to it (its surface is a
///    new connected component of the result); a run of consecutive operands pairwise apart
///    from one another is one solid of several components, A u B u C = A u (B u C) with
///    B u C their plain concatenation, so the run costs ONE corefinement;
///  - difference: a tool apart from the accumulator removes nothing and is skipped; a run of
///    tools pairwise apart is subtracted at once, A - B - C = A - (B u C);
///  - intersection: no grouping (A n (B u C) is not A n B n C); one operand at a time.
/// "Apart" is strict, with a small margin: boxes that touch or share a face are NOT apart,
/// since solids sharing a face must be merged (union) or cut (difference) by a corefinement.
/// CGAL's corefine_and_compute_* accept an operand of several connected components as long as
/// it bounds a volume (closed, not self-intersecting, consistently oriented), which closed,
/// outward components that do not meet do.
#pragma once

#include <cstdint>
#include <vector>

#include "kernel/vec3.h"

namespace vtm::kernel {

/// An axis-aligned box; empty when lo > hi on some axis (the default).
struct Box3 {
  Vec3 lo{1.0, 1.0, 1.0};
  Vec3 hi{-1.0, -1.0, -1.0};
  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  void add(const Box3& b);  // grow to enclose b
  void add(const Vec3& lo_p, const Vec3& hi_p);
};

/// True when the boxes are separated on some axis by more than `margin` times the larger
/// box diagonal (touching boxes are not apart). An empty box is apart from every box.
bool boxes_apart(const Box3& a, const Box3& b, double margin = 1e-9);

enum class PlanOp { Union, Difference, Intersection };

/// One step on the accumulator (which starts as operand 0).
struct PlanStep {
  enum class Kind {
    Add,      // union: concatenate the operand to the accumulator, no corefinement
    Skip,     // difference: the tool is apart from the accumulator, nothing to do
    Combine,  // one corefinement of the accumulator with the concatenation of `operands`
  };
  Kind kind = Kind::Combine;
  std::vector<std::uint32_t> operands;  // indices into the operand list, ascending (>= 1)
  friend bool operator==(const PlanStep&, const PlanStep&) = default;
};

/// Pre: boxes.size() >= 1; boxes[i] encloses operand i (boxes[0] is the first operand, the
/// base of a difference). Post: every operand 1..n-1 appears in exactly one step, steps in
/// operand order except that the operands of a run that miss the accumulator come just
/// before the run's Combine; grouping greedy over consecutive operands (see above). With
/// `group == false` every operand gets a Combine step of its own (the plain left fold).
std::vector<PlanStep> plan_boolean(PlanOp op, const std::vector<Box3>& boxes, bool group = true);

}  // namespace vtm::kernel

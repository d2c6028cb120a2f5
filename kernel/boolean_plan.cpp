// SPDX-License-Identifier: AGPL-3.0-or-later
#include "kernel/boolean_plan.h"

#include <algorithm>

#include "kernel/error.h"

namespace vtm::kernel {

void Box3::add(const Vec3& lo_p, const Vec3& hi_p) {
  if (empty()) {
    lo = lo_p;
    hi = hi_p;
    return;
  }
  lo = {std::min(lo.x, lo_p.x), std::min(lo.y, lo_p.y), std::min(lo.z, lo_p.z)};
  hi = {std::max(hi.x, hi_p.x), std::max(hi.y, hi_p.y), std::max(hi.z, hi_p.z)};
}

void Box3::add(const Box3& b) {
  if (!b.empty()) add(b.lo, b.hi);
}

bool boxes_apart(const Box3& a, const Box3& b, double margin) {
  if (a.empty() || b.empty()) return true;
  const double gap = margin * std::max(distance(a.lo, a.hi), distance(b.lo, b.hi));
  for (int k = 0; k < 3; ++k)
    if (a.hi[k] + gap < b.lo[k] || b.hi[k] + gap < a.lo[k]) return true;
  return false;
}

namespace {

bool apart_from_all(const Box3& b, const std::vector<Box3>& boxes, const std::vector<std::uint32_t>& members) {
  return std::all_of(members.begin(), members.end(), [&](std::uint32_t m) { return boxes_apart(b, boxes[m]); });
}

/// Union or difference: the greedy runs described in the header.
std::vector<PlanStep> plan_grouped(PlanOp op, const std::vector<Box3>& boxes) {
  std::vector<PlanStep> steps;
  Box3 acc = boxes[0];  // encloses the accumulator at every step
  const auto n = static_cast<std::uint32_t>(boxes.size());
  std::uint32_t i = 1;
  while (i < n) {
    if (boxes_apart(boxes[i], acc)) {
      steps.push_back({op == PlanOp::Union ? PlanStep::Kind::Add : PlanStep::Kind::Skip, {i}});
      if (op == PlanOp::Union) acc.add(boxes[i]);
      ++i;
      continue;
    }
    PlanStep group{PlanStep::Kind::Combine, {i}};
    std::vector<PlanStep> apart;  // later operands of the run that miss the accumulator
    std::uint32_t j = i + 1;
    for (; j < n && apart_from_all(boxes[j], boxes, group.operands); ++j) {
      if (!boxes_apart(boxes[j], acc)) {
        group.operands.push_back(j);
        continue;
      }
      apart.push_back({op == PlanOp::Union ? PlanStep::Kind::Add : PlanStep::Kind::Skip, {j}});
      if (op == PlanOp::Union) acc.add(boxes[j]);  // later operands must see it as part of acc
    }
    // The run's operands are pairwise apart, so adding the ones that miss the accumulator
    // before the run's corefinement changes nothing the corefinement sees.
    for (PlanStep& s : apart) steps.push_back(std::move(s));
    if (op == PlanOp::Union)
      for (std::uint32_t m : group.operands) acc.add(boxes[m]);
    steps.push_back(std::move(group));
    i = j;
  }
  return steps;
}

}  // namespace

std::vector<PlanStep> plan_boolean(PlanOp op, const std::vector<Box3>& boxes, bool group) {
  VTM_REQUIRE(!boxes.empty(), "plan_boolean: no operands");
  if (group && op != PlanOp::Intersection) return plan_grouped(op, boxes);
  std::vector<PlanStep> steps;
  for (std::uint32_t i = 1; i < boxes.size(); ++i) steps.push_back({PlanStep::Kind::Combine, {i}});
  return steps;
}

}  // namespace vtm::kernel

// SPDX-License-Identifier: AGPL-3.0-or-later
/// Random thin-walled parts as OpenSCAD text, for property tests of `vtmesh mesh` (issue 8)
/// and for `scripts/shapes` (through the `vtmesh_shapes` program, tests/shapes_main.cpp).
///
/// A part is a base plate with features, built in the plate's own frame (u, v, w) — the plate
/// is [0, L] x [0, W] x [0, T] — and turned as a whole so that its normal w lies along x, y or
/// z. Features, drawn at random (kinds in feature_kinds()):
///   wall, rib        boxes standing on the plate (on top or hanging below), along u or v, at
///                    the plate's edge (flush with its side face, standing on it, reaching
///                    below it, or outside it against the side face) or inside it; they run into
///                    each other (T-, X- and L-junctions, a rib into an end wall) or stay apart
///   stiffener        a rib along w against a wall's face, standing on the plate
///   gusset           a triangular prism (linear_extrude of a polygon) in the corner of the plate
///                    and a wall, exact or padded into both
///   boss, bored_boss a cylinder on either face, the bored one with a hole through it and the
///                    plate
///   round_hole, rect_hole, through_pocket   cuts through the plate ($fn 16..32 for circles)
///   top_pocket, bottom_pocket               blind cuts from either face, depth 0.3..0.45 T
///   notch            a rectangular cut through the plate at one of its edges (or corners)
/// A cut applies to the whole part, or only to the plate (then a member above it bridges it).
/// Each cut and boss is placed apart from everything (>= 3 mm), touching a feature (sharing a
/// side or tangent to it), straddling a feature's side, or anywhere; the tags of a part record
/// which of these relations and junctions it has.
/// Sizes: L, W in [30, 200], wall and plate thickness in [2, 8]; every number is a multiple of
/// 0.01 printed with "{:.2f}".
/// Guarantees: the part is one connected solid (checked on a 2D raster of the plate: the plate
/// stays one piece under its through cuts and every added feature keeps contact with what it
/// stands on), and every feature changes the solid (a cut removes plate material, no member
/// lies inside another). Only union, difference, translate, rotate, cube, cylinder and
/// linear_extrude(polygon) are written.
/// Determinism: std::mt19937_64 mapped to ranges by our own code (io/fuzz_sampler.h), so a seed
/// gives the same text on every platform.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace vtm::test {

struct ShapeOptions {
  int max_features = 6;  // features besides the plate: 1..max_features, drawn uniformly
};

/// One feature of a part: its kind (see feature_kinds()) and its OpenSCAD statement in the
/// plate's frame.
struct PartFeature {
  std::string kind;
  std::string scad;
};

struct RandomPart {
  std::uint64_t seed = 0;
  char normal = 'z';                    // the world axis of the plate's normal
  double length = 0, width = 0, thickness = 0;  // L, W, T of the plate
  std::vector<PartFeature> added;       // unioned with the plate
  std::vector<PartFeature> plate_cuts;  // cut from the plate only
  std::vector<PartFeature> cuts;        // cut from the whole part
  std::set<std::string> tags;           // kinds present, relations (feature_relations()), normal_x|y|z

  /// The part as an OpenSCAD file: a comment naming the seed, then one solid.
  std::string to_scad() const;
};

/// The part of `seed`. Post: same seed and options -> same part on any platform.
/// Pre: options.max_features >= 1.
RandomPart random_part(std::uint64_t seed, const ShapeOptions& options = {});

/// The seed of part `index` of a campaign started from `base` (scripts/shapes):
/// base * 1000003 + index.
std::uint64_t campaign_seed(std::uint64_t base, std::uint64_t index);

/// Every feature kind random_part draws (the plate included).
const std::vector<std::string>& feature_kinds();
/// Every relation tag random_part records: apart, touching, overlapping, t_junction,
/// x_junction, l_junction, rib_into_end_wall, parallel_overlap.
const std::vector<std::string>& feature_relations();

}  // namespace vtm::test

// SPDX-License-Identifier: AGPL-3.0-or-later
/// The CSG tree reduced to what the boolean evaluator needs: n-ary union, difference and
/// intersection over leaves that are closed polygon meshes in world coordinates, each named
/// persistently.
///
/// Reduction (flatten_csg):
///  - group, union, color, render: one n-ary union; nested unions merge into their parent.
///  - multmatrix: composed into the leaves below it (after snapping, see below).
///  - difference: child 0 is the base (a union of its items), every later child is a tool;
///    tools are flattened into one list since A - (B u C) = A - B - C.
///  - intersection: every child is one operand (a union of its items).
///  - linear_extrude / rotate_extrude of a 2D tree: an extrusion maps each 2D boolean
///    operation onto the same 3D operation (extrude(A - B) = extrude(A) - extrude(B), and so
///    for union and intersection), so the 2D tree becomes a 3D tree whose leaves are the
///    extrusions of single rings; a ring marked `hole` is subtracted from its shape.
///
/// Persistent names (architecture "Names"; paper §4.1): a leaf's name is the path of roles
/// from the root, e.g. `difference0/base/cube1`, and a primitive face's name appends its
/// label: `difference0/base/cube1:zmax`. Within one list (the items of a union, the base,
/// the tools, an intersection operand) an item is numbered among the items of the SAME KIND
/// only, in tree order. So adding or removing a feature of another kind anywhere in the tree
/// (OpenSCAD drops a false `if` branch from the .csg and every later sibling moves up one
/// place) renames nothing else, a difference keeps its name when its last tool goes, and
/// parameter values never enter a name. Limitation: two features of the same kind in one
/// list are told apart by their order, so removing the first renames the second; the change
/// reasoner (§4.1.1) then matches them by their geometric attributes.
///
/// Matrix snapping (README "Toolchain notes": OpenSCAD: the .csg has 6 significant digits): a 3x3 part that is
/// within 1e-4 (relative) of a scaled rotation is replaced by the exact scaled rotation of its
/// polar decomposition, and entries within 1e-12 of -1, 0 or 1 are snapped.
#pragma once

#include <string>
#include <vector>

#include "kernel/csg_tree.h"
#include "kernel/primitives.h"

namespace vtm::kernel {

/// One primitive in world coordinates: its closed, outward-oriented mesh, and per primitive
/// face the full persistent name and the analytic surface (transformed).
struct SolidLeaf {
  std::string name;         // e.g. "difference[3fa1]0/base/cube1"
  int line = 0;             // line of the primitive in the .csg
  PolyMesh mesh;            // world coordinates; mesh.faces[i].label is the short label
  std::vector<std::string> face_names;  // "<name>:<label>", one per mesh.faces entry
};

struct SolidNode {
  enum class Op { Leaf, Union, Difference, Intersection };
  Op op = Op::Union;
  int leaf = -1;            // index into SolidProgram::leaves when op == Leaf
  int line = 0;             // line of the .csg node
  std::vector<SolidNode> children;  // Difference: children[0] is the base, the rest tools
};

struct SolidProgram {
  SolidNode root;
  std::vector<SolidLeaf> leaves;
};

/// Pre: root as parse_csg returns it.
/// Throws InputError for a model with no 3D object ("2D-only or empty model"), a 2D object
/// outside an extrusion or a 3D object inside one (naming the line).
SolidProgram flatten_csg(const CsgNode& root);

/// The scaled-rotation snap described above, exposed for tests.
Matrix4 snap_matrix(const Matrix4& m);

}  // namespace vtm::kernel

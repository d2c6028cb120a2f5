// SPDX-License-Identifier: AGPL-3.0-or-later
/// Offscreen pictures of a mesh written by write_vtu (io/vtu.h), drawn with VTK
/// (io/vtk_render.cpp, the only translation unit that renders).
///
/// The picture: the outer surface of the mesh (vtkDataSetSurfaceFilter) with every element
/// edge drawn, in a parallel projection whose camera is fit to the mesh's bounding box, on a
/// white background, with a caption (element and cell counts).
///   RenderColor::Cell     every analysis cell (cell data `cell_id`) in its own colour: the
///                         cells in ascending id take the colours of a fixed 20-colour
///                         categorical palette in turn (deterministic; after 20 cells the
///                         palette repeats, lighter).
///   RenderColor::Quality  the scaled Jacobian (cell data `scaled_jacobian`) on a colour bar
///                         titled "Scaled Jacobian", from red (worst) to blue (1), over
///                         [min rounded down to 0.1, 1].
///   RenderColor::Strategy the element type (cell data `element_type`): hexes blue, pyramids
///                         orange, tets green (paper §3.5: the hex cells, the pyramid layer
///                         and the residual cells' tets); anything else grey.
///   RenderView            Iso: from (+x, -y, +z) towards the centre, z up; X, Y, Z: along
///                         the axis (looking towards -x, +y and -z; z up, or y up for Z).
///
/// Debian's VTK draws only through X11 (its offscreen mode still opens a display, and aborts
/// the process when it cannot): render_vtu checks for a display first with Xlib and throws
/// instead. Under `xvfb-run -a` Mesa draws the picture in software.
#pragma once

#include <cstddef>
#include <filesystem>

namespace vtm::io {

enum class RenderColor { Cell, Quality, Strategy };
enum class RenderView { Iso, X, Y, Z };

struct RenderOptions {
  RenderColor color = RenderColor::Cell;
  RenderView view = RenderView::Iso;
  int width = 1200;   // pixels
  int height = 900;
};

/// True if an X display can be opened ($DISPLAY set and the server answers).
bool display_available();

/// Draws the mesh in `vtu` into the PNG file `png` (written atomically).
/// Pre (ContractError): 16 <= width, height <= 8192.
/// Throws InputError naming the file if `vtu` is missing, unreadable, empty or lacks the
/// cell array the colouring needs (cell_id, scaled_jacobian, element_type); IoError if no X display is
/// available ("... needs an X display ...") or the PNG cannot be written.
void render_vtu(const std::filesystem::path& vtu, const std::filesystem::path& png, const RenderOptions& options);

/// What a PNG holds, read back with VTK's PNG reader: its size and how many distinct RGB
/// colours its pixels have (1 for a blank picture).
struct PictureInfo {
  int width = 0;
  int height = 0;
  std::size_t colours = 0;
};

/// Throws InputError naming the file if it is not a readable PNG.
PictureInfo read_picture_info(const std::filesystem::path& png);

}  // namespace vtm::io

// SPDX-License-Identifier: AGPL-3.0-or-later
/// vtmesh render RUN [-o PICTURE.png] [--color cell|quality] [--view iso|x|y|z] [--size WxH]
/// An offscreen picture of RUN/mesh.vtu (io/vtk_render.h): the outer surface with element
/// edges, each analysis cell in its own colour (--color cell, the default) or the scaled
/// Jacobian on a colour bar (--color quality), seen along the isometric diagonal (--view
/// iso, the default) or along x, y or z, --size pixels (default 1200x900), written to
/// PICTURE.png (default RUN/mesh.png).
/// Exit codes: 1 RUN or RUN/mesh.vtu missing or unreadable; 2 a bad --color, --view or
/// --size; 3 no X display (Debian's VTK draws through X11: run it under `xvfb-run -a`).
#pragma once

#include "app/commands.h"

namespace vtm::app {

/// Registers the `render` subcommand; its arguments land in cl.run and cl.render.
void add_render_command(CLI::App& app, CommandLine& cl);

int run_render(const CommandLine& cl);

}  // namespace vtm::app

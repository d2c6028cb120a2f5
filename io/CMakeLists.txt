# SPDX-License-Identifier: AGPL-3.0-or-later
vtm_module(vtm_io PUBLIC vtm_reasoners vtm_hexmesh vtm_vt vtm_kernel
  PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json fmt::fmt ${VTK_LIBRARIES} X11::X11)
# The OpenGL2 factory overrides that offscreen rendering needs are registered here.
vtk_module_autoinit(TARGETS vtm_io MODULES ${VTK_LIBRARIES})

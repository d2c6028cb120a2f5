# SPDX-License-Identifier: AGPL-3.0-or-later
vtm_module(vtm_hexmesh PUBLIC vtm_vt vtm_kernel PRIVATE TetGen::tet fmt::fmt)

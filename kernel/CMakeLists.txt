# SPDX-License-Identifier: AGPL-3.0-or-later
# CGAL stays private: only kernel/cgal_*.cpp include it (the "CGAL wall", README "Toolchain notes": CGAL wall).
vtm_module(vtm_kernel PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL)

# SPDX-License-Identifier: AGPL-3.0-or-later
# Every dependency comes from a Debian package installed by scripts/setup.
# Discovery follows ../shared/design/toolchain.md §1.
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)   # NO_MODULE: CGAL's FindEigen3 defines no target
find_package(SQLite3 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# VTK 9.1: .vtu writing and reading, element quality (Verdict) and offscreen pictures. Debian's
# VTK names MPI::MPI_C in its InteractionStyle targets, which is not installed, so that module
# is left out; an offscreen picture does not need it. Rendering needs vtk_module_autoinit on
# the target that draws (io/CMakeLists.txt).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML FiltersVerdict
  FiltersGeometry RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation IOImage)
# Xlib (libx11-dev, which libvtk9-dev depends on): vtmesh render checks for a display before
# VTK would abort without one.
find_package(X11 REQUIRED)

find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)
if(NOT TARGET TetGen::tet)
  add_library(TetGen::tet UNKNOWN IMPORTED)
  set_target_properties(TetGen::tet PROPERTIES IMPORTED_LOCATION "${TETGEN_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}" INTERFACE_COMPILE_DEFINITIONS TETLIBRARY)
endif()

find_path(LPSOLVE_INCLUDE_DIR lp_lib.h PATH_SUFFIXES lpsolve REQUIRED)
find_library(LPSOLVE_LIBRARY NAMES liblpsolve55_pic.a lpsolve55 REQUIRED)
find_library(COLAMD_LIBRARY NAMES colamd REQUIRED)
if(NOT TARGET LpSolve::lpsolve)
  add_library(LpSolve::lpsolve UNKNOWN IMPORTED)
  set_target_properties(LpSolve::lpsolve PROPERTIES IMPORTED_LOCATION "${LPSOLVE_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LPSOLVE_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${COLAMD_LIBRARY};${CMAKE_DL_LIBS};m")
endif()

if(BUILD_TESTING)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
endif()

# One library per source folder; sources are globbed so that adding a unit needs no CMake edit.
#   vtm_module(<name> [PUBLIC deps...] [PRIVATE deps...])
# A folder with no .cpp yet becomes an INTERFACE library, so the link graph (the allowed
# arrows between modules) is the same before and after its first unit lands.
function(vtm_module name)
  cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB _srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  if(_srcs)
    add_library(${name} STATIC ${_srcs})
    target_include_directories(${name} PUBLIC "${PROJECT_SOURCE_DIR}")
    target_compile_features(${name} PUBLIC cxx_std_20)
    target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE "${PROJECT_SOURCE_DIR}")
    target_compile_features(${name} INTERFACE cxx_std_20)
    target_link_libraries(${name} INTERFACE ${ARG_PUBLIC})
  endif()
endfunction()

# SPDX-License-Identifier: AGPL-3.0-or-later
cmake_minimum_required(VERSION 3.20)
project(vtmesh VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# CTest must come before CGAL: CGAL's config caches BUILD_TESTING=OFF (README "Toolchain notes": CMake).
include(CTest)
include(cmake/Dependencies.cmake)

# -Wno-restrict: GCC 12 reports a false positive inside std::string (GCC bug 105329).
add_compile_options(-Wall -Wextra -Wno-restrict)

add_subdirectory(kernel)
add_subdirectory(vt)
add_subdirectory(reasoners)
add_subdirectory(hexmesh)
add_subdirectory(io)
add_subdirectory(app)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

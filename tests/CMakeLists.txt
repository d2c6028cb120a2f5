# SPDX-License-Identifier: AGPL-3.0-or-later
# One test executable per module (tests/<module>/*_test.cpp), one ctest per TEST_CASE.
# Tests find the models and the binary through compile definitions, never machine paths baked
# into the sources.
find_program(VTM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)

file(GLOB _support CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp")
add_library(vtm_test_support STATIC ${_support})
target_include_directories(vtm_test_support PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(vtm_test_support PUBLIC vtm_io vtm_reasoners vtm_hexmesh vtm_vt vtm_kernel
  Catch2::Catch2 nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(vtm_test_support PUBLIC
  VTM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VTM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  VTM_PYTHON3="${VTM_PYTHON3}"
  VTM_BINARY="$<TARGET_FILE:vtmesh>")

foreach(module kernel vt reasoners hexmesh io app)
  file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp")
  if(_tests)
    add_executable(${module}_tests ${_tests})
    target_link_libraries(${module}_tests PRIVATE vtm_test_support Catch2::Catch2WithMain)
    add_dependencies(${module}_tests vtmesh)
    catch_discover_tests(${module}_tests TEST_PREFIX "${module}:" PROPERTIES TIMEOUT 600)
  endif()
endforeach()
# The CLI is an executable, not a library: its few unit-tested parts are compiled in.
target_sources(app_tests PRIVATE "${PROJECT_SOURCE_DIR}/app/progress.cpp"
  "${PROJECT_SOURCE_DIR}/app/mesh_verification.cpp" "${PROJECT_SOURCE_DIR}/app/mesh_command.cpp"
  "${PROJECT_SOURCE_DIR}/app/pipeline.cpp" "${PROJECT_SOURCE_DIR}/app/mesh_size.cpp" "${PROJECT_SOURCE_DIR}/app/cell_labels.cpp"
  "${PROJECT_SOURCE_DIR}/app/process_heap.cpp" "${PROJECT_SOURCE_DIR}/app/mesh_cds.cpp"
  "${PROJECT_SOURCE_DIR}/app/update_plan.cpp" "${PROJECT_SOURCE_DIR}/app/fuzz_campaign.cpp"
  "${PROJECT_SOURCE_DIR}/app/fuzz_update.cpp")
target_link_libraries(app_tests PRIVATE fmt::fmt)

# Random thin-walled parts (tests/support/shape_generator.h): the generator as a program for
# scripts/shapes, and the property test tests/app/random_parts_test.cpp. That test is hidden
# from Catch2's default run ("[.]"), so catch_discover_tests does not register it; it is
# registered here, one ctest (about 80 s on two cores), disabled when VTMESH_RANDOM_PARTS is OFF.
add_executable(vtmesh_shapes shapes_main.cpp)
target_link_libraries(vtmesh_shapes PRIVATE vtm_test_support)
option(VTMESH_RANDOM_PARTS "Run the random-part property test (app: random parts) in ctest" ON)
add_test(NAME "app:random parts mesh valid or are refused with a reason" COMMAND app_tests "[random_parts]")
set_tests_properties("app:random parts mesh valid or are refused with a reason" PROPERTIES TIMEOUT 900)
if(NOT VTMESH_RANDOM_PARTS)
  set_tests_properties("app:random parts mesh valid or are refused with a reason" PROPERTIES DISABLED TRUE)
endif()

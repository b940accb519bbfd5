find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(core_tests
  test_params.cpp
  test_height_field.cpp
  test_bodies.cpp
  test_floating.cpp
  test_float_pressure.cpp
  test_af.cpp
  test_filter.cpp
  test_reference.cpp
  test_mesh_import.cpp
  test_sphere_fit.cpp
  test_line_read.cpp
  test_backend_choice.cpp
  test_mirrored_water.cpp
  test_rigid.cpp
  test_contact_fit.cpp
  test_filter_exact.cpp
  test_mesh_refusals.cpp
  test_param_ranges.cpp
  test_actions.cpp
  test_wave_lab.cpp
  test_probes.cpp
  test_intensity.cpp
  test_mesh_adopt.cpp
  test_grid_coords.cpp
  # NOTE: the backend decision alone: plain logic over core/params.h, no GL (src/app around it).
  ${PROJECT_SOURCE_DIR}/src/app/backend_choice.cpp)
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
# The committed fixtures (tests/fixtures/param_ranges.txt: the documented parameter ranges).
target_compile_definitions(core_tests PRIVATE SUMYEON_TEST_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
                                             SUMYEON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(core_tests PRIVATE sumyeon_tools GTest::gtest GTest::gtest_main)
if(SUMYEON_SANITIZE)
  target_compile_definitions(core_tests PRIVATE SUMYEON_SANITIZED=1)  # looser time bounds
endif()
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

# water-sim's command-line interface, on the native build and on the WASM build under node,
# and the bit-identical hashes of the two. The WASM build must exist (scripts/test.sh builds
# it first): a missing build fails these tests rather than skipping them.
set(SUMYEON_WEB_BUILD ${PROJECT_SOURCE_DIR}/build/web CACHE PATH "the WASM build folder")
find_program(SUMYEON_NODE node REQUIRED)
add_test(NAME cli_native COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:water-sim>)
add_test(NAME cli_wasm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${SUMYEON_NODE}
  ${SUMYEON_WEB_BUILD}/water-sim.js)
add_test(NAME hash_native_vs_wasm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hash_parity.sh
  $<TARGET_FILE:water-sim> ${SUMYEON_WEB_BUILD}/water-sim.js)
# The docs: every relative Markdown link and #anchor resolves (tests/doc_links.mjs), and the
# generated references (the parameter table, water-sim's flags) are what water-reference
# prints from the core's tables (scripts/reference.mjs; bash scripts/reference.sh rewrites them).
add_test(NAME doc_links COMMAND ${SUMYEON_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/doc_links.mjs ${PROJECT_SOURCE_DIR})
add_test(NAME docs_reference COMMAND ${SUMYEON_NODE} ${PROJECT_SOURCE_DIR}/scripts/reference.mjs --check
  $<TARGET_FILE:water-reference>)
# The room check (issue 21 item 5, scripts/room_check.py): no source file over 500 lines and no
# function over 60 (tables marked `// room-check: table` aside). A file still over the bounds
# may be listed with --allow FILE (none is now); the check fails once an allowed file is within
# them until its entry here is removed, so the list only shrinks. room_check_selftest runs the
# script on fixtures (a 61-line function reported, a 60-line one not, ...).
find_program(SUMYEON_PYTHON python3 REQUIRED)
add_test(NAME room_check COMMAND ${SUMYEON_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/room_check.py
  --root ${PROJECT_SOURCE_DIR})
add_test(NAME room_check_selftest COMMAND ${SUMYEON_PYTHON}
  ${CMAKE_CURRENT_SOURCE_DIR}/room_check/test_room_check.py ${PROJECT_SOURCE_DIR}/scripts/room_check.py)
# Each mutant of both lists still applies exactly once (scripts/mutate.py --list): a list whose
# edits no longer match the source cannot run (SUMYEON_MUTATE=1), so a change of the code that
# a mutant names must update the mutant too.
foreach(list mutants mutants_web)
  add_test(NAME mutants_apply_${list} COMMAND ${SUMYEON_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/mutate.py --list
           --file ${CMAKE_CURRENT_SOURCE_DIR}/mutation/${list}.txt)
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gpu/CMakeLists.txt AND "src/gpu" IN_LIST SUMYEON_MODULES)
  add_subdirectory(gpu)
endif()

# The soak: random bodies at extreme parameters, every step finite and bounded, memory flat.
# A short run here (a few seconds; the sanitizer build runs fewer steps); scripts/soak.sh runs
# a million steps. The default form of equation (3), `body`, is pinned: the other forms
# diverge at AF at its limits (see scripts/soak.sh).
add_executable(water-soak soak/water_soak.cpp)
target_link_libraries(water-soak PRIVATE sumyeon_core)
set(SUMYEON_SOAK_STEPS 200000 CACHE STRING "steps of the CTest soak")
add_test(NAME soak_short COMMAND water-soak --steps ${SUMYEON_SOAK_STEPS} --grid 48 --seed 7
  --segment 5000 --bound 1000 --open 1 --params afForm=body)
# Closed water (Dp 1 with walls) too: there only finiteness is asked.
add_test(NAME soak_short_closed COMMAND water-soak --steps ${SUMYEON_SOAK_STEPS} --grid 48 --seed 8
  --segment 5000 --bound 1e30 --params afForm=body)

# The orbit camera (src/render/camera.h): plain geometry, no GL context.
if(TARGET sumyeon_render)
  add_executable(camera_tests test_camera.cpp)
  target_link_libraries(camera_tests PRIVATE sumyeon_render GTest::gtest GTest::gtest_main)
  gtest_discover_tests(camera_tests DISCOVERY_TIMEOUT 60)
endif()

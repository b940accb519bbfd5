# GPU-path tests: the fragment passes against the CPU reference in a hidden ES 3.0 context.
# NOTE: they need a display: run ctest under xvfb-run -a. Without a context they FAIL.
if(NOT TARGET sumyeon_gpu_headless)
  message(STATUS "GPU tests not built: src/gpu is not in SUMYEON_MODULES")
  return()
endif()
add_executable(gpu_tests
  test_gpu_convolve.cpp
  test_gpu_caustics.cpp
  test_gpu_contact.cpp
  test_gpu_floating.cpp
  test_gpu_lab.cpp
  test_gpu_probes.cpp
  test_gpu_scene.cpp
  test_gpu_state.cpp
  test_mesh_budget.cpp
  gpu_equivalence.cpp)
target_link_libraries(gpu_tests PRIVATE sumyeon_tools sumyeon_render sumyeon_gpu_headless GTest::gtest GTest::gtest_main)
if(TARGET sumyeon_app)  # the page's App through a lost context (test_gpu_lab.cpp)
  target_link_libraries(gpu_tests PRIVATE sumyeon_app)
  target_compile_definitions(gpu_tests PRIVATE SUMYEON_TEST_APP=1)
endif()
gtest_discover_tests(gpu_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gpu)

# water-sim --backend gpu natively against cpu, and the WASM build's refusal of gpu.
add_test(NAME water_sim_backend_gpu COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim_backend_test.sh
  $<TARGET_FILE:water-sim> ${SUMYEON_WEB_BUILD}/water-sim.js)
set_tests_properties(water_sim_backend_gpu PROPERTIES LABELS gpu)

# The native window's --setup (issue 22): a gallery setup and a file, flags winning, bad input.
if(TARGET sumyeon-app)
  add_test(NAME app_setup COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app_setup_test.sh $<TARGET_FILE:sumyeon-app>)
  set_tests_properties(app_setup PROPERTIES LABELS gpu)
endif()

# GPU-path tests: the fragment passes against the CPU reference in a hidden ES 3.0 context.
# NOTE: they need a display: run ctest under xvfb-run -a. Without a context they FAIL.
if(NOT TARGET sumyeon_gpu_headless)
  message(STATUS "GPU tests not built: src/gpu is not in SUMYEON_MODULES")
  return()
endif()
add_executable(gpu_tests
  test_gpu_convolve.cpp
  test_gpu_contact.cpp
  test_gpu_scene.cpp
  test_gpu_state.cpp)
target_link_libraries(gpu_tests PRIVATE sumyeon_tools sumyeon_gpu_headless GTest::gtest GTest::gtest_main)
gtest_discover_tests(gpu_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gpu)

find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(core_tests
  test_params.cpp
  test_height_field.cpp
  test_bodies.cpp)
target_link_libraries(core_tests PRIVATE sumyeon_tools GTest::gtest GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gpu/CMakeLists.txt AND "src/gpu" IN_LIST SUMYEON_MODULES)
  add_subdirectory(gpu)
endif()

set(  core_tests_TESTS)

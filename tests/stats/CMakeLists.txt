add_executable(stats_test stats_test.cpp)
target_link_libraries(stats_test PRIVATE c2f_stats GTest::gtest_main c2f_warnings)
gtest_discover_tests(stats_test)

add_executable(geometry_test angles_test.cpp pose_test.cpp camera_model_test.cpp)
target_link_libraries(geometry_test PRIVATE c2f_geometry GTest::gtest_main c2f_warnings)
gtest_discover_tests(geometry_test)

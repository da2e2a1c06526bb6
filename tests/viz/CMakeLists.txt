# The pictures of trials, drawn from the db tests' example database (tests/db/example_db.hpp).
add_executable(viz_test pictures_test.cpp)

target_link_libraries(viz_test PRIVATE c2f_viz c2f_db_example opencv_imgcodecs GTest::gtest_main c2f_warnings)
gtest_discover_tests(viz_test)

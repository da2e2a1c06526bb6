# The pictures of trials, drawn from the db tests' example database (tests/db/example_db.hpp).
add_executable(viz_test pictures_test.cpp ${PROJECT_SOURCE_DIR}/tests/db/example_db.cpp)
target_include_directories(viz_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/db)
target_link_libraries(viz_test PRIVATE c2f_viz opencv_imgcodecs GTest::gtest_main c2f_warnings)
gtest_discover_tests(viz_test)

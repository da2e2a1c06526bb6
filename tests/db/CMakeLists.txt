# The database library alone (the `c2f db` command is tested with the app: tests/app).
# The example database the tests (here and in tests/app) query.
add_library(c2f_db_example STATIC example_db.cpp)
target_include_directories(c2f_db_example PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(c2f_db_example PUBLIC c2f_db GTest::gtest PRIVATE fmt::fmt c2f_warnings)

add_executable(db_test
  database_test.cpp
  logger_test.cpp
  queries_test.cpp
  reliability_test.cpp
  merge_test.cpp
  bt_observer_test.cpp)
target_link_libraries(db_test PRIVATE c2f_db c2f_db_example c2f_bt fmt::fmt nlohmann_json::nlohmann_json
                                      GTest::gtest_main c2f_warnings)
gtest_discover_tests(db_test DISCOVERY_TIMEOUT 30)

# `db_example`: writes the tests' example database to a file (for the documentation's examples).
add_executable(db_example db_example_main.cpp)
target_link_libraries(db_example PRIVATE c2f_db_example fmt::fmt c2f_warnings)

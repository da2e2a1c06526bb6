# cmd_db.cpp's `export TRIAL --btlog` rebuilds the trial's tree with every node type (app/trial_tree.cpp).
set(C2F_DB_BTLOG_SOURCES ${PROJECT_SOURCE_DIR}/src/app/trial_tree.cpp ${PROJECT_SOURCE_DIR}/src/app/node_factory.cpp)
set(C2F_DB_BTLOG_LIBRARIES c2f_groot c2f_nodes c2f_viz)
add_executable(db_test
  database_test.cpp
  logger_test.cpp
  queries_test.cpp
  reliability_test.cpp
  cli_test.cpp
  merge_test.cpp
  example_db.cpp
  ${PROJECT_SOURCE_DIR}/src/app/cmd_db.cpp
  ${C2F_DB_BTLOG_SOURCES})
target_include_directories(db_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(db_test PRIVATE c2f_db fmt::fmt CLI11::CLI11 GTest::gtest_main ${C2F_DB_BTLOG_LIBRARIES})
gtest_discover_tests(db_test DISCOVERY_TIMEOUT 30)

# `db_cli`: the db subcommand alone, for trying the queries without the whole c2f.
add_executable(db_cli db_cli_main.cpp ${PROJECT_SOURCE_DIR}/src/app/cmd_db.cpp ${C2F_DB_BTLOG_SOURCES})
target_include_directories(db_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(db_cli PRIVATE c2f_db fmt::fmt CLI11::CLI11 ${C2F_DB_BTLOG_LIBRARIES})

# `db_example`: writes the tests' example database to a file (for the README's examples).
add_executable(db_example db_example_main.cpp example_db.cpp)
target_link_libraries(db_example PRIVATE c2f_db fmt::fmt GTest::gtest)

# The engine adapter, when c2f_db is built with it (db/CMakeLists.txt).
if(TARGET c2f_bt AND EXISTS ${PROJECT_SOURCE_DIR}/src/bt/transition.hpp)
  target_sources(db_test PRIVATE bt_observer_test.cpp)
endif()

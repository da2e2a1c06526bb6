# Running the c2f binary from a test (also used by tests/groot).
add_library(c2f_cli_test_util STATIC cli_test_util.cpp)
target_include_directories(c2f_cli_test_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(c2f_cli_test_util PRIVATE C2F_BINARY="$<TARGET_FILE:c2f>")
target_link_libraries(c2f_cli_test_util PRIVATE c2f_warnings)

# End-to-end tests of the c2f binary.
add_executable(app_test validate_test.cpp run_test.cpp nodes_test.cpp help_test.cpp
                        rough_edges_test.cpp task_validation_test.cpp)
target_compile_definitions(app_test PRIVATE C2F_BINARY="$<TARGET_FILE:c2f>"
                                            C2F_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(app_test PRIVATE nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs
                                       c2f_cli_test_util GTest::gtest_main c2f_warnings)
add_dependencies(app_test c2f)
gtest_discover_tests(app_test)

# The c2f_app library in-process: the trial session and its tick loop, the rows, reasons and
# captions the backends share, `c2f db` (with `export --btlog`, which needs every node type) and
# each backend's handling of an error while ticking (the MG400 against the fake controller).
add_executable(app_unit_test
  executor_test.cpp skill_event_rows_test.cpp trial_reason_test.cpp progress_test.cpp trial_caption_test.cpp
  running_node_test.cpp trial_session_test.cpp blackboard_target_test.cpp tick_fault_test.cpp
  db_cli_test.cpp db_merge_cli_test.cpp)
target_compile_definitions(app_unit_test PRIVATE C2F_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(app_unit_test PRIVATE c2f_app c2f_db_example c2f_fake_mg400 fmt::fmt
                                            nlohmann_json::nlohmann_json opencv_imgcodecs GTest::gtest_main c2f_warnings)
gtest_discover_tests(app_unit_test DISCOVERY_TIMEOUT 30)

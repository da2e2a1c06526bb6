# The experiment harness: its parts in-process (c2f_app), and the command end to end.
add_executable(experiment_plan_test plan_test.cpp parallel_runner_test.cpp outcome_wire_test.cpp shard_test.cpp
  friction_corner_test.cpp)
target_link_libraries(experiment_plan_test PRIVATE c2f_app tinyxml2::tinyxml2 fmt::fmt GTest::gtest_main c2f_warnings)
gtest_discover_tests(experiment_plan_test)

add_executable(experiment_cli_test cli_test.cpp)
target_compile_definitions(experiment_cli_test PRIVATE C2F_BINARY="$<TARGET_FILE:c2f>")
target_link_libraries(experiment_cli_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main c2f_warnings)
add_dependencies(experiment_cli_test c2f)
gtest_discover_tests(experiment_cli_test PROPERTIES TIMEOUT 600)

# The Slurm acceptance test (issue 17, docs/cluster.md): a 4-shard sweep through a running
# cluster (CI: scripts/slurm-local.sh start; then `ctest -L slurm`). Skipped (exit 77) when no
# cluster answers, so the ordinary test run never needs Slurm.
add_test(NAME slurm_acceptance COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_acceptance.sh $<TARGET_FILE:c2f>)
set_tests_properties(slurm_acceptance PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 1800)

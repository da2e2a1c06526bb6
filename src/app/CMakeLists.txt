# The c2f command line. One source per subcommand (cmd_<name>.cpp); add yours on its own line.
add_executable(c2f
  main.cpp
  registry.cpp
  cmd_version.cpp
  cmd_db.cpp
  cmd_validate.cpp
  cmd_scene.cpp
  cmd_nodes.cpp
  nodes_markdown.cpp
  cmd_run.cpp
  cmd_robot.cpp
  executor.cpp
  node_factory.cpp
  skill_event_rows.cpp
  progress.cpp
)
set_target_properties(c2f PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_include_directories(c2f PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(c2f PRIVATE C2F_VERSION="${PROJECT_VERSION}")
target_link_libraries(c2f PRIVATE
  c2f_bt
  c2f_db
  c2f_viz
  CLI11::CLI11
  fmt::fmt
  nlohmann_json::nlohmann_json
  tinyxml2::tinyxml2
)
# The sim backend of `c2f run` and `c2f demo` (helper F).
target_sources(c2f PRIVATE sim_backend.cpp run_setup.cpp trial_metrics.cpp trial_reason.cpp trial_caption.cpp
                           cmd_demo.cpp task_validation.cpp placement_checks.cpp)
target_link_libraries(c2f PRIVATE c2f_nodes c2f_sim)
target_compile_definitions(c2f PRIVATE C2F_DATA_DIR_BUILD="${C2F_DATA_DIR_BUILD}" C2F_DATA_DIR_INSTALL="${C2F_DATA_DIR_INSTALL}")
# The mg400 backend of `c2f run` and `c2f robot check` (helper G).
target_sources(c2f PRIVATE mg400_backend.cpp)
target_link_libraries(c2f PRIVATE c2f_mg400)
add_subdirectory(experiment)  # `c2f experiment` (helper H)
# `c2f collect | train | eval` (perception, helper E).
target_sources(c2f PRIVATE cmd_collect.cpp cmd_train.cpp cmd_eval.cpp coarse_data.cpp tactile_data.cpp)
target_link_libraries(c2f PRIVATE c2f_sim c2f_perception)
# Groot2: `c2f run --realtime --groot`, `c2f db export --btlog`, `c2f tree` (docs/groot.md).
target_sources(c2f PRIVATE run_monitor.cpp trial_tree.cpp cmd_tree.cpp)
target_link_libraries(c2f PRIVATE c2f_groot_server c2f_groot)

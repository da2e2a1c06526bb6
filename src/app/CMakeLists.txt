# The command line: every subcommand (cmd_<name>.cpp), the trial session and its backends, and
# the experiment harness form the c2f_app library; the c2f executable is main.cpp over it, and
# the tests link the library instead of compiling its sources again.
add_library(c2f_app STATIC
  registry.cpp
  cmd_collect.cpp cmd_db.cpp cmd_demo.cpp cmd_eval.cpp cmd_nodes.cpp cmd_robot.cpp cmd_run.cpp cmd_scene.cpp
  cmd_train.cpp cmd_tree.cpp cmd_validate.cpp cmd_version.cpp
  # A run: the session, its tick loop and what every backend shares.
  trial_session.cpp executor.cpp node_factory.cpp blackboard_target.cpp run_setup.cpp run_monitor.cpp
  trial_reason.cpp trial_caption.cpp skill_event_rows.cpp progress.cpp
  # The sim backend (`c2f run --backend sim`, `c2f demo`) and its ground truth.
  sim_backend.cpp sim_session.cpp sim_recorder.cpp sim_picture.cpp sim_report.cpp trial_metrics.cpp
  task_validation.cpp placement_checks.cpp
  # The mg400 backend (`c2f run --backend mg400`, `c2f robot check`).
  mg400_backend.cpp
  # Perception data and models (`c2f collect | train | eval`).
  coarse_data.cpp tactile_data.cpp
  # Groot2 and the tree pictures (`c2f run --groot`, `c2f db export --btlog`, `c2f tree`).
  trial_tree.cpp nodes_markdown.cpp
)
add_subdirectory(experiment)  # `c2f experiment`
c2f_public_headers(c2f_app app)
target_compile_definitions(c2f_app PRIVATE C2F_VERSION="${PROJECT_VERSION}"
                                           C2F_DATA_DIR_BUILD="${C2F_DATA_DIR_BUILD}"
                                           C2F_DATA_DIR_INSTALL="${C2F_DATA_DIR_INSTALL}")
find_package(Threads REQUIRED)
target_link_libraries(c2f_app
  PUBLIC c2f_bt c2f_db c2f_nodes c2f_sim c2f_mg400 c2f_perception CLI11::CLI11
  PRIVATE c2f_groot_server c2f_groot c2f_viz c2f_warnings fmt::fmt nlohmann_json::nlohmann_json tinyxml2::tinyxml2 Threads::Threads)

add_executable(c2f main.cpp)
set_target_properties(c2f PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(c2f PRIVATE c2f_app c2f_warnings)

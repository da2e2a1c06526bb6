# `c2f experiment` (helper H): the paper's protocols, compiled into the c2f executable.
target_sources(c2f PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/experiment.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/friction_corner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/friction_sweep.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/methods.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/outcome_wire.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/paper_reference.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/parallel_runner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/port_overrides.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/results_json.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shard.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/trial_plan.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/trial_runner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/worker_process.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../cmd_experiment.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(c2f PRIVATE Threads::Threads)
# The harness reuses the sim backend's pieces (find_data_file, trial metrics: helper F). Until
# src/app/CMakeLists.txt lists them, add them here (the same files, so never twice).
get_target_property(c2f_sources c2f SOURCES)
if(NOT "sim_backend.cpp" IN_LIST c2f_sources)
  target_sources(c2f PRIVATE ${PROJECT_SOURCE_DIR}/src/app/sim_backend.cpp ${PROJECT_SOURCE_DIR}/src/app/trial_metrics.cpp)
  target_compile_definitions(c2f PRIVATE C2F_DATA_DIR_BUILD="${C2F_DATA_DIR_BUILD}" C2F_DATA_DIR_INSTALL="${C2F_DATA_DIR_INSTALL}")
endif()
target_link_libraries(c2f PRIVATE c2f_nodes c2f_sim)

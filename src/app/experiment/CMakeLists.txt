# `c2f experiment`: the paper's protocols, part of the c2f_app library.
target_sources(c2f_app PRIVATE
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

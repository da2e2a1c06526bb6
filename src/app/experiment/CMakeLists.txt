# `c2f experiment` (helper H): the paper's protocols, compiled into the c2f executable.
target_sources(c2f PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/experiment.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/paper_reference.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/parallel_runner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/port_overrides.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/progress.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/results_json.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/trial_plan.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/trial_runner.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../cmd_experiment.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(c2f PRIVATE Threads::Threads)

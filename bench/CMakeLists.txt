# Google Benchmark programs, one per module (bt_tick_bench, sim_bench, db_bench).

add_executable(bt_tick_bench bt_tick_bench.cpp)
target_link_libraries(bt_tick_bench PRIVATE c2f_bt benchmark::benchmark_main c2f_warnings)

add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE c2f_sim benchmark::benchmark_main c2f_warnings)
target_compile_definitions(sim_bench PRIVATE C2F_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(db_bench db_bench.cpp)
target_link_libraries(db_bench PRIVATE c2f_db c2f_bt fmt::fmt benchmark::benchmark_main c2f_warnings)

# Google Benchmark programs, one per module (bt_tick_bench, sim_bench, db_bench).

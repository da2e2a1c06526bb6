# Descriptive statistics and Welch's t-test for the paper's tables: pure functions, no I/O.
add_library(c2f_stats stats.cpp)
c2f_public_headers(c2f_stats stats)
target_link_libraries(c2f_stats PRIVATE c2f_warnings)

# The behaviour-tree engine (DESIGN.md §4). Knows nothing of robots.
add_subdirectory(script)

# The expression language (BehaviorTree.CPP 4.x scripting); no dependency on the rest of c2f_bt.
add_library(c2f_bt_script value.cpp script_error.cpp lexer.cpp parser.cpp evaluate.cpp program.cpp)
target_include_directories(c2f_bt_script PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(c2f_bt_script PRIVATE fmt::fmt)

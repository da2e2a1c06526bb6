# The expression language (BehaviorTree.CPP 4.x scripting); no dependency on the rest of c2f_bt.
add_library(c2f_bt_script value.cpp script_error.cpp lexer.cpp parser.cpp evaluate.cpp program.cpp)
c2f_public_headers(c2f_bt_script bt/script)
target_link_libraries(c2f_bt_script PRIVATE fmt::fmt c2f_warnings)

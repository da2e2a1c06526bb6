# Groot2 interoperability (docs/groot.md). Two targets, so that only the live server needs
# ZeroMQ and the engine (c2f_bt) needs neither:
#   c2f_groot         the tree as Groot2's XML (`_uid` on every node), the .btlog file format,
#                     and the picture of a tree (`c2f tree`).
#   c2f_groot_server  Groot2's monitoring protocol over ZeroMQ (`c2f run --groot`).
add_library(c2f_groot protocol.cpp tree_xml.cpp btlog.cpp blackboard_json.cpp tree_layout.cpp tree_picture.cpp)
c2f_public_headers(c2f_groot groot protocol.hpp tree_xml.hpp btlog.hpp blackboard_json.hpp tree_layout.hpp
                   tree_picture.hpp)
target_link_libraries(c2f_groot PUBLIC c2f_bt nlohmann_json::nlohmann_json opencv_core
  PRIVATE tinyxml2::tinyxml2 fmt::fmt opencv_imgproc opencv_imgcodecs c2f_warnings)

pkg_check_modules(ZMQ REQUIRED IMPORTED_TARGET GLOBAL libzmq)
find_path(CPPZMQ_INCLUDE_DIR zmq.hpp REQUIRED)  # cppzmq-dev: header only
add_library(c2f_groot_server status_board.cpp server.cpp)
c2f_public_headers(c2f_groot_server groot status_board.hpp server.hpp)
target_include_directories(c2f_groot_server PRIVATE ${CPPZMQ_INCLUDE_DIR})
target_link_libraries(c2f_groot_server PUBLIC c2f_groot PRIVATE PkgConfig::ZMQ fmt::fmt c2f_warnings)

# Groot2 interoperability (docs/groot.md).
# groot_test: the library pieces (protocol bytes, status board, tree XML, blackboard JSON,
# .btlog bytes, layout and pictures).
# A .btlog reader written from BT.CPP's bt_file_logger_v2.cpp layout (both suites read files back).
add_library(c2f_btlog_reader STATIC btlog_reader.cpp)
target_include_directories(c2f_btlog_reader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(c2f_btlog_reader PRIVATE c2f_warnings)

add_executable(groot_test protocol_test.cpp tree_xml_test.cpp btlog_test.cpp picture_test.cpp)
target_link_libraries(groot_test PRIVATE c2f_btlog_reader c2f_groot c2f_groot_server c2f_bt tinyxml2::tinyxml2 opencv_imgcodecs
  GTest::gtest_main c2f_warnings)
gtest_discover_tests(groot_test)

# groot_cli_test: the c2f binary end to end: a ZeroMQ client of `c2f run --groot` written from
# BT.CPP's groot2_protocol.h, `c2f db export --btlog` read back, and `c2f tree`.
add_executable(groot_cli_test monitor_client_test.cpp btlog_export_test.cpp tree_command_test.cpp)
target_include_directories(groot_cli_test PRIVATE ${CPPZMQ_INCLUDE_DIR})
target_compile_definitions(groot_cli_test PRIVATE C2F_BINARY="$<TARGET_FILE:c2f>"
  C2F_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(groot_cli_test PRIVATE c2f_btlog_reader c2f_cli_test_util c2f_db PkgConfig::ZMQ tinyxml2::tinyxml2 nlohmann_json::nlohmann_json
  opencv_imgcodecs GTest::gtest_main c2f_warnings)
add_dependencies(groot_cli_test c2f)
gtest_discover_tests(groot_cli_test DISCOVERY_TIMEOUT 30)

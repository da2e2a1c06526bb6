# Groot2 interoperability (docs/groot.md).
# groot_test: the library pieces (protocol bytes, status board, tree XML, blackboard JSON,
# .btlog bytes, layout and pictures).
add_executable(groot_test protocol_test.cpp tree_xml_test.cpp btlog_test.cpp picture_test.cpp btlog_reader.cpp)
target_link_libraries(groot_test PRIVATE c2f_groot c2f_groot_server c2f_bt tinyxml2::tinyxml2 opencv_imgcodecs
  GTest::gtest_main c2f_warnings)
gtest_discover_tests(groot_test)

# groot_cli_test: the c2f binary end to end: a ZeroMQ client of `c2f run --groot` written from
# BT.CPP's groot2_protocol.h, `c2f db export --btlog` read back, and `c2f tree`.
add_executable(groot_cli_test monitor_client_test.cpp btlog_export_test.cpp tree_command_test.cpp btlog_reader.cpp
  ${PROJECT_SOURCE_DIR}/tests/app/cli_test_util.cpp)
target_include_directories(groot_cli_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/app ${CPPZMQ_INCLUDE_DIR})
target_compile_definitions(groot_cli_test PRIVATE C2F_BINARY="$<TARGET_FILE:c2f>"
  C2F_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(groot_cli_test PRIVATE c2f_db PkgConfig::ZMQ tinyxml2::tinyxml2 nlohmann_json::nlohmann_json
  opencv_imgcodecs GTest::gtest_main c2f_warnings)
add_dependencies(groot_cli_test c2f)
gtest_discover_tests(groot_cli_test DISCOVERY_TIMEOUT 30)

add_executable(bt_test
  controls_test.cpp decorators_test.cpp leaves_test.cpp blackboard_test.cpp loader_test.cpp
  factory_test.cpp conformance_test.cpp)
target_link_libraries(bt_test PRIVATE c2f_bt fmt::fmt GTest::gtest_main)
target_compile_definitions(bt_test PRIVATE C2F_BT_CONFORMANCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/conformance")
gtest_discover_tests(bt_test DISCOVERY_TIMEOUT 60)

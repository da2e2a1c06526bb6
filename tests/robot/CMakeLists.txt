# The robot module: MG400 protocol and client against a fake controller on loopback, the
# camera / TacTip / ArUco pipeline on synthetic images.
add_library(c2f_fake_mg400 STATIC fake_mg400.cpp)
target_include_directories(c2f_fake_mg400 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(c2f_fake_mg400 PUBLIC c2f_mg400 PRIVATE fmt::fmt c2f_warnings)

add_executable(robot_test
  protocol_test.cpp
  safety_test.cpp
  mg400_robot_test.cpp
  mg400_fault_test.cpp
  mg400_recovery_test.cpp
  mg400_alarms_test.cpp
  mg400_motion_plan_test.cpp
  camera_test.cpp
  aruco_test.cpp
)
target_link_libraries(robot_test PRIVATE c2f_mg400 c2f_robot_camera c2f_fake_mg400 opencv_imgcodecs fmt::fmt
  GTest::gtest_main c2f_warnings)
gtest_discover_tests(robot_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

# A fake controller as a process, for trying `c2f robot check` by hand and for the CLI test.
add_executable(fake_mg400_server fake_mg400_server.cpp)
target_link_libraries(fake_mg400_server PRIVATE c2f_fake_mg400 fmt::fmt c2f_warnings)

# End-to-end: `c2f run --backend mg400` against the fake controller process.
add_test(NAME robot_mg400_end_to_end
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_mg400_e2e.sh $<TARGET_FILE:c2f> $<TARGET_FILE:fake_mg400_server>
          ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/e2e)
set_tests_properties(robot_mg400_end_to_end PROPERTIES TIMEOUT 120)

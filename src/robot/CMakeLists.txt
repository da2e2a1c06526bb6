# The calibration of the cell's camera and tactile sensor (header only), for the estimators that
# need it without the Robot interface.
add_library(c2f_robot_calibration INTERFACE)
c2f_public_headers(c2f_robot_calibration robot calibration.hpp)
target_link_libraries(c2f_robot_calibration INTERFACE c2f_geometry Eigen3::Eigen)

# The Robot interface (header only): what skills see of any backend.
add_library(c2f_robot INTERFACE)
c2f_public_headers(c2f_robot robot robot.hpp)
target_link_libraries(c2f_robot INTERFACE c2f_robot_calibration c2f_geometry opencv_core)

# Cameras of the real cell: VideoCapture sources, calibration files, TacTip preprocessing and
# the real-to-sim dnn model, the ArUco ground-truth tracker.
# opencv_dnn and opencv_calib3d come with libopencv-dev; OpenCVModules.cmake defines their
# imported targets even though the top-level find_package does not list them.
add_library(c2f_robot_camera STATIC
  camera/video_source.cpp
  camera/camera_file.cpp
  camera/eye_in_hand_camera.cpp
  camera/tactip_preprocess.cpp
  camera/real_to_sim_model.cpp
  camera/tactip_sensor.cpp
  camera/aruco_tracker.cpp
)
c2f_public_headers(c2f_robot_camera robot camera)
target_link_libraries(c2f_robot_camera PUBLIC c2f_robot c2f_geometry opencv_core opencv_imgproc opencv_videoio
  opencv_calib3d opencv_dnn opencv_aruco Eigen3::Eigen PRIVATE fmt::fmt c2f_warnings)

# The Dobot MG400 backend over TCP/IP (POSIX sockets, no extra dependency).
find_package(Threads REQUIRED)
# Dobot's alarm tables (mg400/alarms/mg400_alarms.json, MIT) compiled in as a string, so that a
# real-arm run never depends on finding a data file.
set(C2F_MG400_ALARMS_JSON ${CMAKE_CURRENT_SOURCE_DIR}/mg400/alarms/mg400_alarms.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${C2F_MG400_ALARMS_JSON})
file(READ ${C2F_MG400_ALARMS_JSON} C2F_MG400_ALARMS_TEXT)
set(C2F_MG400_ALARMS_CPP ${CMAKE_CURRENT_BINARY_DIR}/mg400_alarm_table_data.cpp)
string(CONCAT C2F_MG400_ALARMS_CPP_TEXT
  "// Generated from src/robot/mg400/alarms/mg400_alarms.json by src/robot/CMakeLists.txt.\n"
  "namespace c2f::robot::mg400 {\n"
  "extern const char* const kMg400AlarmJson;\n"
  "const char* const kMg400AlarmJson = R\"c2f_alarms(@C2F_MG400_ALARMS_TEXT@)c2f_alarms\";\n"
  "}  // namespace c2f::robot::mg400\n")
file(CONFIGURE OUTPUT ${C2F_MG400_ALARMS_CPP} CONTENT "${C2F_MG400_ALARMS_CPP_TEXT}" @ONLY)

add_library(c2f_mg400 STATIC
  ${C2F_MG400_ALARMS_CPP}
  mg400/alarms.cpp
  mg400/speed.cpp
  mg400/wrist.cpp
  mg400/robot_state.cpp
  mg400/protocol.cpp
  mg400/feedback_packet.cpp
  mg400/tcp_socket.cpp
  mg400/mg400_client.cpp
  mg400/safety.cpp
  mg400/mg400_robot.cpp
)
c2f_public_headers(c2f_mg400 robot mg400)
target_link_libraries(c2f_mg400 PUBLIC c2f_robot c2f_robot_camera c2f_geometry Threads::Threads PRIVATE fmt::fmt
  nlohmann_json::nlohmann_json c2f_warnings)

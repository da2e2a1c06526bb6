add_library(c2f_control
  pid.cpp
  tactile_servo.cpp
  target_alignment.cpp
  sensor_move.cpp
  termination.cpp
  object_centre.cpp
  push_face.cpp
  footprint.cpp
  sensor_twist.cpp
  depth_limiter.cpp)
target_include_directories(c2f_control PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(c2f_control PUBLIC c2f_geometry PRIVATE fmt::fmt)

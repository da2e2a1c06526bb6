add_library(c2f_geometry angles.cpp pose.cpp camera_model.cpp)
target_include_directories(c2f_geometry PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(c2f_geometry PUBLIC Eigen3::Eigen)

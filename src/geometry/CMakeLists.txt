# Poses, frames, angles, the pinhole camera model and units: pure maths on Eigen.
add_library(c2f_geometry angles.cpp pose.cpp camera_model.cpp)
c2f_public_headers(c2f_geometry geometry)
target_link_libraries(c2f_geometry PUBLIC Eigen3::Eigen PRIVATE c2f_warnings)

# The Robot interface (header only for now); the MG400 backend joins this target later.
add_library(c2f_robot INTERFACE)
target_include_directories(c2f_robot INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(c2f_robot INTERFACE c2f_geometry opencv_core)

add_library(c2f_perception
  segmentation.cpp
  localisation.cpp
  outline_polygon.cpp
  round_outline.cpp
  mlp_regressor.cpp
  geometric_tactile.cpp
  learned_tactile.cpp
  coarse_model.cpp
  coarse_reach.cpp)
target_include_directories(c2f_perception PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(c2f_perception PUBLIC c2f_geometry c2f_robot opencv_core opencv_imgproc opencv_ml
                      PRIVATE fmt::fmt)

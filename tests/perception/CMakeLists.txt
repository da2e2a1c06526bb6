add_executable(perception_test
  synthetic.cpp
  segmentation_test.cpp
  localisation_test.cpp
  tactile_test.cpp
  mlp_regressor_test.cpp
  coarse_model_test.cpp)
target_link_libraries(perception_test PRIVATE c2f_perception GTest::gtest_main)
gtest_discover_tests(perception_test)

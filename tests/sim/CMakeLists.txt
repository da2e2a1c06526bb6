add_executable(sim_test realism_test.cpp tactile_membrane_test.cpp catalogue_test.cpp flat_support_test.cpp
  sphere_prism_contact_test.cpp scene_test.cpp arm_test.cpp physics_test.cpp render_test.cpp)
target_link_libraries(sim_test PRIVATE c2f_sim GTest::gtest_main c2f_warnings)
target_compile_definitions(sim_test PRIVATE C2F_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../..")
gtest_discover_tests(sim_test)

# The simulated work cell: ODE world, catalogue and scenes, kinematic arm, renderers, SimRobot.
add_library(c2f_sim
  xml_fields.cpp catalogue.cpp realism.cpp scene.cpp shape_mesh.cpp cell_snapshot.cpp flat_support.cpp sphere_prism_contact.cpp world.cpp arm.cpp
  camera_renderer.cpp tactile_renderer.cpp tactile_membrane.cpp overview_renderer.cpp physics_monitor.cpp sim_robot.cpp
  open_loop_push.cpp)
c2f_public_headers(c2f_sim sim)
target_link_libraries(c2f_sim PUBLIC c2f_geometry c2f_robot PkgConfig::ODE tinyxml2::tinyxml2 fmt::fmt
  opencv_core opencv_imgproc opencv_videoio PRIVATE c2f_warnings)

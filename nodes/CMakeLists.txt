# The skills as behaviour-tree leaf nodes (docs/design.md §7): they see only robot::Robot.
add_library(c2f_nodes
  pose_ports.cpp skill_node.cpp waypoint_motion.cpp vision.cpp tactile_pusher.cpp face_approach.cpp
  push_planning.cpp push_skill.cpp push_stage1.cpp push_stage2.cpp push_stage3.cpp single_stage_push.cpp
  coarse_reach.cpp learned_coarse_loop.cpp initial_push_pose.cpp relocalise.cpp move_to.cpp register_skills.cpp
  vision_push.cpp)
c2f_public_headers(c2f_nodes nodes)
target_link_libraries(c2f_nodes PUBLIC c2f_bt c2f_robot c2f_control c2f_perception c2f_geometry
  PRIVATE fmt::fmt c2f_warnings)

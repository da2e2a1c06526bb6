<?xml version="1.0"?>
<!-- The paper's baseline: coarse reach, initial push pose, then Lloyd & Lepora's single-stage
     tactile pusher until the estimated object centre reaches the target (or passes it). Same ports as
     push_to_pose.xml. -->
<root BTCPP_format="4" main_tree_to_execute="SingleStage">
  <BehaviorTree ID="SingleStage">
    <Sequence>
      <CoarseReach look_from="{look_from}" object_pose="{object_pose}" object_size="{object_size}"/>
      <InitialPushPose object_pose="{object_pose}" object_size="{object_size}" target="{target}"/>
      <SingleStagePush target="{target}"/>
      <Retract height_mm="150"/>
    </Sequence>
  </BehaviorTree>
</root>

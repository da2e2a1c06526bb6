<?xml version="1.0"?>
<!-- Multi-stage push, then a vision check (ObjectAtPose); while the object is outside the
     tolerance, relocalise and push stage 3 again, at most twice. Ports as push_to_pose.xml. -->
<root BTCPP_format="4" main_tree_to_execute="PushWithRetry">
  <BehaviorTree ID="PushWithRetry">
    <Sequence>
      <CoarseReach look_from="{look_from}" object_pose="{object_pose}" object_size="{object_size}"/>
      <InitialPushPose object_pose="{object_pose}" object_size="{object_size}" target="{target}"/>
      <PushStage1 target="{target}" radius_mm="100" stop_short_mm="60"/>
      <PushStage2 target="{target}" stop_short_mm="60"/>
      <Relocalise look_at="{object_estimate}" object_pose="{object_pose}" object_size="{object_size}"/>
      <PushStage3 target="{target}" object_pose="{object_pose}"/>
      <Fallback>
        <ObjectAtPose target="{target}" tolerance_mm="3" tolerance_deg="2" object_size="{object_size}"/>
        <RetryUntilSuccessful num_attempts="2">
          <Sequence>
            <Relocalise look_at="{object_estimate}" object_pose="{object_pose}" object_size="{object_size}"/>
            <PushStage3 target="{target}" object_pose="{object_pose}"/>
            <ObjectAtPose target="{target}" tolerance_mm="3" tolerance_deg="2" object_size="{object_size}"/>
          </Sequence>
        </RetryUntilSuccessful>
      </Fallback>
      <Retract height_mm="150"/>
    </Sequence>
  </BehaviorTree>
</root>

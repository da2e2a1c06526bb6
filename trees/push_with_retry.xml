<?xml version="1.0"?>
<!-- Multi-stage push, then a vision check (ObjectAtPose); while the object is outside the
     tolerance, correct it, at most twice: relocalise, stage 2 from the vision pose (back onto the
     target line: stage 3 alone only pushes along it, so it cannot take out a sideways error),
     relocalise, stage 3. Ports as push_to_pose.xml. -->
<root BTCPP_format="4" main_tree_to_execute="PushWithRetry">
  <BehaviorTree ID="PushWithRetry">
    <Sequence>
      <CoarseReach look_from="{look_from}" object_pose="{object_pose}" object_size="{object_size}"/>
      <InitialPushPose object_pose="{object_pose}" object_size="{object_size}" target="{target}"/>
      <PushStage1 target="{target}" radius_mm="50" stop_short_mm="50" max_turn_deg="5"/>
      <PushStage2 target="{target}" stop_short_mm="50"/>
      <Relocalise look_at="{object_estimate}" object_pose="{object_pose}" object_size="{object_size}"/>
      <PushStage3 target="{target}" object_pose="{object_pose}"/>
      <Fallback>
        <ObjectAtPose target="{target}" tolerance_mm="3" tolerance_deg="2" object_size="{object_size}"/>
        <RetryUntilSuccessful num_attempts="2">
          <Sequence>
            <Relocalise look_at="{object_estimate}" object_pose="{object_pose}" object_size="{object_size}"/>
            <PushStage2 target="{target}" start_estimate="{object_pose}"/>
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

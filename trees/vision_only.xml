<?xml version="1.0"?>
<!-- The vision-only baseline (issue 19): the control that shows what touch adds. Vision brings
     the arm above the object, then three blind pushes straight toward the target from the last
     vision estimate (as many moves as push_to_pose.xml has pushing stages), localising the
     object again with CoarseReach from the shipped scenes' home pose after each (a blind push can
     leave the object far from the target, where Relocalise's narrow look would not find it); no
     tactile feedback.
     Same ports as push_to_pose.xml. -->
<root BTCPP_format="4" main_tree_to_execute="VisionOnly">
  <BehaviorTree ID="VisionOnly">
    <Sequence>
      <CoarseReach look_from="{look_from}" object_pose="{object_pose}" object_size="{object_size}"/>
      <VisionPush stage="1" target="{target}" object_pose="{object_pose}" object_size="{object_size}"/>
      <CoarseReach look_from="300;0;250;0" object_pose="{object_pose}" object_size="{object_size}"/>
      <VisionPush stage="2" target="{target}" object_pose="{object_pose}" object_size="{object_size}"/>
      <CoarseReach look_from="300;0;250;0" object_pose="{object_pose}" object_size="{object_size}"/>
      <VisionPush stage="3" target="{target}" object_pose="{object_pose}" object_size="{object_size}"/>
      <Retract height_mm="150"/>
    </Sequence>
  </BehaviorTree>
</root>

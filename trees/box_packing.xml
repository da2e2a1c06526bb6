<?xml version="1.0"?>
<!-- The packing demo (paper Fig. 6): three objects pushed one after another into the open box.
     Each object gets a PackObject subtree: stages 1-2 bring it onto its slot's line in front of
     the box (the stage-2 target), stage 3 pushes it straight along that line into the slot (the
     stage-3 target), which clears the box's walls. After stage 2 a Relocalise and a second stage 2
     from the vision pose take out what the tactile estimate drifted (a few mm pushes a corner
     onto the box's wall). Stage 2 pushes only from stage2_side of the line, the side away from the
     neighbours (the cuboid is packed before the hexagon); an object on the other side, or within
     1 mm of the line, is left to stage 3's pursuit. Targets come from the scene's <Blackboard>
     (cuboid_target, hexagon_target, octagon_target are the stage-3 slots). CoarseReach takes the
     object within 40 mm of where the scene puts it (near), never a neighbour in view. -->
<root BTCPP_format="4" main_tree_to_execute="BoxPacking">
  <BehaviorTree ID="BoxPacking">
    <Sequence>
      <SubTree ID="PackObject" name="PackCuboid" near="250;-90" look_from="250;-90;250;0" stage2_target="300;-65;0" stage2_side="right" stage3_target="{cuboid_target}"/>
      <SubTree ID="PackObject" name="PackHexagon" near="270;0" look_from="270;0;250;0" stage2_target="300;0;0" stage2_side="right" stage3_target="{hexagon_target}"/>
      <SubTree ID="PackObject" name="PackOctagon" near="250;90" look_from="250;90;250;0" stage2_target="300;65;0" stage2_side="left" stage3_target="{octagon_target}"/>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="PackObject">
    <Sequence>
      <CoarseReach near="{near}" near_radius_mm="40" look_from="{look_from}" object_pose="{object_pose}" object_size="{object_size}"/>
      <InitialPushPose object_pose="{object_pose}" object_size="{object_size}" target="{stage2_target}"/>
      <PushStage1 target="{stage2_target}" radius_mm="40" object_size="{object_size}" object_estimate="{object_estimate}"/>
      <PushStage2 target="{stage2_target}" skip_within_mm="1" push_side="{stage2_side}" object_size="{object_size}" object_estimate="{object_estimate}"/>
      <Relocalise height_mm="230" look_at="{object_estimate}" object_pose="{object_pose}" object_size="{object_size}"/>
      <PushStage2 target="{stage2_target}" start_estimate="{object_pose}" skip_within_mm="1" push_side="{stage2_side}" object_size="{object_size}" object_estimate="{object_estimate}"/>
      <Relocalise height_mm="230" look_at="{object_pose}" object_pose="{object_pose}" object_size="{object_size}"/>
      <PushStage3 target="{stage3_target}" object_pose="{object_pose}" object_size="{object_size}" object_estimate="{object_estimate}"/>
      <Retract height_mm="200"/>
    </Sequence>
  </BehaviorTree>
</root>

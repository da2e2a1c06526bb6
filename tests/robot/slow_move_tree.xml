<root BTCPP_format="4" main_tree_to_execute="Slow">
  <!-- One long, slow move: the fake raises an alarm part-way (end-to-end fault test). -->
  <BehaviorTree ID="Slow">
    <MoveTo pose="300;0;250;0" speed_mm_s="20"/>
  </BehaviorTree>
</root>

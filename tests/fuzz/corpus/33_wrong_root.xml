<tree><BehaviorTree ID="Main"/></tree>

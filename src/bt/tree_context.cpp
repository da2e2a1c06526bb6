#include "bt/tree_context.hpp"

#include <algorithm>
#include <stdexcept>

#include "bt/tree_node.hpp"

namespace c2f::bt {

TreeContext::TreeContext(std::shared_ptr<Clock> clock) { set_clock(std::move(clock)); }

void TreeContext::set_clock(std::shared_ptr<Clock> clock) {
  if (!clock) throw std::invalid_argument("TreeContext: null clock");
  clock_ = std::move(clock);
}

void TreeContext::add_observer(std::shared_ptr<TransitionObserver> observer) {
  if (observer) observers_.push_back(std::move(observer));
}

void TreeContext::remove_observer(const TransitionObserver* observer) {
  std::erase_if(observers_, [observer](const auto& o) { return o.get() == observer; });
}

void TreeContext::notify(const TreeNode& node, NodeStatus previous, NodeStatus current) const {
  if (observers_.empty()) return;
  Transition t;
  t.time_s = clock_->now_s();
  t.uid = node.uid();
  t.path = node.path();
  t.type_id = node.type_id();
  t.previous = previous;
  t.current = current;
  for (const auto& o : observers_) o->on_transition(t);
}

}  // namespace c2f::bt

#include "db/bt_observer.hpp"

namespace c2f::db {

TransitionRow to_row(const bt::Transition& transition) {
  return {transition.time_s,
          transition.uid,
          transition.path,
          transition.type_id,
          std::string(bt::to_string(transition.previous)),
          std::string(bt::to_string(transition.current))};
}

void BtTransitionLogger::on_transition(const bt::Transition& transition) { logger_.log_transition(to_row(transition)); }

}  // namespace c2f::db

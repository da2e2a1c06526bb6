#include "groot/status_board.hpp"

#include "groot/protocol.hpp"

namespace c2f::groot {

StatusBoard::StatusBoard(const bt::Tree& tree) {
  for (const bt::TreeNode* node : tree.nodes()) {
    const std::uint16_t uid = node->uid();
    bytes_.push_back(static_cast<char>(uid & 0xFFu));
    bytes_.push_back(static_cast<char>(uid >> 8));
    if (offset_by_uid_.size() <= uid) offset_by_uid_.resize(uid + 1u, 0);
    offset_by_uid_[uid] = bytes_.size();
    bytes_.push_back(static_cast<char>(status_code(node->status())));
  }
}

void StatusBoard::on_transition(const bt::Transition& t) {
  if (t.uid < offset_by_uid_.size() && offset_by_uid_[t.uid] != 0) {
    const std::uint8_t code = t.current == bt::NodeStatus::kIdle ? idle_from_code(t.previous) : status_code(t.current);
    bytes_[offset_by_uid_[t.uid]] = static_cast<char>(code);
  }
  if (!recording_) return;
  const auto us =
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - recording_start_);
  recorded_.push_back(encode_transition(static_cast<std::uint64_t>(us.count()), t.uid, status_code(t.current)));
  while (recorded_.size() > kMaxRecorded) recorded_.pop_front();
}

void StatusBoard::start_recording() {
  recorded_.clear();
  recording_start_ = std::chrono::steady_clock::now();
  recording_ = true;
}

std::string StatusBoard::take_recorded() {
  std::string out;
  out.reserve(recorded_.size() * 9);
  for (const std::string& r : recorded_) out += r;
  recorded_.clear();
  return out;
}

}  // namespace c2f::groot

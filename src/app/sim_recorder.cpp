#include "app/sim_recorder.hpp"

#include <algorithm>

#include "app/run_setup.hpp"
#include "app/sim_session.hpp"

namespace c2f::app {

void SimRecorder::on_skill_event(const nodes::SkillEventRecord& e) {
  std::optional<db::SkillEvent> row = rows_.row(e);
  if (logger_ != nullptr && row) logger_->log_skill_event(*row);
}

void SimRecorder::on_localisation(const nodes::LocalisationRecord& l) {
  if (logger_ == nullptr) return;
  logger_->log_localisation(localisation_with_truth(l, robot_, nearest_object(l.estimate.position())));
}

void SimRecorder::on_push_sample(const nodes::PushSampleRecord& s) {
  ++pushes_;
  const std::size_t i = nearest_object(s.object_estimate.position());
  const geometry::Pose2 truth = robot_.world().object_pose(i);
  trail_.push_back({i, truth.position(), s.stage});
  note_movement(s.node_path);
  if (logger_ != nullptr) {
    db::Sample row = sample_row(s, pose_mm(truth));
    if (robot_.world().object_count() > 1) row.object_index = static_cast<int>(i);
    logger_->log_sample(row);
  }
}

std::optional<std::string> SimRecorder::moved_by(std::size_t i) const {
  if (i >= travel_.size() || travel_[i].empty()) return std::nullopt;
  const auto best = std::max_element(travel_[i].begin(), travel_[i].end(),
                                     [](const auto& a, const auto& b) { return a.second < b.second; });
  return best->first;
}

std::size_t SimRecorder::nearest_object(const Eigen::Vector2d& p) const {
  std::size_t best = 0;
  double best_d = 1e9;
  for (std::size_t i = 0; i < robot_.world().object_count(); ++i) {
    const double d = (robot_.world().object_pose(i).position() - p).norm();
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

void SimRecorder::note_movement(const std::string& node_path) {
  const std::size_t n = robot_.world().object_count();
  last_pose_.resize(n, std::nullopt);
  travel_.resize(n);
  const auto cut = node_path.rfind('/');
  const std::string subtree = cut == std::string::npos ? node_path : node_path.substr(0, cut);
  for (std::size_t j = 0; j < n; ++j) {
    const Eigen::Vector2d p = robot_.world().object_pose(j).position();
    if (last_pose_[j] && (p - *last_pose_[j]).norm() > 1e-4) travel_[j][subtree] += (p - *last_pose_[j]).norm();
    last_pose_[j] = p;
  }
}

}  // namespace c2f::app

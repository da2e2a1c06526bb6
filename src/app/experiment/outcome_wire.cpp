#include "app/experiment/outcome_wire.hpp"

#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace c2f::app::experiment {
namespace {

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};
template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};
template <class T>
struct IsPair : std::false_type {};
template <class A, class B>
struct IsPair<std::pair<A, B>> : std::true_type {};

// The fields of each record, in one place for both directions. `R` is the record, const when
// encoding; `io(a, b, ...)` writes or reads each field in turn.
template <class R>
concept Pose = std::same_as<std::remove_const_t<R>, db::PlanarPoseMm>;
template <class Io, Pose R>
void fields(Io& io, R& r) {
  io(r.x_mm, r.y_mm, r.theta_deg);
}
template <class Io, class R>
requires std::same_as<std::remove_const_t<R>, db::TrialInfo>
void fields(Io& io, R& r) {
  io(r.trial_index, r.method, r.object, r.position_index, r.orientation_index, r.seed, r.outline_mm, r.initial,
     r.target);
}
template <class Io, class R>
requires std::same_as<std::remove_const_t<R>, db::TrialResult>
void fields(Io& io, R& r) {
  io(r.final_pose, r.error_x_mm, r.error_y_mm, r.error_theta_deg, r.status, r.reason, r.sim_time_s, r.wall_time_s,
     r.ticks, r.pushes);
}
template <class Io, class R>
requires std::same_as<std::remove_const_t<R>, db::TransitionRow>
void fields(Io& io, R& r) { io(r.time_s, r.uid, r.path, r.type, r.previous, r.current); }
template <class Io, class R>
requires std::same_as<std::remove_const_t<R>, db::SkillEvent>
void fields(Io& io, R& r) { io(r.path, r.skill, r.stage, r.start_time_s, r.end_time_s, r.result, r.details); }
template <class Io, class R>
requires std::same_as<std::remove_const_t<R>, db::Localisation>
void fields(Io& io, R& r) {
  io(r.time_s, r.kind, r.estimate_x_mm, r.estimate_y_mm, r.estimate_theta_deg, r.truth, r.error_theta_deg);
}
template <class Io, class R>
requires std::same_as<std::remove_const_t<R>, db::Sample>
void fields(Io& io, R& r) {
  io(r.time_s, r.ee_x_mm, r.ee_y_mm, r.ee_z_mm, r.ee_r_deg, r.object, r.stage, r.contact_depth_mm, r.contact_angle_deg);
}
template <class Io, class R>
requires std::same_as<std::remove_const_t<R>, TrialOutcome>
void fields(Io& io, R& r) { io(r.info, r.result, r.transitions, r.skill_events, r.localisations, r.samples); }

class Writer {
 public:
  template <class... T>
  void operator()(const T&... values) {
    (put(values), ...);
  }
  std::string bytes;

 private:
  void raw(const void* p, std::size_t n) { bytes.append(static_cast<const char*>(p), n); }

  template <class T>
  void put(const T& v) {
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
      raw(&v, sizeof v);
    } else if constexpr (std::is_same_v<T, std::string>) {
      put(static_cast<std::uint64_t>(v.size()));
      raw(v.data(), v.size());
    } else if constexpr (IsOptional<T>::value) {
      put(v.has_value());
      if (v) put(*v);
    } else if constexpr (IsVector<T>::value) {
      put(static_cast<std::uint64_t>(v.size()));
      for (const auto& item : v) put(item);
    } else if constexpr (IsPair<T>::value) {
      put(v.first);
      put(v.second);
    } else {
      fields(*this, v);
    }
  }
};

class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}

  template <class... T>
  void operator()(T&... values) {
    (get(values), ...);
  }
  bool at_end() const { return bytes_.empty(); }

 private:
  void raw(void* p, std::size_t n) {
    if (n > bytes_.size()) throw std::runtime_error("a trial outcome from a worker is truncated");
    std::memcpy(p, bytes_.data(), n);
    bytes_.remove_prefix(n);
  }
  std::size_t size() {
    std::uint64_t n = 0;
    get(n);
    // Every element takes at least one byte, so a larger count is a corrupt message.
    if (n > bytes_.size()) throw std::runtime_error("a trial outcome from a worker is truncated");
    return static_cast<std::size_t>(n);
  }

  template <class T>
  void get(T& v) {
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
      raw(&v, sizeof v);
    } else if constexpr (std::is_same_v<T, std::string>) {
      v.resize(size());
      raw(v.data(), v.size());
    } else if constexpr (IsOptional<T>::value) {
      bool present = false;
      get(present);
      v.reset();
      if (present) get(v.emplace());
    } else if constexpr (IsVector<T>::value) {
      v.resize(size());
      for (auto& item : v) get(item);
    } else if constexpr (IsPair<T>::value) {
      get(v.first);
      get(v.second);
    } else {
      fields(*this, v);
    }
  }
  std::string_view bytes_;
};

}  // namespace

std::string encode_outcome(const TrialOutcome& outcome) {
  Writer writer;
  writer(outcome);
  return std::move(writer.bytes);
}

TrialOutcome decode_outcome(std::string_view bytes) {
  Reader reader(bytes);
  TrialOutcome outcome;
  reader(outcome);
  if (!reader.at_end()) throw std::runtime_error("a trial outcome from a worker has bytes left over");
  return outcome;
}

}  // namespace c2f::app::experiment

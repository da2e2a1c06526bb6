#include "app/experiment/paper_reference.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

namespace c2f::app::experiment {
namespace {

/// The paper's tables report 10 (Table II) and 30 (Table III) trials per object and method.
constexpr int kTable2Trials = 10;
constexpr int kTable3Trials = 30;
/// How "< 0.0001" is stored.
constexpr double kBelowSmallestP = 0.00005;

stats::MeanStd ms(int n, double mean, double std) { return {n, mean, std}; }

struct Table2Paper {
  const char* object;
  bool simulated;
  double x_mean, x_std, y_mean, y_std;
  std::optional<std::pair<double, double>> theta;
};

// Table II of the paper. The real-world "Canned Food" is our `can`, "Glass Jar" `glass_jar`.
const Table2Paper kTable2[] = {
    {"cuboid", true, 1.3, 0.9, 0.9, 0.2, std::pair{2.0, 0.3}},
    {"hexagon", true, 1.7, 1.0, 1.2, 0.4, std::pair{0.8, 0.6}},
    {"octagon", true, 1.8, 1.0, 1.8, 0.6, std::pair{1.2, 0.6}},
    {"apple", false, 1.7, 0.6, 2.6, 0.3, std::nullopt},
    {"can", false, 2.7, 0.6, 2.4, 0.2, std::pair{2.5, 0.6}},
    {"glass_jar", false, 1.8, 0.7, 2.0, 0.6, std::pair{1.2, 0.6}},
};

struct Table3Paper {
  const char* object;
  bool simulated;
  double single_x[2], multi_x[2], p_x;
  double single_y[2], multi_y[2], p_y;
  std::optional<std::pair<double, double>> multi_theta;
};

// Table III of the paper ("< 0.0001" as kBelowSmallestP).
const Table3Paper kTable3[] = {
    {"cuboid", true, {6.0, 3.1}, {3.6, 1.6}, 0.0007, {5.3, 3.1}, {2.3, 1.1}, kBelowSmallestP, std::pair{1.5, 0.9}},
    {"hexagon", true, {6.4, 3.8}, {3.1, 1.0}, 0.0001, {4.9, 3.6}, {2.2, 0.8}, 0.0004, std::pair{2.8, 1.0}},
    {"octagon", true, {7.1, 3.5}, {5.2, 2.0}, 0.0152, {6.8, 3.0}, {4.7, 1.5}, 0.0018, std::pair{3.3, 1.2}},
    {"apple", false, {4.8, 3.3}, {2.9, 1.5}, 0.0076, {7.7, 4.2}, {4.0, 1.5}, 0.0001, std::nullopt},
    {"can",
     false,
     {10.0, 4.5},
     {3.1, 1.4},
     kBelowSmallestP,
     {8.7, 4.3},
     {3.2, 1.1},
     kBelowSmallestP,
     std::pair{2.8, 1.5}},
    {"glass_jar", false, {5.1, 2.7}, {3.5, 1.4}, 0.0074, {6.0, 2.2}, {2.0, 1.2}, kBelowSmallestP, std::pair{1.6, 1.0}},
};

stats::WelchResult paper_p(double p) {
  stats::WelchResult w;
  w.p_two_sided = p;
  w.p_a_greater = p;
  return w;
}

template <typename Row, std::size_t N>
const Row* find(const Row (&rows)[N], const std::string& object) {
  const auto it = std::find_if(std::begin(rows), std::end(rows), [&](const Row& r) { return object == r.object; });
  return it == std::end(rows) ? nullptr : &*it;
}

}  // namespace

std::vector<db::Table2Row> paper_table2(const std::vector<std::string>& objects) {
  std::vector<db::Table2Row> rows;
  for (const std::string& object : objects) {
    const Table2Paper* p = find(kTable2, object);
    if (p == nullptr) continue;
    db::Table2Row row;
    row.object = object;
    row.x_mm = ms(kTable2Trials, p->x_mean, p->x_std);
    row.y_mm = ms(kTable2Trials, p->y_mean, p->y_std);
    if (p->theta) row.theta_deg = ms(kTable2Trials, p->theta->first, p->theta->second);
    rows.push_back(row);
  }
  return rows;
}

std::vector<db::Table3Row> paper_table3(const std::vector<std::string>& objects) {
  std::vector<db::Table3Row> rows;
  for (const std::string& object : objects) {
    const Table3Paper* p = find(kTable3, object);
    if (p == nullptr) continue;
    db::Table3Row row;
    row.object = object;
    db::MethodErrors single, multi;
    single.x_mm = ms(kTable3Trials, p->single_x[0], p->single_x[1]);
    single.y_mm = ms(kTable3Trials, p->single_y[0], p->single_y[1]);
    multi.x_mm = ms(kTable3Trials, p->multi_x[0], p->multi_x[1]);
    multi.y_mm = ms(kTable3Trials, p->multi_y[0], p->multi_y[1]);
    if (p->multi_theta) multi.theta_deg = ms(kTable3Trials, p->multi_theta->first, p->multi_theta->second);
    row.single = single;
    row.multi = multi;
    row.x_test = paper_p(p->p_x);
    row.y_test = paper_p(p->p_y);
    rows.push_back(row);
  }
  return rows;
}

std::string paper_reference_note(const std::vector<std::string>& objects) {
  std::vector<std::string> simulated, real, none;
  for (const std::string& object : objects) {
    const Table3Paper* p = find(kTable3, object);
    (p == nullptr ? none : p->simulated ? simulated : real).push_back(object);
  }
  std::string note = "paper: Deng et al., Coarse-to-fine Robotic Pushing, Tables II-III;";
  if (!simulated.empty()) note += fmt::format(" simulation rows for {};", fmt::join(simulated, ", "));
  if (!real.empty())
    note += fmt::format(" real-world rows for {} (modelled here in simulation);", fmt::join(real, ", "));
  if (!none.empty()) note += fmt::format(" no paper numbers for {};", fmt::join(none, ", "));
  note.back() = '\n';
  return note;
}

}  // namespace c2f::app::experiment

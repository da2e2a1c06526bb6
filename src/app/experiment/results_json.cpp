#include "app/experiment/results_json.hpp"

#include <map>

#include "db/queries.hpp"
#include "db/tables.hpp"

namespace c2f::app::experiment {
namespace {

nlohmann::ordered_json pair(const stats::MeanStd& v) { return nlohmann::ordered_json::array({v.mean, v.std}); }

nlohmann::ordered_json optional_pair(const std::optional<stats::MeanStd>& v) {
  return v ? pair(*v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json p_value(const std::optional<stats::WelchResult>& test, bool one_sided) {
  if (!test) return nullptr;
  return one_sided ? test->p_a_greater : test->p_two_sided;
}

}  // namespace

db::TrialFilter run_filter(std::int64_t run_id) {
  db::TrialFilter filter;
  filter.run_id = run_id;
  return filter;
}

nlohmann::ordered_json results_json(db::Database& database, std::int64_t run_id, bool coarse,
                                    const std::vector<std::string>& objects, const std::vector<std::string>& methods,
                                    bool one_sided, std::optional<std::int64_t> run_label, double wall_time_s) {
  std::map<std::pair<std::string, std::string>, int> successes;
  for (const db::TrialRow& t : db::list_trials(database, run_filter(run_id))) {
    if (t.result.status == db::TrialStatus::kSuccess) ++successes[{t.info.object, t.info.method}];
  }
  const auto count = [&](const std::string& object, const std::string& method) {
    const auto it = successes.find({object, method});
    return it == successes.end() ? 0 : it->second;
  };

  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  if (coarse) {
    const std::vector<db::Table2Row> table = db::table2_summary(database, run_id);
    for (const std::string& object : objects) {
      nlohmann::ordered_json row{{"object", object},
                                 {"method", "coarse"},
                                 {"n", 0},
                                 {"successes", count(object, "coarse")},
                                 {"x_mm", nullptr},
                                 {"y_mm", nullptr},
                                 {"theta_deg", nullptr},
                                 {"p_x", nullptr},
                                 {"p_y", nullptr}};
      for (const db::Table2Row& t : table) {
        if (t.object != object) continue;
        row["n"] = t.x_mm.n;
        row["x_mm"] = pair(t.x_mm);
        row["y_mm"] = pair(t.y_mm);
        row["theta_deg"] = optional_pair(t.theta_deg);
      }
      rows.push_back(row);
    }
  } else {
    const std::vector<db::Table3Row> table = db::table3_summary(database, run_id);
    for (const std::string& object : objects) {
      const db::Table3Row* found = nullptr;
      for (const db::Table3Row& t : table) {
        if (t.object == object) found = &t;
      }
      for (const std::string& method : methods) {
        nlohmann::ordered_json row{{"object", object},
                                   {"method", method},
                                   {"n", 0},
                                   {"successes", count(object, method)},
                                   {"x_mm", nullptr},
                                   {"y_mm", nullptr},
                                   {"theta_deg", nullptr},
                                   {"p_x", nullptr},
                                   {"p_y", nullptr}};
        if (found != nullptr) {
          const std::optional<db::MethodErrors>& e = method == "single"   ? found->single
                                                     : method == "vision" ? found->vision
                                                                          : found->multi;
          if (e) {
            row["n"] = e->x_mm.n;
            row["x_mm"] = pair(e->x_mm);
            row["y_mm"] = pair(e->y_mm);
            row["theta_deg"] = optional_pair(e->theta_deg);
          }
          row["p_x"] = p_value(found->x_test, one_sided);
          row["p_y"] = p_value(found->y_test, one_sided);
          if (found->vision) {
            row["p_x_vision"] = p_value(found->vision_x_test, one_sided);
            row["p_y_vision"] = p_value(found->vision_y_test, one_sided);
          }
        }
        rows.push_back(row);
      }
    }
  }
  nlohmann::ordered_json out;
  out["run"] = run_label ? nlohmann::ordered_json(*run_label) : nlohmann::ordered_json(nullptr);
  out["wall_time_s"] = wall_time_s;
  out["rows"] = rows;
  return out;
}

}  // namespace c2f::app::experiment

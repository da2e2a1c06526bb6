// Queries against the example database (tests/db/example_db.cpp): runs, trials, show,
// Table II / III summaries and layouts, export.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "db/export.hpp"
#include "db/queries.hpp"
#include "db/tables.hpp"
#include "example_db.hpp"

namespace c2f::db {
namespace {

using testing::ScratchDir;

class Queries : public ::testing::Test {
 protected:
  void SetUp() override {
    auto writer = Database::open(dir_.file("trials.db"), OpenMode::kReadWrite);
    run_id_ = testing::write_example_run(writer);
    other_run_ = testing::write_example_run(writer);
  }
  Database reader() { return Database::open(dir_.file("trials.db"), OpenMode::kReadOnly); }
  ScratchDir dir_;
  std::int64_t run_id_ = 0, other_run_ = 0;
};

TEST_F(Queries, Runs) {
  auto database = reader();
  const auto runs = list_runs(database);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].id, run_id_);
  EXPECT_EQ(runs[0].command, "c2f experiment fine --trials 3");
  EXPECT_EQ(runs[0].tree_file, "trees/multi_stage.xml");
  EXPECT_EQ(runs[0].seed, 7);
  EXPECT_EQ(runs[0].status, "finished");
  EXPECT_TRUE(runs[0].finished_at.has_value());
  EXPECT_EQ(runs[0].trials, 12);
  EXPECT_EQ(runs[0].successes, 11);
}

TEST_F(Queries, TrialsWithFilters) {
  auto database = reader();
  EXPECT_EQ(list_trials(database).size(), 24u);
  TrialFilter filter;
  filter.run_id = run_id_;
  EXPECT_EQ(list_trials(database, filter).size(), 12u);
  filter.object = "hexagon";
  EXPECT_EQ(list_trials(database, filter).size(), 6u);
  filter.method = "multi";
  const auto trials = list_trials(database, filter);
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_EQ(trials[0].info.trial_index, 9);
  EXPECT_EQ(trials[0].result.error_x_mm, 2.0);
  EXPECT_EQ(trials[0].result.error_theta_deg, -1.0);
  EXPECT_EQ(trials[0].info.outline_mm.size(), 4u);
  EXPECT_EQ(trials[0].info.target->x_mm, 100.0);
  TrialFilter failures;
  failures.status = "failure";
  const auto failed = list_trials(database, failures);
  ASSERT_EQ(failed.size(), 2u);
  EXPECT_EQ(failed[0].result.reason, "lost contact");
  EXPECT_FALSE(failed[0].result.error_theta_deg.has_value());
  failures.status = "broken";
  EXPECT_THROW(list_trials(database, failures), DbError);
}

TEST_F(Queries, ShowTrial) {
  auto database = reader();
  const std::int64_t id = list_trials(database).front().id;
  const TrialDetail detail = show_trial(database, id);
  EXPECT_EQ(detail.trial.info.object, "cuboid");
  EXPECT_EQ(detail.transitions, 4);
  EXPECT_EQ(detail.samples, 6);
  ASSERT_EQ(detail.skills.size(), 1u);
  EXPECT_EQ(detail.skills[0].skill, "PushStage1");
  EXPECT_EQ(detail.skills[0].end_time_s, 1.5);
  ASSERT_EQ(detail.localisations.size(), 1u);
  EXPECT_EQ(detail.localisations[0].truth->theta_deg, 10.0);
  ASSERT_EQ(detail.stages.size(), 3u);
  EXPECT_EQ(detail.stages[1].stage, 2);
  EXPECT_EQ(detail.stages[1].samples, 2);
  EXPECT_DOUBLE_EQ(detail.stages[1].start_time_s, 1.0);
  EXPECT_NEAR(detail.stages[1].ee_path_mm, std::hypot(20.0, 10.0), 1e-9);  // one step inside stage 2
  EXPECT_EQ(trial_transitions(database, id).size(), 4u);
  EXPECT_EQ(trial_transitions(database, id)[3].current, "SUCCESS");
  EXPECT_THROW(show_trial(database, 12345), DbError);
}

TEST_F(Queries, Table2MeanAndStd) {
  auto database = reader();
  const auto rows = table2_summary(database, run_id_);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].object, "cuboid");
  EXPECT_EQ(rows[0].x_mm.n, 6);
  EXPECT_NEAR(rows[0].x_mm.mean, 1.5, 1e-12);  // |x| = 1, 1.5, 2, 1, 1.5, 2
  EXPECT_NEAR(rows[0].x_mm.std, std::sqrt(0.2), 1e-12);
  EXPECT_NEAR(rows[0].y_mm.mean, 1.0, 1e-12);
  ASSERT_TRUE(rows[0].theta_deg.has_value());
  EXPECT_NEAR(rows[0].theta_deg->mean, 2.0, 1e-12);
  EXPECT_EQ(table2_summary(database)[0].x_mm.n, 12);  // both runs pooled
  const std::string text = format_table2(rows);
  EXPECT_NE(text.find("cuboid   6  1.50 ± 0.45  1.0 ± 0.0  2.0 ± 0.0"), std::string::npos) << text;
}

TEST_F(Queries, Table3MeanStdAndWelch) {
  auto database = reader();
  const auto rows = table3_summary(database, run_id_);
  ASSERT_EQ(rows.size(), 2u);
  const Table3Row& cuboid = rows[0];
  ASSERT_TRUE(cuboid.single && cuboid.multi);
  EXPECT_NEAR(cuboid.single->x_mm.mean, 6.0, 1e-12);
  EXPECT_NEAR(cuboid.single->x_mm.std, 2.0, 1e-12);
  EXPECT_NEAR(cuboid.multi->y_mm.std, std::sqrt(3.0), 1e-12);
  EXPECT_FALSE(cuboid.single->theta_deg.has_value());  // N/A, as in the paper
  EXPECT_NEAR(cuboid.multi->theta_deg->mean, 2.0, 1e-12);
  // Welch references from the numerical-integration script (see stats_test.cpp).
  ASSERT_TRUE(cuboid.x_test && cuboid.y_test);
  EXPECT_NEAR(cuboid.x_test->p_two_sided, 0.0547867660411, 1e-10);
  EXPECT_NEAR(cuboid.y_test->p_two_sided, 0.122448428306, 1e-10);
  EXPECT_NEAR(rows[1].x_test->p_two_sided, 0.0753763935806, 1e-10);
  EXPECT_NEAR(rows[1].y_test->p_two_sided, 0.220880840494, 1e-10);
  EXPECT_NEAR(rows[1].multi->theta_deg->mean, 2.0, 1e-12);  // |−1|, 2, 3

  const std::string text = format_table3(rows);
  EXPECT_NE(text.find("cuboid   3/3      6.0 ± 2.0     2.0 ± 1.0    0.0548"), std::string::npos) << text;
  // A reference row (issue 7: the paper's numbers) goes under ours.
  std::vector<Table3Row> paper(1);
  paper[0].object = "cuboid";
  paper[0].single = MethodErrors{{30, 6.0, 3.1}, {30, 5.3, 3.1}, std::nullopt};
  paper[0].multi = MethodErrors{{30, 3.6, 1.6}, {30, 2.3, 1.1}, stats::MeanStd{30, 1.5, 0.9}};
  paper[0].x_test = stats::WelchResult{0, 0, 0.0007, 0};
  paper[0].y_test = stats::WelchResult{0, 0, 0.00001, 0};
  const std::string compared = format_table3(rows, &paper);
  EXPECT_NE(compared.find("  paper  30/30    6.0 ± 3.1     3.6 ± 1.6    0.0007   5.3 ± 3.1     2.3 ± 1.1    < 0.0001"),
            std::string::npos)
      << compared;
  EXPECT_EQ(to_json(rows[0])["x_test"]["p_two_sided"].get<double>(), cuboid.x_test->p_two_sided);
  // One-sided (multi smaller): t > 0 here, so half the two-sided p.
  EXPECT_NE(format_table3(rows, nullptr, "paper", true).find("0.0274"), std::string::npos);
}

TEST(Table3Format, TheVisionOnlyColumnAndItsPValueWhenARowHasIt) {
  std::vector<Table3Row> rows(1);
  rows[0].object = "cuboid";
  rows[0].single = MethodErrors{{30, 6.0, 3.0}, {30, 5.0, 3.0}, std::nullopt};
  rows[0].vision = MethodErrors{{30, 2.5, 1.5}, {30, 2.0, 1.5}, stats::MeanStd{30, 20.0, 10.0}};
  rows[0].multi = MethodErrors{{30, 1.0, 0.5}, {30, 1.5, 0.5}, stats::MeanStd{30, 1.0, 0.5}};
  rows[0].x_test = stats::WelchResult{0, 0, 0.00001, 0};
  rows[0].y_test = stats::WelchResult{0, 0, 0.0002, 0};
  rows[0].vision_x_test = stats::WelchResult{0, 0, 0.0123, 0};
  rows[0].vision_y_test = stats::WelchResult{0, 0, 0.0456, 0};
  const std::string text = format_table3(rows);
  EXPECT_NE(text.find("n (s/v/m)  Single-stage  Vision-only  Multi-stage  p (s/m)   p (v/m)"), std::string::npos)
      << text;
  const char* cuboid = "cuboid  30/30/30   6.0 ± 3.0     2.5 ± 1.5    1.00 ± 0.50  < 0.0001  0.0123";
  EXPECT_NE(text.find(cuboid), std::string::npos) << text;
  EXPECT_NE(text.find("0.0002   0.0456"), std::string::npos) << text;
  EXPECT_EQ(to_json(rows[0])["vision_y_test"]["p_two_sided"].get<double>(), 0.0456);
  // Without the vision method: the paper's layout, unchanged.
  rows[0].vision.reset();
  EXPECT_EQ(format_table3(rows).find("Vision-only"), std::string::npos);
  EXPECT_FALSE(to_json(rows[0]).contains("vision"));
}

TEST_F(Queries, Table3ViewAggregatesInSql) {
  auto database = reader();
  Statement select = database.prepare(
      "SELECT n, mean_x_mm, var_x_mm2 FROM table3_by_run WHERE run_id = ?1 AND object = 'cuboid' AND method = "
      "'single'");
  select.bind(1, run_id_);
  ASSERT_TRUE(select.step());
  EXPECT_EQ(select.column_int(0), 3);
  EXPECT_NEAR(select.column_double(1), 6.0, 1e-12);
  EXPECT_NEAR(select.column_double(2), 4.0, 1e-12);
}

TEST_F(Queries, ExportCsvAndJson) {
  auto database = reader();
  std::ostringstream csv;
  export_csv(database, "trials", csv, run_id_);
  const std::string text = csv.str();
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "id,run_id,trial_index,method,object,position_index,orientation_index,"
            "seed,object_outline,initial_x_mm,initial_y_mm,initial_theta_deg,"
            "target_x_mm,target_y_mm,target_theta_deg,final_x_mm,final_y_mm,"
            "final_theta_deg,error_x_mm,error_y_mm,error_theta_deg,status,reason,"
            "sim_time_s,wall_time_s,ticks,pushes");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 13);
  EXPECT_NE(text.find("\"[[-20.0,-15.0],[20.0,-15.0],[20.0,15.0],[-20.0,15.0]]\""), std::string::npos) << text;
  std::ostringstream transitions;
  export_csv(database, "transitions", transitions);
  const std::string transitions_text = transitions.str();
  EXPECT_EQ(std::count(transitions_text.begin(), transitions_text.end(), '\n'), 1 + 24 * 4);
  const auto rows = export_json(database, "table3", run_id_);
  ASSERT_EQ(rows.size(), 12u);
  EXPECT_EQ(rows[0]["abs_error_x_mm"].get<double>(), 4.0);
  EXPECT_TRUE(rows[0]["abs_error_theta_deg"].is_null());
  std::ostringstream ignored;
  EXPECT_THROW(export_csv(database, "sqlite_schema", ignored), DbError);
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
}

}  // namespace
}  // namespace c2f::db

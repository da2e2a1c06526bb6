// Statistics: mean/std, the regularized incomplete beta, Student's t tail and Welch's test.
//
// Reference values were computed independently of db/stats.cpp (which uses the Numerical
// Recipes incomplete-beta continued fraction): by a throwaway Python script integrating the
// Student t density numerically (tail substitution x = t/u, composite Simpson, 200000 panels,
// lgamma for the constant). The three Welch examples are the ones on Wikipedia's "Welch's
// t-test" page, which gives (rounded) t = −2.46, ν = 25.0, p = 0.021; t = −1.57, ν = 9.9,
// p = 0.149; t = −2.22, ν = 24.5, p = 0.036 — our integration agrees with those roundings.
// Closed forms: Cauchy (ν = 1) P(|T| ≥ 1) = 1/2; ν = 2: P(|T| ≥ t) = 1 − t/√(2 + t²).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stats/stats.hpp"

namespace c2f::stats {
namespace {

TEST(Stats, MeanAndSampleStd) {
  const std::vector<double> values{4.0, 6.0, 8.0};
  const MeanStd result = mean_std(values);
  EXPECT_EQ(result.n, 3);
  EXPECT_DOUBLE_EQ(result.mean, 6.0);
  EXPECT_DOUBLE_EQ(result.std, 2.0);
  EXPECT_EQ(mean_std(std::vector<double>{}).n, 0);
  EXPECT_DOUBLE_EQ(mean_std(std::vector<double>{5.0}).std, 0.0);
}

TEST(Stats, DisplayDecimalsFollowTheData) {
  // Errors of 0.01-0.04 mm keep their digits rather than printing as "0.0 ± 0.0".
  const MeanStd small = mean_std(std::vector<double>{0.01, 0.02, 0.03, 0.04});
  EXPECT_EQ(display_decimals(small), 3);  // std 0.0129
  EXPECT_EQ(display_decimals({6, 6.0, 3.1}), 1);
  EXPECT_EQ(display_decimals({6, 1.5, 0.45}), 2);
  EXPECT_EQ(display_decimals({3, 0.025, 0.0}), 3);  // no spread: the mean's digits
  EXPECT_EQ(display_decimals({3, 2.0, 0.0}), 1);
  EXPECT_EQ(display_decimals({0, 0.0, 0.0}), 1);
  EXPECT_EQ(display_decimals({3, 1.0, 1e-12}), 6);  // capped
}

TEST(Stats, IncompleteBetaClosedForms) {
  for (const double x : {0.0, 0.1, 0.37, 0.5, 0.8, 0.99, 1.0}) {
    EXPECT_NEAR(regularized_incomplete_beta(x, 1.0, 1.0), x, 1e-14);
    EXPECT_NEAR(regularized_incomplete_beta(x, 3.0, 1.0), x * x * x, 1e-14);
    EXPECT_NEAR(regularized_incomplete_beta(x, 1.0, 4.0), 1.0 - std::pow(1.0 - x, 4.0), 1e-14);
    EXPECT_NEAR(regularized_incomplete_beta(x, 2.0, 2.0), 3 * x * x - 2 * x * x * x, 1e-14);
  }
  // Symmetry I_x(a, b) = 1 − I_{1−x}(b, a) for non-integer parameters.
  EXPECT_NEAR(regularized_incomplete_beta(0.3, 2.7, 0.5), 1.0 - regularized_incomplete_beta(0.7, 0.5, 2.7), 1e-14);
  EXPECT_THROW(regularized_incomplete_beta(1.5, 1.0, 1.0), std::domain_error);
  EXPECT_THROW(regularized_incomplete_beta(0.5, 0.0, 1.0), std::domain_error);
}

TEST(Stats, StudentTTailAgainstIndependentValues) {
  EXPECT_NEAR(student_t_two_sided_p(1.0, 1.0), 0.5, 1e-13);
  EXPECT_NEAR(student_t_two_sided_p(1.5, 2.0), 1.0 - 1.5 / std::sqrt(2.0 + 2.25), 1e-13);
  EXPECT_NEAR(student_t_two_sided_p(-1.5, 2.0), 1.0 - 1.5 / std::sqrt(2.0 + 2.25), 1e-13);
  EXPECT_NEAR(student_t_two_sided_p(2.0, 5.0), 0.101939478829859, 1e-12);
  EXPECT_NEAR(student_t_two_sided_p(0.5, 2.5), 0.657697919869729, 1e-12);
  EXPECT_NEAR(student_t_two_sided_p(3.768, 43.4), 0.000491947034690885, 1e-14);
  // A very small p keeps its relative precision.
  EXPECT_NEAR(student_t_two_sided_p(10.0, 20.0) / 3.16378175871439e-09, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(student_t_two_sided_p(0.0, 7.0), 1.0);
}

struct WelchCase {
  std::vector<double> a, b;
  double t, dof, p;
};

TEST(Stats, WelchAgainstWikipediaExamples) {
  const std::vector<WelchCase> cases{
      {{27.5, 21.0, 19.0, 23.6, 17.0, 17.9, 16.9, 20.1, 21.9, 22.6, 23.1, 19.6, 19.0, 21.7, 21.4},
       {27.1, 22.0, 20.8, 23.4, 23.4, 23.5, 25.8, 22.0, 24.8, 20.2, 21.9, 22.1, 22.9, 20.5, 24.4},
       -2.45535639829,
       24.9885292902,
       0.0213780014629},
      {{17.2, 20.9, 22.6, 18.1, 21.7, 21.4, 23.5, 24.2, 14.7, 21.8},
       {21.5, 22.8, 21.0, 23.0, 21.6, 23.6, 22.5, 20.7, 23.4, 21.8,
        20.7, 21.7, 21.5, 22.5, 23.6, 21.5, 22.5, 23.5, 21.5, 21.8},
       -1.5654335236,
       9.90474124865,
       0.148841696605},
      {{19.8, 20.4, 19.6, 17.8, 18.5, 18.9, 18.3, 18.9, 19.5, 22.0},
       {28.2, 26.6, 20.1, 23.3, 25.2, 22.1, 17.7, 27.6, 20.6, 13.7,
        23.2, 17.5, 20.6, 18.0, 23.9, 21.6, 24.3, 20.4, 23.9, 13.3},
       -2.22551203997,
       24.5246349443,
       0.03548453083},
      // The example database's cuboid x errors (tests/db/example_db.cpp).
      {{4, 6, 8}, {1, 2, 3}, 3.09838667697, 2.94117647059, 0.0547867660411},
  };
  for (const WelchCase& c : cases) {
    const auto result = welch_t_test(c.a, c.b);
    ASSERT_TRUE(result.has_value());
    EXPECT_NEAR(result->t, c.t, 1e-9);
    EXPECT_NEAR(result->dof, c.dof, 1e-8);
    EXPECT_NEAR(result->p_two_sided, c.p, 1e-10);
    // One-sided P(T ≥ t): half the two-sided p when t > 0, one minus half when t < 0.
    EXPECT_NEAR(result->p_a_greater, c.t > 0 ? c.p / 2 : 1 - c.p / 2, 1e-10);
  }
}

TEST(Stats, WelchUndefinedCases) {
  EXPECT_FALSE(welch_t_test(std::vector<double>{1.0}, std::vector<double>{1.0, 2.0}).has_value());
  EXPECT_FALSE(welch_t_test(std::vector<double>{2.0, 2.0}, std::vector<double>{3.0, 3.0}).has_value());
  // One sample constant, the other not: defined.
  EXPECT_TRUE(welch_t_test(std::vector<double>{2.0, 2.0}, std::vector<double>{3.0, 4.0}).has_value());
}

}  // namespace
}  // namespace c2f::stats

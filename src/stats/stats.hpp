#pragma once
// Descriptive statistics and Welch's two-sample t-test, for the paper's tables. Pure functions.
#include <optional>
#include <span>

namespace c2f::stats {

/// Count, mean and sample standard deviation (n − 1 denominator; 0 when n < 2).
struct MeanStd {
  int n = 0;
  double mean = 0.0;
  double std = 0.0;
};
/// Precondition: none (an empty span gives n = 0).
MeanStd mean_std(std::span<const double> values);

/// Decimals that print `value` at the precision its data has: the standard deviation to two
/// significant digits (0.013 → 3, 0.45 → 2, 3.1 → 1), or, when it is zero, the mean to two
/// (0.025 → 3); at least 1 and at most 6.
int display_decimals(const MeanStd& value);

struct WelchResult {
  double t = 0.0;            ///< (mean_a − mean_b) / sqrt(var_a/n_a + var_b/n_b)
  double dof = 0.0;          ///< Welch–Satterthwaite degrees of freedom
  double p_two_sided = 1.0;  ///< P(|T| ≥ |t|)
  double p_a_greater = 1.0;  ///< one-sided P(T ≥ t): small when mean_a > mean_b
};
/// Welch's unequal-variance t-test of a against b. nullopt when undefined: fewer than two
/// values in either sample, or both variances zero.
std::optional<WelchResult> welch_t_test(std::span<const double> a, std::span<const double> b);
/// The same from summary statistics (sample standard deviations).
std::optional<WelchResult> welch_t_test(const MeanStd& a, const MeanStd& b);

/// Regularized incomplete beta I_x(a, b). Preconditions: a > 0, b > 0, 0 ≤ x ≤ 1.
double regularized_incomplete_beta(double x, double a, double b);
/// Two-sided tail P(|T| ≥ |t|) of Student's t with `dof` > 0 degrees of freedom.
double student_t_two_sided_p(double t, double dof);

}  // namespace c2f::stats

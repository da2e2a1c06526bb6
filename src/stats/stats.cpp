#include "stats/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace c2f::stats {
namespace {

/// Continued fraction for I_x(a, b) by the modified Lentz method (Numerical Recipes §6.4,
/// betacf). Converges quickly for x < (a + 1) / (a + b + 2).
double beta_continued_fraction(double x, double a, double b) {
  constexpr int kMaxIterations = 500;
  constexpr double kEpsilon = 1e-15;
  constexpr double kTiny = 1e-300;
  const double qab = a + b;
  const double qap = a + 1.0;
  const double qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= kMaxIterations; ++m) {
    const double m2 = 2.0 * m;
    // Even step: d_{2m} = m (b − m) x / ((a + 2m − 1)(a + 2m)).
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    // Odd step: d_{2m+1} = −(a + m)(a + b + m) x / ((a + 2m)(a + 2m + 1)).
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < kEpsilon) return h;
  }
  return h;  // not converged to 1e-15 after 500 steps; still accurate far beyond print precision
}

}  // namespace

MeanStd mean_std(std::span<const double> values) {
  MeanStd result;
  result.n = static_cast<int>(values.size());
  if (values.empty()) return result;
  double sum = 0.0;
  for (const double v : values) sum += v;
  result.mean = sum / result.n;
  if (result.n < 2) return result;
  double squares = 0.0;
  for (const double v : values) squares += (v - result.mean) * (v - result.mean);
  result.std = std::sqrt(squares / (result.n - 1));
  return result;
}

int display_decimals(const MeanStd& value) {
  const double scale = value.std > 0.0 ? value.std : std::fabs(value.mean);
  if (!(scale > 0.0) || !std::isfinite(scale)) return 1;
  // Two significant digits: the first digit sits at 10^floor(log10(scale)).
  const int first_digit = static_cast<int>(std::floor(std::log10(scale)));
  return std::clamp(1 - first_digit, 1, 6);
}

double regularized_incomplete_beta(double x, double a, double b) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0) || !(x <= 1.0)) {
    throw std::domain_error("regularized_incomplete_beta: needs a > 0, b > 0, 0 <= x <= 1");
  }
  if (x == 0.0 || x == 1.0) return x;
  // Prefactor x^a (1 − x)^b / (a B(a, b)), in logs.
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(x, a, b) / a;
  // Symmetry I_x(a, b) = 1 − I_{1−x}(b, a), where the fraction converges fast.
  return 1.0 - front * beta_continued_fraction(1.0 - x, b, a) / b;
}

double student_t_two_sided_p(double t, double dof) {
  if (!(dof > 0.0)) throw std::domain_error("student_t_two_sided_p: dof must be positive");
  if (std::isinf(t)) return 0.0;
  // P(|T| ≥ |t|) = I_{ν/(ν+t²)}(ν/2, 1/2).
  return regularized_incomplete_beta(dof / (dof + t * t), 0.5 * dof, 0.5);
}

std::optional<WelchResult> welch_t_test(const MeanStd& a, const MeanStd& b) {
  if (a.n < 2 || b.n < 2) return std::nullopt;
  const double va = a.std * a.std / a.n;
  const double vb = b.std * b.std / b.n;
  if (va + vb <= 0.0) return std::nullopt;
  WelchResult result;
  result.t = (a.mean - b.mean) / std::sqrt(va + vb);
  result.dof = (va + vb) * (va + vb) / (va * va / (a.n - 1) + vb * vb / (b.n - 1));
  result.p_two_sided = student_t_two_sided_p(result.t, result.dof);
  result.p_a_greater = result.t >= 0.0 ? 0.5 * result.p_two_sided : 1.0 - 0.5 * result.p_two_sided;
  return result;
}

std::optional<WelchResult> welch_t_test(std::span<const double> a, std::span<const double> b) {
  return welch_t_test(mean_std(a), mean_std(b));
}

}  // namespace c2f::stats

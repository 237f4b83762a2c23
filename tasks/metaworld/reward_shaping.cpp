#include "reward_shaping.hpp"

#include <algorithm>
#include <cmath>

namespace lwm::metaworld {

double tolerance(double x, double lower, double upper, double margin, double value_at_margin,
                 Sigmoid sigmoid) {
  if (x >= lower && x <= upper) return 1.0;
  if (margin <= 0) return 0.0;
  const double d = (x < lower ? lower - x : x - upper) / margin;
  if (sigmoid == Sigmoid::gaussian) {
    const double scale = std::sqrt(-2.0 * std::log(value_at_margin));
    return std::exp(-0.5 * (d * scale) * (d * scale));
  }
  const double scale = std::sqrt(1.0 / value_at_margin - 1.0);
  return 1.0 / ((d * scale) * (d * scale) + 1.0);
}

double prism_tolerance(const Vec3& p, const Vec3& zero, const Vec3& one) {
  double product = 1.0;
  for (int i = 0; i < 3; ++i) {
    const double lo = std::min(zero[i], one[i]), hi = std::max(zero[i], one[i]);
    if (p[i] < lo || p[i] > hi) return 1.0;
    product *= (p[i] - zero[i]) / (one[i] - zero[i]);
  }
  return product;
}

double hamacher_product(double a, double b) {
  const double denominator = a + b - a * b;
  return denominator > 0 ? a * b / denominator : 0.0;
}

}  // namespace lwm::metaworld

#pragma once
// Meta-World's v2 reward building blocks (docs/metaworld.md, "Meta-World's definitions"), written
// from their definitions.

namespace lwm::metaworld {

/// dm_control-style tolerance with the "long_tail" sigmoid: 1 inside [lower, upper], falling
/// to `value_at_margin` at a distance `margin` outside, as 1 / (1 + (d * s)^2).
double tolerance(double x, double lower, double upper, double margin,
                 double value_at_margin = 0.1);

/// a*b / (a + b - a*b), 0 when both are 0.
double hamacher_product(double a, double b);

}  // namespace lwm::metaworld

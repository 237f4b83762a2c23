#pragma once
// Meta-World's v2 reward building blocks (docs/metaworld-definitions.md), written
// from their definitions.
#include <lwm/state.hpp>

namespace lwm::metaworld {

/// How tolerance() falls outside its bounds, d being the distance outside over the margin:
/// long_tail as 1 / (1 + (d s)^2), gaussian as exp(-(d s)^2 / 2), s chosen so that both give
/// `value_at_margin` at d = 1.
enum class Sigmoid { long_tail, gaussian };

/// dm_control-style tolerance: 1 inside [lower, upper], falling to `value_at_margin` at a
/// distance `margin` outside.
double tolerance(double x, double lower, double upper, double margin,
                 double value_at_margin = 0.1, Sigmoid sigmoid = Sigmoid::long_tail);

/// Meta-World's rect_prism_tolerance: inside the box spanned by corners `zero` and `one`, the
/// product over the axes of how far `p` is from `zero` towards `one`; 1 outside it.
double prism_tolerance(const Vec3& p, const Vec3& zero, const Vec3& one);

/// a*b / (a + b - a*b), 0 when both are 0.
double hamacher_product(double a, double b);

}  // namespace lwm::metaworld

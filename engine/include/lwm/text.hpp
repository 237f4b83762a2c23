#pragma once
// Small pieces of the texts lwm writes (task descriptions, feedback, planner notes, LLM prompts):
// name lists read from parameters, and numbers and points as those texts write them. These texts
// end up in prompts and in the replay caches keyed on them, so their formats never change.
#include <lwm/state.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace lwm {

/// The names in a comma-separated list, without the spaces and tabs around them; empty entries
/// are dropped ("a, b,,c " -> {"a", "b", "c"}).
std::vector<std::string> split_names(const std::string& list);

/// `v` as an std::ostream writes it by default (at most six significant digits), and 0 when
/// |v| < 1e-9, so that rounding noise shows as 0: "0.25", "1.5e-05", "0".
std::string fmt(double v);
/// `v` with `decimals` digits after the point (std::fixed); a value that rounds to zero is
/// written without a sign: fmt(-0.0002, 3) is "0.000".
std::string fmt(double v, int decimals);
/// `v` as std::fixed writes it with `decimals` digits after the point, a negative value that
/// rounds to zero included: fmt_fixed(-0.0002, 3) is "-0.000".
std::string fmt_fixed(double v, int decimals);

/// "(x, y, z)", each coordinate as fmt(double) writes it.
std::string fmt(const Vec3& v);
/// "(x, y, z)", each coordinate as fmt(double, decimals) writes it.
std::string fmt(const Vec3& v, int decimals);
/// "(x, y, z)", each coordinate as fmt_fixed(double, decimals) writes it.
std::string fmt_fixed(const Vec3& v, int decimals);

/// "[lo, hi]", each bound as fmt(double) writes it: fmt_interval(-0.1, 0.1) is "[-0.1, 0.1]".
std::string fmt_interval(double lo, double hi);
/// `box` on the axes named in `axes` (of "xyz", in the order given), each as "<axis> in [lo, hi]"
/// (fmt_interval), joined by ", ": fmt_ranges(b, "xy") is "x in [-0.1, 0.1], y in [0.6, 0.7]".
std::string fmt_ranges(const Box& box, std::string_view axes);

}  // namespace lwm

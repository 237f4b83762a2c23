// Name lists and number formats of lwm's texts (lwm/text.hpp).
#include <lwm/demand.hpp>
#include <lwm/text.hpp>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace lwm {

namespace {

// `v` in the stream's default format, or std::fixed with `decimals` >= 0; 0 when |v| < zero_below.
std::string number(double v, int decimals, double zero_below) {
  std::ostringstream o;
  if (decimals >= 0) o << std::fixed << std::setprecision(decimals);
  o << (std::abs(v) < zero_below ? 0.0 : v);
  return o.str();
}

template <class Format>
std::string point(const Vec3& v, Format f) {
  return "(" + f(v.x()) + ", " + f(v.y()) + ", " + f(v.z()) + ")";
}

}  // namespace

std::vector<std::string> split_names(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

std::string fmt(double v) { return number(v, -1, 1e-9); }
std::string fmt(double v, int decimals) { return number(v, decimals, 0.5 * std::pow(10.0, -decimals)); }
std::string fmt_fixed(double v, int decimals) { return number(v, decimals, 0.0); }

std::string fmt(const Vec3& v) {
  return point(v, [](double x) { return fmt(x); });
}
std::string fmt(const Vec3& v, int decimals) {
  return point(v, [decimals](double x) { return fmt(x, decimals); });
}
std::string fmt_fixed(const Vec3& v, int decimals) {
  return point(v, [decimals](double x) { return fmt_fixed(x, decimals); });
}

std::string fmt_interval(double lo, double hi) { return "[" + fmt(lo) + ", " + fmt(hi) + "]"; }

std::string fmt_ranges(const Box& box, std::string_view axes) {
  std::string out;
  for (const char axis : axes) {
    const int i = axis - 'x';
    LWM_DEMAND(i >= 0 && i < 3);
    if (!out.empty()) out += ", ";
    out += std::string(1, axis) + " in " + fmt_interval(box.lo[i], box.hi[i]);
  }
  return out;
}

}  // namespace lwm

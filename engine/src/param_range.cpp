// ParamRange (lwm/param_table.hpp): the syntax of a parameter's declared range, and the check
// of a value against it.
#include <lwm/param_table.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>

namespace lwm {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

double bound(const std::string& text, const std::string& range) {
  const std::string t = trim(text);
  if (t == "inf" || t == "+inf") return std::numeric_limits<double>::infinity();
  if (t == "-inf") return -std::numeric_limits<double>::infinity();
  double v = 0.0;
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size())
    throw Error("range '" + range + "': bound '" + t + "' is not a number, inf or -inf");
  return v;
}

}  // namespace

ParamRange ParamRange::parse(const std::string& text, const std::string& type) {
  ParamRange r;
  const std::string t = trim(text);
  if (t.empty()) return r;
  const bool numeric = type == "int" || type == "double";
  if (t.front() == '[' || t.front() == '(') {
    if (!numeric) throw Error("range '" + t + "': an interval needs an int or double parameter, not " + type);
    const auto comma = t.find(',');
    if (t.size() < 5 || comma == std::string::npos || (t.back() != ']' && t.back() != ')'))
      throw Error("range '" + t + "' is not of the form [lo, hi], (lo, hi), [lo, hi) or (lo, hi]");
    r.form = Form::interval;
    r.lo_open = t.front() == '(';
    r.hi_open = t.back() == ')';
    r.lo = bound(t.substr(1, comma - 1), t);
    r.hi = bound(t.substr(comma + 1, t.size() - comma - 2), t);
    if (!(r.lo <= r.hi)) throw Error("range '" + t + "': the lower bound is above the upper one");
    return r;
  }
  if (type != "string") throw Error("range '" + t + "': choices a|b|c need a string parameter, not " + type);
  r.form = Form::choices;
  std::string cur;
  for (char c : t + "|") {
    if (c != '|') {
      cur += c;
      continue;
    }
    if (trim(cur).empty()) throw Error("range '" + t + "': an empty choice");
    r.choices.push_back(trim(cur));
    cur.clear();
  }
  return r;
}

std::string ParamRange::problem(const std::string& value) const {
  switch (form) {
    case Form::any:
      return "";
    case Form::interval: {
      double v = 0.0;
      try {
        v = std::stod(value);
      } catch (const std::exception&) {
        return "'" + value + "' is not a number";
      }
      const bool above_lo = lo_open ? v > lo : v >= lo;
      const bool below_hi = hi_open ? v < hi : v <= hi;
      if (above_lo && below_hi) return "";
      auto text = [](double b) {
        if (std::isinf(b)) return std::string(b > 0 ? "inf" : "-inf");
        char t[32];
        std::snprintf(t, sizeof t, "%g", b);
        return std::string(t);
      };
      return value + " is outside " + (lo_open ? "(" : "[") + text(lo) + ", " + text(hi) + (hi_open ? ")" : "]");
    }
    case Form::choices: {
      for (const auto& c : choices)
        if (c == value) return "";
      std::string all;
      for (const auto& c : choices) all += (all.empty() ? "" : ", ") + c;
      return "'" + value + "' is not one of " + all;
    }
  }
  return "";
}

namespace detail {
std::string fingerprint_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
}  // namespace detail

}  // namespace lwm

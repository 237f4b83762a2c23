#include "convert.hpp"

#include <cstring>

namespace lwm::py {

pyb::array_t<double> to_numpy(const Eigen::VectorXd& v) {
  pyb::array_t<double> a(v.size());
  if (v.size() > 0) std::memcpy(a.mutable_data(), v.data(), sizeof(double) * static_cast<std::size_t>(v.size()));
  return a;
}

pyb::array_t<double> to_numpy(const Eigen::MatrixXd& m) {
  pyb::array_t<double> a({m.rows(), m.cols()});
  auto w = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) w(i, j) = m(i, j);
  return a;
}

pyb::array_t<double> to_numpy(const std::vector<Vec3>& rows) {
  pyb::array_t<double> a({static_cast<pyb::ssize_t>(rows.size()), pyb::ssize_t{3}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int j = 0; j < 3; ++j) w(static_cast<pyb::ssize_t>(i), j) = rows[i][j];
  return a;
}

namespace {

pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast> as_float_array(const pyb::handle& obj,
                                                                               const std::string& what) {
  if (obj.is_none()) throw Error(what + " is None; expected an array of numbers");
  auto a = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(obj);
  if (!a) {
    PyErr_Clear();
    throw Error(what + " is not an array of numbers (got " +
                std::string(pyb::str(pyb::type::handle_of(obj).attr("__name__"))) + ")");
  }
  return a;
}

}  // namespace

Eigen::VectorXd vector_from(const pyb::handle& obj, const std::string& what) {
  auto a = as_float_array(obj, what);
  if (a.ndim() != 1)
    throw Error(what + " must be one-dimensional; got an array of " + std::to_string(a.ndim()) + " dimensions");
  Eigen::VectorXd v(a.shape(0));
  if (v.size() > 0) std::memcpy(v.data(), a.data(), sizeof(double) * static_cast<std::size_t>(v.size()));
  return v;
}

Eigen::MatrixXd matrix_from(const pyb::handle& obj, const std::string& what) {
  auto a = as_float_array(obj, what);
  if (a.ndim() != 2)
    throw Error(what + " must be two-dimensional (one row per copy); got " + std::to_string(a.ndim()) +
                " dimensions");
  Eigen::MatrixXd m(a.shape(0), a.shape(1));
  auto r = a.unchecked<2>();
  for (pyb::ssize_t i = 0; i < a.shape(0); ++i)
    for (pyb::ssize_t j = 0; j < a.shape(1); ++j) m(i, j) = r(i, j);
  return m;
}

std::optional<std::uint64_t> seed_from(const pyb::handle& obj, const std::string& what) {
  if (obj.is_none()) return std::nullopt;
  if (PyBool_Check(obj.ptr()) || !PyIndex_Check(obj.ptr()))
    throw Error(what + " must be None or a whole number from 0 to 2**64 - 1");
  pyb::int_ i = pyb::reinterpret_steal<pyb::int_>(PyNumber_Index(obj.ptr()));
  const unsigned long long v = PyLong_AsUnsignedLongLong(i.ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    throw Error(what + " = " + std::string(pyb::str(obj)) + " is out of range: a seed is a whole number from 0 to 2**64 - 1");
  }
  return static_cast<std::uint64_t>(v);
}

std::string param_text(const pyb::handle& value) {
  if (PyBool_Check(value.ptr())) return value.ptr() == Py_True ? "true" : "false";
  return std::string(pyb::str(value));
}

std::map<std::string, std::string> options_from(const pyb::dict& d) {
  std::map<std::string, std::string> out;
  for (const auto& [k, v] : d) out[std::string(pyb::str(k))] = param_text(v);
  return out;
}

}  // namespace lwm::py

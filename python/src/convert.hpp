#pragma once
// Conversions between numpy / Python values and the engine's Eigen types, with checks that turn
// bad input into ValueError (through lwm::Error) instead of a crash.
#include <lwm/error.hpp>
#include <lwm/state.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lwm::py {

namespace pyb = pybind11;

/// A 1-D float64 array (a copy).
pyb::array_t<double> to_numpy(const Eigen::VectorXd& v);
/// A C-ordered 2-D float64 array (a copy).
pyb::array_t<double> to_numpy(const Eigen::MatrixXd& m);
/// Rows of 3-vectors as an (n, 3) array.
pyb::array_t<double> to_numpy(const std::vector<Vec3>& rows);

/// A vector of `what` from anything numpy reads as numbers of one dimension; throws lwm::Error
/// (ValueError) naming `what` otherwise. Sizes and finiteness are the caller's to check.
Eigen::VectorXd vector_from(const pyb::handle& obj, const std::string& what);
/// A matrix from a 2-D array-like, likewise.
Eigen::MatrixXd matrix_from(const pyb::handle& obj, const std::string& what);

/// None, or a whole number in [0, 2^64): a seed.
std::optional<std::uint64_t> seed_from(const pyb::handle& obj, const std::string& what);

/// A plugin parameter's text: Python bools as true/false, everything else as str().
std::string param_text(const pyb::handle& value);
/// {key: value} of family options as strings.
std::map<std::string, std::string> options_from(const pyb::dict& d);

}  // namespace lwm::py

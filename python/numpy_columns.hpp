// criminowl's Python module: numpy arrays into the engine's columns and out of its results, in C++
// (one copy per column, no Python loop over rows).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include "harness/core/engine.hpp"
#include "harness/core/registry.hpp"

namespace criminowl::python {

// The columns of `inputs`, a mapping from a column name ("x", "p.y") to a 1-D array, or from a
// vector argument's name ("p") to an (N, k) array of its k components. Throws std::invalid_argument
// naming the key whose array has the wrong shape (missing and unknown columns are left to
// inputs_from_columns, which names them all), pybind11::type_error for a value that is no array
// of numbers.
std::vector<harness::Column> columns_from_mapping(const harness::FunctionSpec& spec, pybind11::handle inputs);

// The expected results of `rows` samples: shape (N,) for a scalar result, (N, k) for a vector.
std::vector<double> expected_values(const harness::FunctionSpec& spec, pybind11::handle expected, size_t rows);

// Results as numpy: float64 on cpu64; float32 elsewhere, or int32 / uint32 for an int / uint
// result. Shape (N,) for a scalar result, (N, k) for a vector.
pybind11::array result_array(const harness::FunctionSpec& spec, harness::Backend backend,
                             const std::vector<double>& values);

}  // namespace criminowl::python

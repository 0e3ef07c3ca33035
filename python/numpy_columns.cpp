#include "python/numpy_columns.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>

namespace criminowl::python {

namespace h = criminowl::harness;
namespace py = pybind11;

namespace {

// Any array or sequence of numbers, as C-ordered doubles (ints and float32 convert exactly).
using Numbers = py::array_t<double, py::array::c_style | py::array::forcecast>;

Numbers as_numbers(py::handle value, const std::string& what) {
  Numbers array = Numbers::ensure(value);
  if (!array) throw py::type_error(what + " is not an array of numbers (got " + std::string(py::repr(value)) + ")");
  return array;
}

// As numpy writes a shape: (), (5,), (5, 3).
std::string shape_text(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < array.ndim(); ++d) text += (d ? ", " : "") + std::to_string(array.shape(d));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

// The argument named `name` and the index of its first column, or null.
const h::Arg* find_arg(const h::FunctionSpec& spec, const std::string& name, size_t& first_column) {
  first_column = 0;
  for (const h::Arg& arg : spec.args) {
    if (arg.name == name) return &arg;
    first_column += size_t(arg.type.components);
  }
  return nullptr;
}

}  // namespace

std::vector<h::Column> columns_from_mapping(const h::FunctionSpec& spec, py::handle inputs) {
  if (!py::hasattr(inputs, "items"))
    throw py::type_error("inputs must be a mapping from column name to array (a dict), got " +
                         std::string(py::str(py::type::handle_of(inputs).attr("__name__"))));
  const std::vector<std::string> names = spec.input_columns();
  std::vector<h::Column> columns;
  for (const py::handle item : inputs.attr("items")()) {
    const py::tuple pair = py::reinterpret_borrow<py::tuple>(item);
    if (!py::isinstance<py::str>(pair[0]))
      throw py::type_error("inputs are keyed by column name (str), got " + std::string(py::repr(pair[0])));
    const std::string key = pair[0].cast<std::string>();
    const Numbers array = as_numbers(pair[1], "inputs[\"" + key + "\"]");
    size_t first = 0;
    const h::Arg* arg = find_arg(spec, key, first);
    const int components = arg ? arg->type.components : 1;
    const std::string vector_shape = "(N, " + std::to_string(components) + ")";
    if (array.ndim() == 1 && components > 1)
      throw std::invalid_argument(spec.name + ": " + key + " is a " + arg->type.glsl() + ": give an array of shape " +
                                  vector_shape + " or its columns " + names[first] + "... (got shape " +
                                  shape_text(array) + ")");
    if (array.ndim() == 1) {
      columns.push_back({key, std::vector<double>(array.data(), array.data() + array.size())});
    } else if (array.ndim() == 2 && !arg) {
      columns.push_back({key, {}});  // not an argument: inputs_from_columns names it with the rest
    } else if (array.ndim() == 2 && array.shape(1) == components && components > 1) {
      const auto rows = array.unchecked<2>();
      for (int c = 0; c < components; ++c) {
        h::Column column{names[first + size_t(c)], std::vector<double>(size_t(rows.shape(0)))};
        for (py::ssize_t i = 0; i < rows.shape(0); ++i) column.values[size_t(i)] = rows(i, c);
        columns.push_back(std::move(column));
      }
    } else if (array.ndim() == 2) {
      throw std::invalid_argument(spec.name + ": " + key + " is a " + arg->type.glsl() +
                                  ": its array must have shape " +
                                  (components > 1 ? vector_shape : std::string("(N,)")) + ", got " + shape_text(array));
    } else {
      throw std::invalid_argument(spec.name + ": inputs[\"" + key + "\"] has shape " + shape_text(array) +
                                  ": expected (N,), or (N, k) for a vector argument");
    }
  }
  return columns;
}

std::vector<double> expected_values(const h::FunctionSpec& spec, py::handle expected, size_t rows) {
  const Numbers array = as_numbers(expected, "expected");
  const int k = spec.output_components();
  const bool shaped = k == 1 ? array.ndim() == 1 : array.ndim() == 2 && array.shape(1) == k;
  if (!shaped)
    throw std::invalid_argument(spec.name + " returns a " + spec.result.glsl() + ": expected must have shape " +
                                (k == 1 ? std::string("(N,)") : "(N, " + std::to_string(k) + ")") + ", got " +
                                shape_text(array));
  if (size_t(array.shape(0)) != rows)
    throw std::invalid_argument(spec.name + ": expected has " + std::to_string(array.shape(0)) +
                                " rows, the inputs have " + std::to_string(rows));
  return std::vector<double>(array.data(), array.data() + array.size());
}

namespace {

template <class T>
py::array filled(const std::vector<py::ssize_t>& shape, const std::vector<double>& values) {
  py::array_t<T> array(shape);
  T* out = array.mutable_data();
  for (size_t i = 0; i < values.size(); ++i) out[i] = T(values[i]);
  return std::move(array);
}

}  // namespace

py::array result_array(const h::FunctionSpec& spec, h::Backend backend, const std::vector<double>& values) {
  const size_t k = size_t(spec.output_components());
  const auto rows = py::ssize_t(values.size() / k);
  const std::vector<py::ssize_t> shape = k == 1 ? std::vector<py::ssize_t>{rows} : std::vector{rows, py::ssize_t(k)};
  if (backend == h::Backend::Cpu64) return filled<double>(shape, values);
  switch (spec.result.kind) {
    case h::ScalarKind::Int: return filled<int32_t>(shape, values);
    case h::ScalarKind::Uint: return filled<uint32_t>(shape, values);
    case h::ScalarKind::Float: break;
  }
  return filled<float>(shape, values);
}

}  // namespace criminowl::python

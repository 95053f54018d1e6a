#include "bindings.hpp"
#include "mot3d/strings.hpp"

#include <cmath>
#include <sstream>

namespace mot3d::python {

namespace {

std::string shape_of(const py::array& a) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s << (i ? ", " : "") << a.shape(i) << (a.ndim() == 1 ? "," : "");
  s << ")";
  return s.str();
}

std::string expected(const char* name, const std::string& shape) { return std::string(name) + " must be " + shape; }

// np.asarray(obj) for array-likes; strings and mappings are not array-likes here.
py::array as_array(py::handle obj, const char* name, const std::string& shape) {
  const bool array_like = py::isinstance<py::array>(obj) ||
                          (py::isinstance<py::sequence>(obj) && !py::isinstance<py::str>(obj) &&
                           !py::isinstance<py::bytes>(obj));
  if (!array_like)
    throw py::type_error(expected(name, shape) + " array-like, got " + std::string(py::str(py::type::of(obj).attr("__name__"))));
  py::array a = py::array::ensure(obj);
  if (!a) throw py::value_error(expected(name, shape) + ", got a ragged or non-numeric sequence");
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::value_error(expected(name, shape) + " of real numbers, got dtype " + std::string(py::str(a.dtype())));
  return a;
}

py::array_t<double> checked(const py::array& a, const char* name, const std::string& shape) {
  auto d = py::array_t<double, py::array::forcecast>::ensure(a);  // a view when already float64
  if (!d) throw py::value_error(expected(name, shape) + ", got dtype " + std::string(py::str(a.dtype())));
  auto bad = [&](py::ssize_t row, double v) {
    std::ostringstream s;
    s << name << " must be finite, got " << v << " in row " << row;
    throw py::value_error(s.str());
  };
  if (d.ndim() == 1) {
    const auto v = d.unchecked<1>();
    for (py::ssize_t i = 0; i < v.shape(0); ++i)
      if (!std::isfinite(v(i))) bad(i, v(i));
  } else {
    const auto v = d.unchecked<2>();
    for (py::ssize_t i = 0; i < v.shape(0); ++i)
      for (py::ssize_t j = 0; j < v.shape(1); ++j)
        if (!std::isfinite(v(i, j))) bad(i, v(i, j));
  }
  return d;
}

std::string rows_note(py::ssize_t rows) {
  return rows >= 0 ? " with N = " + std::to_string(rows) + " (the rows of boxes)" : "";
}

}  // namespace

py::array_t<double> matrix_arg(py::handle obj, const char* name, py::ssize_t cols, py::ssize_t rows) {
  const std::string shape = "(N, " + std::to_string(cols) + ")";
  py::array a = as_array(obj, name, shape);
  if (a.size() == 0 && a.ndim() == 1 && rows <= 0) a = a.attr("reshape")(0, cols);  // [] means no rows
  if (a.ndim() != 2 || a.shape(1) != cols || (rows >= 0 && a.shape(0) != rows))
    throw py::value_error(expected(name, shape) + rows_note(rows) + ", got " + shape_of(a));
  return checked(a, name, shape);
}

py::array_t<double> vector_arg(py::handle obj, const char* name, py::ssize_t rows) {
  py::array a = as_array(obj, name, "(N,)");
  if (a.ndim() != 1 || (rows >= 0 && a.shape(0) != rows))
    throw py::value_error(expected(name, "(N,)") + rows_note(rows) + ", got " + shape_of(a));
  return checked(a, name, "(N,)");
}

std::vector<Category> category_names(const std::vector<std::string>& names, const char* argument) {
  std::vector<Category> out;
  for (const auto& n : names) {
    const Category c = category_from_string(n);
    if (c == Category::Unknown)
      throw py::value_error(std::string(argument) + ": unknown class " + quoted_value(n) + " (Car, Pedestrian, Cyclist)");
    out.push_back(c);
  }
  return out;
}

std::vector<Category> categories_arg(py::handle obj, const char* name, py::ssize_t rows) {
  std::vector<Category> out;
  out.reserve(static_cast<std::size_t>(rows));
  auto from_int = [&](long long v) {
    if (v < 0 || v > static_cast<long long>(Category::Unknown))
      throw py::value_error(std::string(name) + ": class index " + std::to_string(v) +
                            " out of range (0 Car, 1 Pedestrian, 2 Cyclist, 3 Unknown)");
    out.push_back(static_cast<Category>(v));
  };
  if (rows == 0 && py::isinstance<py::array>(obj) && py::reinterpret_borrow<py::array>(obj).size() == 0)
    return out;  // np.array([]) is float64: any empty array is no categories
  const char kind = py::isinstance<py::array>(obj) ? py::reinterpret_borrow<py::array>(obj).dtype().kind() : 0;
  if (kind && kind != 'U' && kind != 'O') {  // a numeric array: integers only; names go the slow way
    auto a = py::reinterpret_borrow<py::array>(obj);
    if (kind != 'i' && kind != 'u')
      throw py::value_error(std::string(name) + " must be (N,) class names or integers, got dtype " +
                            std::string(py::str(a.dtype())));
    if (a.ndim() != 1 || a.shape(0) != rows)
      throw py::value_error(std::string(name) + " must be (N,)" + rows_note(rows) + ", got " + shape_of(a));
    auto v = py::array_t<long long, py::array::forcecast>::ensure(a).unchecked<1>();
    for (py::ssize_t i = 0; i < rows; ++i) from_int(v(i));
    return out;
  }
  if (!py::isinstance<py::sequence>(obj) || py::isinstance<py::str>(obj))
    throw py::type_error(std::string(name) + " must be a sequence of (N,) class names or integers, got " +
                         std::string(py::str(py::type::of(obj).attr("__name__"))));
  auto seq = py::reinterpret_borrow<py::sequence>(obj);
  if (static_cast<py::ssize_t>(seq.size()) != rows)
    throw py::value_error(std::string(name) + " must be (N,)" + rows_note(rows) + ", got (" +
                          std::to_string(seq.size()) + ",)");
  for (auto item : seq) {
    if (py::isinstance<py::str>(item)) {
      const std::string s = item.cast<std::string>();
      const Category c = category_from_string(s);
      if (c == Category::Unknown && s != "Unknown" && s != "unknown")
        throw py::value_error(std::string(name) + ": unknown class " + quoted_value(s) + " (Car, Pedestrian, Cyclist, Unknown)");
      out.push_back(c);
    } else if (py::isinstance<py::int_>(item) || py::hasattr(item, "__index__")) {
      from_int(py::int_(item).cast<long long>());
    } else {
      throw py::type_error(std::string(name) + " must hold class names or integers, got " +
                           std::string(py::str(py::type::of(item).attr("__name__"))));
    }
  }
  return out;
}

py::array_t<double> new_array(std::vector<py::ssize_t> shape) { return py::array_t<double>(shape); }

void put_box(double* out, const Box3D& b) {
  out[0] = b.x, out[1] = b.y, out[2] = b.z, out[3] = b.l, out[4] = b.w, out[5] = b.h, out[6] = b.yaw;
}

}  // namespace mot3d::python

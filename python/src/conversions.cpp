// The shared helpers of bindings.hpp: options from keyword arguments, dicts
// of records, and numpy <-> library conversions.
#include "bindings.hpp"

#include <inertigrasp/planner/environment.hpp>

#include <cmath>
#include <sstream>

namespace inertigrasp::python {
namespace {

bool is_options_object(const py::handle& value) { return py::hasattr(value, "_fields"); }

std::string accepted_fields(const py::handle& target) {
  std::string list;
  for (const auto& name : target.attr("_fields")) list += (list.empty() ? "" : ", ") + py::str(name).cast<std::string>();
  return list;
}

std::string shape_text(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) text += (i ? ", " : "") + std::to_string(a.shape(i));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

py::object plain_value(const py::handle& value) {
  if (is_options_object(value)) return to_dict(value);
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    py::list items;
    for (const auto& item : value) items.append(plain_value(item));
    return items;
  }
  if (py::isinstance<py::array>(value)) return value.attr("tolist")();
  // Enums (pybind11's have __members__) as their library names.
  if (py::hasattr(py::type::of(value), "__members__") && !py::isinstance<py::int_>(value)) return py::str(value);
  return py::reinterpret_borrow<py::object>(value);
}

}  // namespace

void apply_options(py::object target, const py::dict& values, const std::string& what) {
  for (const auto& [key_handle, value] : values) {
    const std::string key = py::str(key_handle);
    bool known = false;
    for (const auto& name : target.attr("_fields"))
      if (py::str(name).cast<std::string>() == key) known = true;
    if (!known)
      throw py::type_error(what + ": unknown option '" + key + "' (accepted: " + accepted_fields(target) + ")");
    py::object current = target.attr(key.c_str());
    if (py::isinstance<py::dict>(value) && is_options_object(current)) {
      apply_options(current, py::reinterpret_borrow<py::dict>(value), what + "." + key);
      // Nested structs are returned by reference; setting them back also
      // covers accessors that return copies.
      target.attr(key.c_str()) = current;
    } else {
      target.attr(key.c_str()) = value;
    }
  }
}

py::dict to_dict(const py::handle& object) {
  py::dict out;
  for (const auto& name : object.attr("_fields")) out[name] = plain_value(object.attr(name));
  return out;
}

std::string options_repr(const py::handle& object) {
  std::string text = py::str(py::type::of(object).attr("__name__"));
  text += "(";
  bool first = true;
  for (const auto& name : object.attr("_fields")) {
    text += (first ? "" : ", ") + py::str(name).cast<std::string>() + "=" +
            py::repr(object.attr(name)).cast<std::string>();
    first = false;
  }
  return text + ")";
}

std::vector<Eigen::Vector3d> points_from_array(const py::handle& array, const char* what) {
  const Points a = Points::ensure(array);
  if (!a) {
    PyErr_Clear();
    throw InputError(std::string(what) + ": not convertible to an array of float64 (accepted: N x 3 numbers)");
  }
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw InputError(std::string(what) + ": shape " + shape_text(a) + " (accepted: N x 3)");
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(a.shape(0)));
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) points[static_cast<std::size_t>(i)] = {r(i, 0), r(i, 1), r(i, 2)};
  return points;
}

std::vector<geometry::Triangle> triangles_from_array(const py::handle& array, const char* what) {
  using Indices = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
  const py::array raw = py::array::ensure(array);
  if (!raw) {
    PyErr_Clear();
    throw InputError(std::string(what) + ": not convertible to an integer array (accepted: N x 3 vertex indices)");
  }
  if (raw.size() > 0 && raw.dtype().kind() != 'i' && raw.dtype().kind() != 'u')
    throw InputError(std::string(what) + ": dtype " + py::str(raw.dtype()).cast<std::string>() +
                     " (accepted: N x 3 integer vertex indices)");
  const Indices a = Indices::ensure(raw);
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw InputError(std::string(what) + ": shape " + shape_text(a) + " (accepted: N x 3)");
  std::vector<geometry::Triangle> triangles(static_cast<std::size_t>(a.shape(0)));
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (int k = 0; k < 3; ++k) {
      const std::int64_t index = r(i, k);
      if (index < 0 || index > static_cast<std::int64_t>(UINT32_MAX))
        throw InputError(std::string(what) + ": triangle " + std::to_string(i) + " has vertex index " +
                         std::to_string(index) + " (accepted: 0 .. 2^32 - 1)");
      triangles[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)] = static_cast<geometry::Index>(index);
    }
  return triangles;
}

geometry::TriangleMesh mesh_from_arrays(const py::handle& vertices, const py::handle& triangles) {
  geometry::TriangleMesh mesh;
  mesh.vertices = points_from_array(vertices, "vertices");
  mesh.triangles = triangles_from_array(triangles, "triangles");
  return mesh;
}

std::vector<wrench::Contact> contacts_from_arrays(const py::handle& positions, const py::handle& normals,
                                                  const py::handle& mu, wrench::ContactModel model,
                                                  double torsional_mu) {
  const std::vector<Eigen::Vector3d> p = points_from_array(positions, "positions");
  const std::vector<Eigen::Vector3d> n = points_from_array(normals, "normals");
  if (p.size() != n.size())
    throw InputError("normals: " + std::to_string(n.size()) + " rows for " + std::to_string(p.size()) +
                     " positions (accepted: one inward normal per contact)");
  std::vector<double> mus;
  if (py::isinstance<py::float_>(mu) || py::isinstance<py::int_>(mu) ||
      (py::isinstance<py::array>(mu) && py::array::ensure(mu).ndim() == 0)) {
    mus.assign(p.size(), mu.cast<double>());
  } else {
    const Points a = Points::ensure(mu);
    if (!a || a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != p.size()) {
      PyErr_Clear();
      throw InputError("mu: a number or one value per contact (" + std::to_string(p.size()) + ") expected");
    }
    for (py::ssize_t i = 0; i < a.shape(0); ++i) mus.push_back(a.at(i));
  }
  std::vector<wrench::Contact> contacts(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    contacts[i].position = p[i];
    contacts[i].normal = n[i];
    contacts[i].mu = mus[i];
    contacts[i].model = model;
    contacts[i].torsional_mu = torsional_mu;
  }
  return contacts;
}

Eigen::Matrix4d matrix_of(const Eigen::Isometry3d& pose) { return pose.matrix(); }

Eigen::Isometry3d pose_from_matrix(const Eigen::Matrix4d& matrix, const std::string& what) {
  return planner::rigid_pose_from_matrix(matrix, what);
}

}  // namespace inertigrasp::python

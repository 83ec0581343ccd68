// Helpers shared by the pybind11 binding files of inertigrasp._core (one
// file per library module: geometry.cpp, wrench.cpp, closure.cpp,
// quality.cpp, planner.cpp; module.cpp ties them together).
//
// What lives here and why:
// - OptionsClass / RecordClass: option structs become Python classes whose
//   fields are attributes, constructible from keyword arguments (nested
//   option structs from dicts), with a `_fields` tuple, __repr__ and
//   to_dict(); result structs become read-only records with the same
//   _fields / to_dict(), so every struct looks alike from Python.
// - bind_enum: C++ enums as Python enums whose members are the library's own
//   to_string() names with '-' replaced by '_' ("max-radius" -> max_radius),
//   and that convert implicitly from those strings (either spelling), so an
//   option can be set with `rho_policy="bbox-median"`.
// - numpy conversion of N x 3 inputs (copied: the C++ types are
//   std::vector<Eigen::Vector3d>, which Python memory cannot become) and
//   read-only views of C++ arrays whose `base` keeps the owner alive.
#pragma once

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/triangle_mesh.hpp>
#include <inertigrasp/wrench/contact.hpp>
#include <inertigrasp/wrench/primitive_wrenches.hpp>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>

#include <algorithm>
#include <memory>
#include <cctype>
#include <string>
#include <utility>
#include <vector>

namespace inertigrasp::geometry {
class GraspObject;
}
namespace inertigrasp::planner {
struct GripperDescription;
}

namespace inertigrasp::python {

namespace py = pybind11;

void bind_geometry(py::module_& m);
void bind_wrench(py::module_& m);
void bind_closure(py::module_& m);
void bind_quality(py::module_& m);
void bind_planner(py::module_& m);
void bind_simulation(py::module_& m);

// Arguments shared by the planner and simulation bindings (planner.cpp).
/// A gripper given as a built-in name, a file path or a GripperDescription.
planner::GripperDescription gripper_from(const py::object& gripper);
/// A GraspObject argument, TypeError naming "object" otherwise.
std::shared_ptr<const geometry::GraspObject> object_from(const py::object& object);

/// Sets attributes of `target` from `values`; a dict value for an attribute
/// that is itself an options object (has `_fields`) is applied to it
/// recursively. Unknown names raise TypeError listing the accepted ones.
void apply_options(py::object target, const py::dict& values, const std::string& what);

/// {field: value} of an options object or record (recursively for nested
/// ones; enums become their string names).
py::dict to_dict(const py::handle& object);

/// "Name(field=value, ...)".
std::string options_repr(const py::handle& object);

/// Attaches `_fields`, a keyword constructor, __repr__, to_dict() and
/// copy() to a bound option struct.
template <class T>
class OptionsClass {
 public:
  OptionsClass(py::handle scope, const char* name, const char* doc) : cls_(scope, name, doc) {}
  template <class M>
  OptionsClass& field(const char* name, M T::*member, const char* doc) {
    cls_.def_readwrite(name, member, doc);
    fields_.emplace_back(name);
    return *this;
  }
  /// A field with custom accessors (e.g. a pose stored as an isometry).
  template <class Get, class Set>
  OptionsClass& property(const char* name, Get&& get, Set&& set, const char* doc) {
    cls_.def_property(name, std::forward<Get>(get), std::forward<Set>(set), doc);
    fields_.emplace_back(name);
    return *this;
  }
  py::class_<T>& done() {
    py::tuple names(fields_.size());
    for (std::size_t i = 0; i < fields_.size(); ++i) names[i] = py::str(fields_[i]);
    cls_.attr("_fields") = names;
    const std::string what = py::str(cls_.attr("__name__"));
    cls_.def(py::init([what](const py::kwargs& kwargs) {
               T value{};
               // A non-owning Python view of `value` lets apply_options use the
               // attribute setters (and their conversions) before the object
               // is handed over; it is dropped before `value` is moved.
               {
                 py::object view = py::cast(&value, py::return_value_policy::reference);
                 apply_options(view, kwargs, what);
               }
               return value;
             }),
             "Defaults, overridden by keyword arguments (the attribute names; a dict for a nested options object).");
    cls_.def("__repr__", [](const py::object& self) { return options_repr(self); });
    cls_.def("to_dict", [](const py::object& self) { return to_dict(self); }, "The fields as a dict (nested ones too).");
    cls_.def("copy", [](const T& self) { return T(self); }, "An independent copy.");
    // Pickled as {field: value} with values as they are (nested options,
    // enums and arrays pickle themselves), e.g. to ship options to workers.
    cls_.def(py::pickle(
                 [](const py::object& self) {
                   py::dict fields;
                   for (const auto& name : self.attr("_fields")) fields[name] = self.attr(name);
                   return fields;
                 },
                        [what](const py::dict& fields) {
                          T value{};
                          {
                            py::object view = py::cast(&value, py::return_value_policy::reference);
                            apply_options(view, fields, what);
                          }
                          return value;
                        }));
    return cls_;
  }
  py::class_<T>& cls() { return cls_; }

 private:
  py::class_<T> cls_;
  std::vector<std::string> fields_;
};

/// A read-only result struct: attributes, `_fields`, __repr__, to_dict().
template <class T, class Holder = std::unique_ptr<T>>
class RecordClass {
 public:
  RecordClass(py::handle scope, const char* name, const char* doc) : cls_(scope, name, doc) {}
  template <class M>
  RecordClass& field(const char* name, const M T::*member, const char* doc) {
    cls_.def_readonly(name, member, doc);
    fields_.emplace_back(name);
    return *this;
  }
  template <class Get>
  RecordClass& property(const char* name, Get&& get, const char* doc) {
    cls_.def_property_readonly(name, std::forward<Get>(get), doc);
    fields_.emplace_back(name);
    return *this;
  }
  py::class_<T, Holder>& done() {
    py::tuple names(fields_.size());
    for (std::size_t i = 0; i < fields_.size(); ++i) names[i] = py::str(fields_[i]);
    cls_.attr("_fields") = names;
    cls_.def("__repr__", [](const py::object& self) { return options_repr(self); });
    cls_.def("to_dict", [](const py::object& self) { return to_dict(self); }, "The fields as a dict (nested ones too).");
    return cls_;
  }
  py::class_<T, Holder>& cls() { return cls_; }

 private:
  py::class_<T, Holder> cls_;
  std::vector<std::string> fields_;
};

/// `value` as a T, or TypeError "<what>: <Type> expected, got <its type>"
/// (pybind11's own cast error would surface as RuntimeError).
template <class T>
void check_argument_type(const py::handle& value, const char* what) {
  if (!py::isinstance<T>(value))
    throw py::type_error(std::string(what) + ": " + py::str(py::type::of<T>().attr("__name__")).cast<std::string>() +
                         " expected, got " + py::str(py::type::of(value).attr("__name__")).cast<std::string>());
}
template <class T>
T cast_argument(const py::handle& value, const char* what) {
  check_argument_type<T>(value, what);
  return value.cast<T>();
}

/// `options` (an instance of T, or None for the defaults), copied, with
/// keyword arguments applied on top as apply_options does.
template <class T>
T options_from(const py::object& options, const py::dict& kwargs, const char* what) {
  T value = options.is_none() ? T{} : cast_argument<T>(options, "options");
  if (!kwargs.empty()) {
    py::object view = py::cast(&value, py::return_value_policy::reference);
    apply_options(view, kwargs, what);
  }
  return value;
}

/// "max-radius" / "max_radius" / "MAX-RADIUS" -> "max_radius".
inline std::string python_name(std::string text) {
  std::replace(text.begin(), text.end(), '-', '_');
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}

/// A Python enum named after the library's strings (see the header comment),
/// implicitly convertible from them; an unknown string raises InputError
/// listing the accepted ones.
template <class E>
py::enum_<E> bind_enum(py::handle scope, const char* name, const char* doc,
                       const std::vector<std::pair<std::string, E>>& values) {
  py::enum_<E> e(scope, name, doc);
  for (const auto& [text, value] : values) e.value(python_name(text).c_str(), value);
  e.def(py::init([values, name = std::string(name)](const std::string& text) {
          const std::string wanted = python_name(text);
          std::string accepted;
          for (const auto& [t, v] : values) {
            if (python_name(t) == wanted) return v;
            accepted += (accepted.empty() ? "" : ", ") + t;
          }
          throw InputError(name + " '" + text + "' (accepted: " + accepted + ")");
        }),
        "From the library's name, e.g. the CLI's spelling.");
  // Replaces pybind11's "Name.member" (a def() would only add an overload).
  e.attr("__str__") = py::cpp_function(
      [values](E value) {
        for (const auto& [t, v] : values)
          if (v == value) return t;
        return std::string("unknown");
      },
      py::is_method(e));
  py::implicitly_convertible<py::str, E>();
  return e;
}

using Points = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// N x 3 float input (any array-like) as 3D points; InputError naming `what`
/// for another shape. Copies (the library takes std::vector<Vector3d>).
std::vector<Eigen::Vector3d> points_from_array(const py::handle& array, const char* what);

/// N x 3 integer input as triangles (InputError for negative indices or
/// another shape; out-of-range indices are left to the library's checks).
std::vector<geometry::Triangle> triangles_from_array(const py::handle& array, const char* what);

/// A TriangleMesh from vertex and triangle arrays (copied).
geometry::TriangleMesh mesh_from_arrays(const py::handle& vertices, const py::handle& triangles);

/// Contacts from N x 3 positions, N x 3 inward normals, mu (a number or N
/// values), the contact model and the soft-finger torsional coefficient.
std::vector<wrench::Contact> contacts_from_arrays(const py::handle& positions, const py::handle& normals,
                                                  const py::handle& mu, wrench::ContactModel model,
                                                  double torsional_mu);

/// A read-only numpy view of `rows` x `columns` values of type T starting at
/// `data`, rows `row_stride` bytes apart; `owner` becomes the array's base
/// and so stays alive as long as the view does. No copy.
template <class T>
py::array readonly_view(const T* data, std::size_t rows, std::size_t columns, std::size_t row_stride,
                        py::handle owner) {
  py::array view(py::dtype::of<T>(), {rows, columns}, {row_stride, sizeof(T)}, data, owner);
  py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return view;
}

/// Same for a one-dimensional strided view.
template <class T>
py::array readonly_view_1d(const T* data, std::size_t count, std::size_t stride, py::handle owner) {
  py::array view(py::dtype::of<T>(), {count}, {stride}, data, owner);
  py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return view;
}

/// The wrench conventions of closure tests and metrics called from Python:
/// cone (edges, approximation), rho (None: 1, or the max-radius policy when
/// an object is given; a number: that length; a policy name such as
/// 'bbox-median': computed from the object, which is then required) and the
/// torque reference point (None: the object's centre of mass, else the
/// origin). `object` is None or a GraspObject.
wrench::WrenchConventions conventions_from(const py::object& object, int edges, const py::object& approximation,
                                           const py::object& rho, const py::object& reference_point);

/// A 4x4 numpy array (copied) of an isometry, and back (InputError unless
/// 4x4 and rigid, naming `what`).
Eigen::Matrix4d matrix_of(const Eigen::Isometry3d& pose);
Eigen::Isometry3d pose_from_matrix(const Eigen::Matrix4d& matrix, const std::string& what);

}  // namespace inertigrasp::python

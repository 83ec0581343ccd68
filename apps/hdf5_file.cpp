// HDF5 C API (Debian's libhdf5-dev, 1.10) behind Hdf5Writer. Reproducibility
// needs two things: no object time stamps (set on the file, group and
// dataset creation property lists, the root group included through the file
// creation list) and no variable-length data (fixed-length strings).
#include "hdf5_file.hpp"

#include <hdf5.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <utility>

namespace inertigrasp::apps {
namespace {

/// Owns one hid_t and closes it with the matching H5*close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }
  [[nodiscard]] hid_t get() const { return id_; }
  [[nodiscard]] bool valid() const { return id_ >= 0; }
  herr_t reset() {
    herr_t status = 0;
    if (id_ >= 0 && closer_ != nullptr) status = closer_(id_);
    id_ = H5I_INVALID_HID;
    return status;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

/// HDF5 prints a stack of errors on stderr by default; the writer reports
/// its own one-line errors instead. Done once per process.
void silence_hdf5_errors() {
  static std::once_flag once;
  std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

Handle string_type(std::size_t length) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  // NULLPAD: exactly the characters, no terminator; an empty string still
  // needs a size of one byte.
  if (!type.valid() || H5Tset_size(type.get(), length == 0 ? 1 : length) < 0 ||
      H5Tset_strpad(type.get(), H5T_STR_NULLPAD) < 0 || H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0)
    throw std::runtime_error("HDF5: cannot make a string type");
  return type;
}

}  // namespace

struct Hdf5Writer::Impl {
  std::string file;
  Handle handle;
  Handle group_create;    // gcpl without time tracking
  Handle dataset_create;  // dcpl without time tracking

  [[noreturn]] void fail(const std::string& what, const std::string& path) const {
    throw std::runtime_error("HDF5: cannot " + what + " " + path + " in " + file);
  }

  void check(herr_t status, const std::string& what, const std::string& path) const {
    if (status < 0) fail(what, path);
  }

  [[nodiscard]] bool exists(const std::string& path) const {
    // H5Lexists on "/" is an error; the root always exists.
    if (path == "/" || path.empty()) return true;
    return H5Lexists(handle.get(), path.c_str(), H5P_DEFAULT) > 0;
  }

  void make_parents(const std::string& path) {
    for (std::size_t slash = path.find('/', 1); slash != std::string::npos; slash = path.find('/', slash + 1))
      make_group(path.substr(0, slash));
  }

  void make_group(const std::string& path) {
    if (exists(path)) return;
    Handle g(H5Gcreate2(handle.get(), path.c_str(), H5P_DEFAULT, group_create.get(), H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail("create the group", path);
  }

  void write_dataset(const std::string& path, const std::vector<std::uint64_t>& dims, hid_t file_type,
                     hid_t memory_type, const void* data, std::size_t count) {
    std::uint64_t expected = 1;
    for (const auto d : dims) expected *= d;
    if (expected != count) fail("write (shape does not match the data)", path);
    make_parents(path);
    std::vector<hsize_t> shape(dims.begin(), dims.end());
    Handle space(dims.empty() ? H5Screate(H5S_SCALAR)
                              : H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr),
                 H5Sclose);
    if (!space.valid()) fail("make the data space of", path);
    Handle set(H5Dcreate2(handle.get(), path.c_str(), file_type, space.get(), H5P_DEFAULT, dataset_create.get(),
                          H5P_DEFAULT),
               H5Dclose);
    if (!set.valid()) fail("create the dataset", path);
    if (count > 0) check(H5Dwrite(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write", path);
    check(set.reset(), "close", path);
  }
};

Hdf5Writer::Hdf5Writer(const std::filesystem::path& file) : impl_(std::make_unique<Impl>()) {
  silence_hdf5_errors();
  impl_->file = file.string();
  Handle file_create(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  impl_->group_create = Handle(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  impl_->dataset_create = Handle(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (!file_create.valid() || !impl_->group_create.valid() || !impl_->dataset_create.valid() ||
      H5Pset_obj_track_times(file_create.get(), 0) < 0 || H5Pset_obj_track_times(impl_->group_create.get(), 0) < 0 ||
      H5Pset_obj_track_times(impl_->dataset_create.get(), 0) < 0)
    impl_->fail("set up the property lists for", "/");
  impl_->handle = Handle(H5Fcreate(impl_->file.c_str(), H5F_ACC_TRUNC, file_create.get(), H5P_DEFAULT), H5Fclose);
  if (!impl_->handle.valid()) throw std::runtime_error("HDF5: cannot create " + impl_->file);
}

Hdf5Writer::~Hdf5Writer() = default;

void Hdf5Writer::group(const std::string& path) {
  impl_->make_parents(path);
  impl_->make_group(path);
}

void Hdf5Writer::dataset(const std::string& path, const std::vector<std::uint64_t>& dims,
                         const std::vector<double>& data) {
  impl_->write_dataset(path, dims, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data.data(), data.size());
}

void Hdf5Writer::dataset(const std::string& path, const std::vector<std::uint64_t>& dims,
                         const std::vector<std::uint64_t>& data) {
  impl_->write_dataset(path, dims, H5T_STD_U64LE, H5T_NATIVE_UINT64, data.data(), data.size());
}

void Hdf5Writer::dataset(const std::string& path, const std::string& text) {
  const Handle type = string_type(text.size());
  const char empty = '\0';
  impl_->write_dataset(path, {}, type.get(), type.get(), text.empty() ? &empty : text.data(), 1);
}

void Hdf5Writer::dataset(const std::string& path, double value) {
  impl_->write_dataset(path, {}, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, 1);
}

void Hdf5Writer::attribute(const std::string& object_path, const std::string& name, const Hdf5Scalar& value) {
  const std::string where = object_path + "@" + name;
  Handle object(H5Oopen(impl_->handle.get(), object_path.c_str(), H5P_DEFAULT), H5Oclose);
  if (!object.valid()) impl_->fail("open", object_path);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle type;
  hid_t file_type = H5I_INVALID_HID, memory_type = H5I_INVALID_HID;
  const void* data = nullptr;
  const char empty = '\0';
  if (const auto* text = std::get_if<std::string>(&value)) {
    type = string_type(text->size());
    file_type = memory_type = type.get();
    data = text->empty() ? &empty : text->data();
  } else if (const auto* real = std::get_if<double>(&value)) {
    file_type = H5T_IEEE_F64LE;
    memory_type = H5T_NATIVE_DOUBLE;
    data = real;
  } else {
    file_type = H5T_STD_I64LE;
    memory_type = H5T_NATIVE_INT64;
    data = &std::get<std::int64_t>(value);
  }
  Handle attr(H5Acreate2(object.get(), name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) impl_->fail("create the attribute", where);
  impl_->check(H5Awrite(attr.get(), memory_type, data), "write the attribute", where);
  impl_->check(attr.reset(), "close the attribute", where);
}

void Hdf5Writer::close() {
  if (!impl_->handle.valid()) return;
  impl_->check(H5Fflush(impl_->handle.get(), H5F_SCOPE_LOCAL), "flush", "/");
  impl_->check(impl_->handle.reset(), "close", "/");
}

Hdf5GraspFileSummary read_grasp_file_summary(const std::filesystem::path& path) {
  silence_hdf5_errors();
  const std::string file = path.string();
  auto fail = [&](const std::string& what) -> std::runtime_error {
    return std::runtime_error("HDF5: " + file + " is not a grasp file (" + what + ")");
  };
  Handle handle(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!handle.valid()) throw fail("cannot open it");

  Hdf5GraspFileSummary summary;
  {
    Handle facets(H5Dopen2(handle.get(), "/object/facets", H5P_DEFAULT), H5Dclose);
    if (!facets.valid() ||
        H5Dread(facets.get(), H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, &summary.facets) < 0)
      throw fail("no /object/facets");
  }
  {
    Handle transforms(H5Dopen2(handle.get(), "/grasps/transforms", H5P_DEFAULT), H5Dclose);
    Handle space(transforms.valid() ? H5Dget_space(transforms.get()) : H5I_INVALID_HID, H5Sclose);
    hsize_t dims[3] = {0, 0, 0};
    if (!space.valid() || H5Sget_simple_extent_ndims(space.get()) != 3 ||
        H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0)
      throw fail("no N x 4 x 4 /grasps/transforms");
    summary.grasps = dims[0];
  }
  summary.best_quality = std::numeric_limits<double>::quiet_NaN();
  if (summary.grasps > 0) {
    Handle grasps(H5Oopen(handle.get(), "/grasps", H5P_DEFAULT), H5Oclose);
    Handle attr(grasps.valid() ? H5Aopen(grasps.get(), "ranking_metric", H5P_DEFAULT) : H5I_INVALID_HID, H5Aclose);
    Handle type(attr.valid() ? H5Aget_type(attr.get()) : H5I_INVALID_HID, H5Tclose);
    if (!type.valid() || H5Tget_class(type.get()) != H5T_STRING) throw fail("no /grasps ranking_metric");
    std::string metric(H5Tget_size(type.get()), '\0');
    if (H5Aread(attr.get(), type.get(), metric.data()) < 0) throw fail("unreadable ranking_metric");
    metric.erase(metric.find_last_not_of('\0') + 1);
    const std::string quality_path = "/grasps/qualities/" + metric;
    Handle quality(H5Dopen2(handle.get(), quality_path.c_str(), H5P_DEFAULT), H5Dclose);
    Handle space(quality.valid() ? H5Dget_space(quality.get()) : H5I_INVALID_HID, H5Sclose);
    std::vector<double> values(summary.grasps);
    if (!space.valid() || H5Sget_simple_extent_npoints(space.get()) != static_cast<hssize_t>(summary.grasps) ||
        H5Dread(quality.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
      throw fail("no " + quality_path);
    summary.best_quality = values.front();
  }
  return summary;
}

}  // namespace inertigrasp::apps

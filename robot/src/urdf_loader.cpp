// urdfdom's parse tree to the module's RawRobot: every number checked, mesh
// files resolved and read, urdfdom's logged errors turned into the message.
#include "model_builder.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/robot/urdf_loader.hpp>

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <mutex>
#include <sstream>

namespace inertigrasp::robot {

namespace {

// Collects urdfdom's error lines while it parses. console_bridge has one
// handler for the whole process, hence the lock and the restore.
class CapturedLog final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

class HandlerSwap {
 public:
  explicit HandlerSwap(console_bridge::OutputHandler* handler)
      : previous_(console_bridge::getOutputHandler()), level_(console_bridge::getLogLevel()) {
    console_bridge::useOutputHandler(handler);
    if (level_ > console_bridge::CONSOLE_BRIDGE_LOG_ERROR) console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  }
  ~HandlerSwap() {
    console_bridge::setLogLevel(level_);
    console_bridge::useOutputHandler(previous_);
  }
  HandlerSwap(const HandlerSwap&) = delete;
  HandlerSwap& operator=(const HandlerSwap&) = delete;

 private:
  console_bridge::OutputHandler* previous_;
  console_bridge::LogLevel level_;
};

std::mutex& parse_mutex() {
  static std::mutex mutex;
  return mutex;
}

// urdfdom's messages, shortened to their first sentence (some go on with
// advice over several sentences), without repeats, at most three.
std::string join_errors(const std::vector<std::string>& errors) {
  std::vector<std::string> kept;
  for (std::string text : errors) {
    if (const auto cut = text.find(".  "); cut != std::string::npos) text.resize(cut);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '.')) text.pop_back();
    for (char& c : text)
      if (c == '\n') c = ' ';
    if (!text.empty() && std::find(kept.begin(), kept.end(), text) == kept.end()) kept.push_back(text);
  }
  std::string joined;
  for (std::size_t i = 0; i < kept.size() && i < 3; ++i) joined += (i ? "; " : "") + kept[i];
  return joined;
}

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& text, const std::string& source) {
  std::vector<std::string> errors;
  urdf::ModelInterfaceSharedPtr model;
  {
    const std::lock_guard lock(parse_mutex());
    CapturedLog log;
    const HandlerSwap swap(&log);
    try {
      model = urdf::parseURDF(text);
    } catch (const std::exception& e) {
      log.errors.emplace_back(e.what());
      model.reset();
    }
    errors = std::move(log.errors);
  }
  // Some malformed elements are logged and skipped (a bad axis becomes
  // zero): any logged error refuses the file.
  if (!model || !errors.empty()) {
    const std::string detail = join_errors(errors);
    throw InputError(source + ": not a valid URDF" + (detail.empty() ? std::string() : ": " + detail));
  }
  return model;
}

struct Reader {
  const std::string& source;
  const std::filesystem::path& mesh_directory;

  [[noreturn]] void refuse(const std::string& problem) const { throw InputError(source + ": " + problem); }

  void require_finite(double value, const std::string& what) const {
    if (!std::isfinite(value)) refuse(what + " is not finite");
  }

  Eigen::Vector3d vector(const urdf::Vector3& v, const std::string& what) const {
    const Eigen::Vector3d result(v.x, v.y, v.z);
    if (!result.allFinite()) refuse(what + " is not finite");
    return result;
  }

  Eigen::Isometry3d pose(const urdf::Pose& pose, const std::string& what) const {
    Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
    result.translation() = vector(pose.position, what + " position");
    const Eigen::Quaterniond rotation(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
    if (!rotation.coeffs().allFinite() || rotation.norm() < 0.5) refuse(what + " rotation is not finite");
    result.linear() = rotation.normalized().toRotationMatrix();
    return result;
  }

  void require_positive(double value, const std::string& what) const {
    if (!std::isfinite(value) || !(value > 0.0)) {
      std::ostringstream message;
      message << what << " must be finite and > 0, got " << value;
      refuse(message.str());
    }
  }

  std::filesystem::path resolve_mesh(const std::string& filename, const std::string& what) const {
    const std::string package = "package://";
    const std::string file = "file://";
    if (filename.rfind(package, 0) == 0)
      refuse(what + " '" + filename +
             "': package:// URIs are not resolved (they need a ROS package path); give a path relative to the URDF file");
    std::filesystem::path path;
    if (filename.rfind(file, 0) == 0) {
      path = filename.substr(file.size());
    } else if (filename.find("://") != std::string::npos) {
      refuse(what + " '" + filename + "': only plain paths and file:// URIs are read");
    } else {
      path = filename;
    }
    if (path.empty()) refuse(what + ": empty file name");
    if (path.is_relative()) {
      if (mesh_directory.empty())
        refuse(what + " '" + filename + "': a relative mesh path needs the URDF's folder (RobotLoadOptions::mesh_directory)");
      path = mesh_directory / path;
    }
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) refuse(what + " file '" + path.string() + "' not found");
    return path;
  }

  CollisionShape shape(const urdf::Collision& collision, const std::string& what) const {
    if (!collision.geometry) refuse(what + " has no geometry");
    CollisionShape shape;
    shape.X_LS = pose(collision.origin, what + " origin");
    const urdf::Geometry& geometry = *collision.geometry;
    switch (geometry.type) {
      case urdf::Geometry::SPHERE:
        shape.kind = CollisionShape::Kind::Sphere;
        shape.radius = static_cast<const urdf::Sphere&>(geometry).radius;
        require_positive(shape.radius, what + " sphere radius");
        break;
      case urdf::Geometry::BOX:
        shape.kind = CollisionShape::Kind::Box;
        shape.size = vector(static_cast<const urdf::Box&>(geometry).dim, what + " box size");
        for (int k = 0; k < 3; ++k) require_positive(shape.size[k], what + " box size");
        break;
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
        shape.kind = CollisionShape::Kind::Cylinder;
        shape.radius = cylinder.radius;
        shape.length = cylinder.length;
        require_positive(shape.radius, what + " cylinder radius");
        require_positive(shape.length, what + " cylinder length");
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
        shape.kind = CollisionShape::Kind::Mesh;
        const Eigen::Vector3d scale = vector(mesh.scale, what + " mesh scale");
        for (int k = 0; k < 3; ++k) require_positive(scale[k], what + " mesh scale");
        const std::filesystem::path path = resolve_mesh(mesh.filename, what + " mesh");
        shape.mesh_file = path.string();
        geometry::TriangleMesh triangles;
        try {
          triangles = geometry::import_mesh(path);
        } catch (const InputError& e) {
          refuse(what + " mesh: " + e.what());
        }
        for (auto& v : triangles.vertices) v = v.cwiseProduct(scale);
        shape.mesh = std::make_shared<const geometry::TriangleMesh>(std::move(triangles));
        break;
      }
    }
    return shape;
  }

  detail::RawLink link(const urdf::Link& link) const {
    detail::RawLink raw;
    raw.name = link.name;
    for (std::size_t i = 0; i < link.collision_array.size(); ++i)
      if (link.collision_array[i])
        raw.shapes.push_back(shape(*link.collision_array[i], "link '" + link.name + "' collision " + std::to_string(i)));
    return raw;
  }

  detail::RawJoint joint(const urdf::Joint& joint) const {
    detail::RawJoint raw;
    raw.name = joint.name;
    const std::string what = "joint '" + joint.name + "'";
    switch (joint.type) {
      case urdf::Joint::REVOLUTE: raw.type = JointType::Revolute; break;
      case urdf::Joint::CONTINUOUS: raw.type = JointType::Continuous; break;
      case urdf::Joint::PRISMATIC: raw.type = JointType::Prismatic; break;
      case urdf::Joint::FIXED: raw.type = JointType::Fixed; break;
      case urdf::Joint::PLANAR: refuse(what + ": planar joints are not supported (revolute, continuous, prismatic, fixed)");
      case urdf::Joint::FLOATING: refuse(what + ": floating joints are not supported (revolute, continuous, prismatic, fixed)");
      default: refuse(what + ": unknown joint type (revolute, continuous, prismatic, fixed)");
    }
    if (joint.mimic) refuse(what + ": mimic joints are not supported");
    raw.parent = joint.parent_link_name;
    raw.child = joint.child_link_name;
    raw.X_PJ = pose(joint.parent_to_joint_origin_transform, what + " origin");
    if (raw.type != JointType::Fixed) {
      const Eigen::Vector3d axis = vector(joint.axis, what + " axis");
      if (axis.norm() < 1e-9) refuse(what + ": the axis is zero");
      raw.axis = axis.normalized();
    }
    if (raw.type == JointType::Revolute || raw.type == JointType::Prismatic) {
      if (!joint.limits) refuse(what + ": a " + to_string(raw.type) + " joint needs <limit lower upper>");
      raw.lower = joint.limits->lower;
      raw.upper = joint.limits->upper;
      require_finite(raw.lower, what + " lower limit");
      require_finite(raw.upper, what + " upper limit");
      if (raw.lower > raw.upper) {
        std::ostringstream message;
        message << what << ": lower limit " << raw.lower << " > upper limit " << raw.upper;
        refuse(message.str());
      }
    }
    raw.max_velocity = joint.limits ? joint.limits->velocity : 0.0;
    return raw;
  }
};

RobotModel read_robot(const std::string& text, const std::string& source, const std::filesystem::path& mesh_directory,
                      const RobotLoadOptions& options) {
  const urdf::ModelInterfaceSharedPtr model = parse_with_urdfdom(text, source);
  const Reader reader{source, mesh_directory};
  detail::RawRobot raw;
  raw.name = model->getName();
  raw.source = source;
  for (const auto& [name, link] : model->links_)
    if (link) raw.links.push_back(reader.link(*link));
  for (const auto& [name, joint] : model->joints_)
    if (joint) raw.joints.push_back(reader.joint(*joint));
  return detail::build_robot_model(std::move(raw), options);
}

}  // namespace

RobotModel load_robot(const std::filesystem::path& file, const RobotLoadOptions& options) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) throw InputError(file.string() + ": no such URDF file");
  std::ifstream stream(file, std::ios::binary);
  if (!stream) throw InputError(file.string() + ": cannot open the URDF file");
  std::ostringstream text;
  text << stream.rdbuf();
  if (stream.bad()) throw InputError(file.string() + ": cannot read the URDF file");
  const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  return read_robot(text.str(), file.string(), folder, options);
}

RobotModel parse_robot_urdf(const std::string& urdf, const std::string& source, const RobotLoadOptions& options) {
  return read_robot(urdf, source, options.mesh_directory, options);
}

}  // namespace inertigrasp::robot

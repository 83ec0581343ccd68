// MuJoCo plumbing (mujoco_support.hpp).
#include "mujoco_support.hpp"

#include <cstring>
#include <mutex>
#include <vector>

namespace inertigrasp::simulation::detail {
namespace {

// MuJoCo's engine is C; on x86-64 Linux its frames carry unwind tables, so
// an exception thrown from the handler unwinds through them (MuJoCo's own
// Python bindings do the same). No MuJoCo call may be left half done: the
// simulator discards the mjData of a trial that threw.
void throw_error(const char* message) { throw MujocoError(message ? message : "MuJoCo error"); }

void drop_warning(const char*) {}

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_error;
    mju_user_warning = drop_warning;
  });
}

ModelPtr compile_mjcf(const std::string& xml, std::string& error) {
  install_mujoco_handlers();
  // mjVFS holds 2000 fixed-size names (about 2 MB): never on the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "inertigrasp_scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    error = "MuJoCo's virtual file system refused the model text";
    return nullptr;
  }
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  std::vector<char> message(1000, '\0');
  ModelPtr model;
  try {
    model.reset(mj_loadXML(name, vfs.get(), message.data(), static_cast<int>(message.size())));
  } catch (const MujocoError& e) {
    error = e.what();
  }
  mj_deleteVFS(vfs.get());
  if (!model && error.empty()) error = message.data()[0] ? message.data() : "MuJoCo could not compile the model";
  return model;
}

}  // namespace inertigrasp::simulation::detail

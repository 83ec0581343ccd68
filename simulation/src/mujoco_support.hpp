// MuJoCo plumbing shared by the simulator's sources (private): owning
// pointers, the process-wide error handler, and compiling MJCF text through
// MuJoCo's virtual file system.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace inertigrasp::simulation::detail {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Thrown by the installed mju_user_error handler: MuJoCo's engine reports
/// a fatal error (which by default prints, waits for Enter and exits).
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Installs (once per process) an error handler that throws MujocoError
/// and a warning handler that drops the message (MuJoCo counts warnings in
/// mjData::warning, which the simulator reads; without a handler it writes
/// MUJOCO_LOG.TXT into the working directory).
void install_mujoco_handlers();

/// Compiled model, or null with the compiler's message in `error`.
[[nodiscard]] ModelPtr compile_mjcf(const std::string& xml, std::string& error);

}  // namespace inertigrasp::simulation::detail

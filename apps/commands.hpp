// The subcommands of the `inertigrasp` tool. Each registers its options on the
// CLI11 app and returns the callback that runs it; main() turns exceptions
// into a one-line message on stderr and a non-zero exit code.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace inertigrasp::apps {

using CommandRun = std::function<int()>;

/// `inertigrasp inspect MESH`: repair report and mass properties.
CommandRun add_inspect_command(CLI::App& app);

/// `inertigrasp evaluate CONTACTS.json`: quality metrics and force-closure tests.
CommandRun add_evaluate_command(CLI::App& app);

/// `inertigrasp plan MESH`: the planning pipeline.
CommandRun add_plan_command(CLI::App& app);

/// `inertigrasp batch MANIFEST --out DIR`: one HDF5 grasp file per object of a manifest.
CommandRun add_batch_command(CLI::App& app);

/// `inertigrasp view RESULT.json --html OUT`: the plan as a browser page.
CommandRun add_view_command(CLI::App& app);

/// `inertigrasp simulate PLAN.json`: the plan's grasps executed in MuJoCo.
CommandRun add_simulate_command(CLI::App& app);

}  // namespace inertigrasp::apps

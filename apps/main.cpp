// inertigrasp — command-line front end of the library. Subcommands live one
// per file (see commands.hpp).
#include "commands.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <exception>
#include <iostream>
#include <map>
#include <string>

int main(int argc, char** argv) {
  CLI::App app{"inertigrasp: grasp planning from inertial properties"};
  app.require_subcommand(1);
  std::map<const CLI::App*, inertigrasp::apps::CommandRun> runs;
  auto add = [&](auto register_command) {
    const std::size_t before = app.get_subcommands({}).size();
    auto run = register_command(app);
    runs[app.get_subcommands({}).at(before)] = std::move(run);
  };
  add(inertigrasp::apps::add_inspect_command);
  add(inertigrasp::apps::add_evaluate_command);
  add(inertigrasp::apps::add_plan_command);
  add(inertigrasp::apps::add_batch_command);
  add(inertigrasp::apps::add_view_command);
  add(inertigrasp::apps::add_simulate_command);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A bad option is bad input like any other: one line, exit code 2. CLI11
    // names the option ("--mu: ...") and the validators say what is accepted.
    std::cerr << "inertigrasp: " << e.what() << " (see --help)\n";
    return 2;
  }
  try {
    for (const auto& [command, run] : runs)
      if (command->parsed()) return run();
  } catch (const inertigrasp::InputError& e) {
    std::cerr << "inertigrasp: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "inertigrasp: internal error: " << e.what() << '\n';
    return 3;
  }
  return 1;
}

// closure_stress: the closure stress set into the results database
// (docs/experiments.md, "Closure stress set"). Every grasp of every family
// (stress_families.hpp) goes through each applicable force-closure test;
// lp-exact, exact rational arithmetic, decides every grasp and is the
// referee. hull-qhull and hull-exact (milliseconds and a third of a second
// per grasp) decide every k-th grasp of a family. Writes the experiment
// "closure_stress" and its stress_decisions rows; a size already finished
// in the database is skipped.
//
//   closure_stress --db FILE [--size tiny|paper|full] [--seed S]
#include "stress_families.hpp"

#include "database.hpp"
#include "system_info.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>
#include <map>

namespace {

using namespace inertigrasp;
using nlohmann::json;

struct Size {
  long random, boundary, rank_deficient, soft_pairs;  // grasps per family
  long qhull_every, exact_hull_every;
};

Size size_named(const std::string& name) {
  if (name == "tiny") return {300, 60, 30, 60, 10, 100};
  if (name == "paper") return {100000, 10000, 2000, 10000, 10, 500};
  return {200000, 40000, 5000, 40000, 5, 200};  // full
}

long grasps_of(const Size& size, const std::string& family) {
  if (family == "random") return size.random;
  if (family == "friction-boundary") return size.boundary;
  if (family == "soft-pair-boundary") return size.soft_pairs;
  return size.rank_deficient;
}

void decide_family(const std::string& family, long count, const Size& size, std::uint64_t seed, int edges,
                   std::vector<bench::StressDecisionRow>& rows) {
  static const std::vector<std::string> tests{"li-geometric", "lp-margin", "hull-qhull", "lp-exact", "hull-exact",
                                              "nguyen-antipodal"};
  bench::StressFamily source(family, seed, edges);
  for (long g = 0; g < count; ++g) {
    const bench::StressGrasp grasp = source.next();
    for (const std::string& id : tests) {
      if (id == "hull-qhull" && g % size.qhull_every != 0) continue;
      if (id == "hull-exact" && g % size.exact_hull_every != 0) continue;
      const closure::ForceClosureTest& test = *closure::find_force_closure_test(id);
      if (test.why_not_applicable(grasp.contacts)) continue;
      const closure::ClosureResult r = test.test(grasp.contacts, grasp.options);
      bench::StressDecisionRow row;
      row.family = family;
      row.grasp = g;
      row.contacts = static_cast<int>(grasp.contacts.size());
      row.test = id;
      if (r.status == closure::ClosureStatus::Decided) row.decision = r.force_closure;
      row.known = grasp.known_force_closure;
      row.margin = r.margin;
      row.seconds = r.seconds;
      rows.push_back(std::move(row));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Decides the closure stress set with every force-closure test into the results database"};
  std::string db_file, size_name = "paper";
  std::uint64_t seed = 20261225;
  const int edges = 8;
  app.add_option("--db", db_file, "results database (created when missing)")->required();
  app.add_option("--size", size_name, "tiny (tests), paper, full")->check(CLI::IsMember({"tiny", "paper", "full"}));
  app.add_option("--seed", seed, "seed of every family's sequence");
  CLI11_PARSE(app, argc, argv);
  try {
    bench::Database database(db_file);
    if (database.experiment_finished("closure_stress", size_name)) {
      std::cerr << "closure_stress (" << size_name << "): already in " << db_file << "\n";
      return 0;
    }
    const Size size = size_named(size_name);
    json config = {{"experiment", "closure_stress"}, {"seed", seed}, {"cone_edges", edges},
                   {"referee", "lp-exact"}, {"qhull_every", size.qhull_every},
                   {"exact_hull_every", size.exact_hull_every}, {"families", json::object()}};
    for (const std::string& family : bench::stress_families()) config["families"][family] = grasps_of(size, family);
    const std::int64_t id =
        database.begin_experiment("closure_stress", size_name, config.dump(), bench::system_info());
    std::vector<bench::StressDecisionRow> rows;
    for (const std::string& family : bench::stress_families()) {
      const auto start = std::chrono::steady_clock::now();
      decide_family(family, grasps_of(size, family), size, seed, edges, rows);
      std::cerr << "closure_stress (" << size_name << "): " << family << ", " << grasps_of(size, family)
                << " grasps, " << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
                << " s\n";
    }
    database.replace_stress_decisions(id, rows);
    database.finish_experiment(id);
    std::cerr << "closure_stress (" << size_name << "): " << rows.size() << " decisions -> " << db_file << "\n";
  } catch (const std::exception& e) {
    std::cerr << "closure_stress: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

// JSON forms of the library's results, shared by the subcommands. Matrices
// are nested lists, row-major; vectors are lists.
#pragma once

#include <inertigrasp/geometry/grasp_object.hpp>

#include <nlohmann/json.hpp>

namespace inertigrasp::apps {

[[nodiscard]] nlohmann::json to_json(const Eigen::Vector3d& v);
[[nodiscard]] nlohmann::json to_json(const Eigen::Matrix3d& m);
[[nodiscard]] nlohmann::json to_json(const geometry::RepairReport& report);
[[nodiscard]] nlohmann::json to_json(const geometry::ImportReport& report);
[[nodiscard]] nlohmann::json to_json(const geometry::MassProperties& mass);
[[nodiscard]] nlohmann::json to_json(const geometry::PreprocessingTimes& times);

}  // namespace inertigrasp::apps

// The plan's HTML page (plan_html.hpp): the page template and viewer script
// embedded at build time, filled with the scene JSON.
#include "plan_html.hpp"

#include "viewer_assets.hpp"

#include <inertigrasp/geometry/error.hpp>

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string_view>
#include <utility>

namespace inertigrasp::apps {
namespace {

static_assert(std::endian::native == std::endian::little, "the viewer reads little-endian buffers");

std::string base64(const std::string& bytes) {
  static constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const auto b = [&](std::size_t k) { return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[k])); };
    const std::uint32_t v = b(i) << 16 | b(i + 1) << 8 | b(i + 2);
    for (int s = 18; s >= 0; s -= 6) out.push_back(alphabet[(v >> s) & 63u]);
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (rest == 2) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    out.push_back(alphabet[(v >> 18) & 63u]);
    out.push_back(alphabet[(v >> 12) & 63u]);
    out.push_back(rest == 2 ? alphabet[(v >> 6) & 63u] : '=');
    out.push_back('=');
  }
  return out;
}

template <class T>
void append_raw(std::string& bytes, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes.append(raw, sizeof(T));
}

/// {"positions": base64 float32 xyz, "indices": base64 uint32}.
nlohmann::json mesh_json(const geometry::TriangleMesh& mesh, const std::string& what) {
  std::string positions, indices;
  positions.reserve(mesh.vertices.size() * 12);
  for (const Eigen::Vector3d& v : mesh.vertices) {
    if (!v.allFinite()) throw InputError(what + ": a vertex is not finite; the viewer cannot draw it");
    for (int k = 0; k < 3; ++k) append_raw(positions, static_cast<float>(v[k]));
  }
  indices.reserve(mesh.triangles.size() * 12);
  for (const auto& t : mesh.triangles)
    for (const geometry::Index i : t) {
      if (i >= mesh.vertices.size())
        throw InputError(what + ": triangle index " + std::to_string(i) + " is out of range");
      append_raw(indices, static_cast<std::uint32_t>(i));
    }
  return {{"positions", base64(positions)}, {"indices", base64(indices)}};
}

nlohmann::json matrix4(const Eigen::Isometry3d& X) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({X(r, 0), X(r, 1), X(r, 2), X(r, 3)});
  return rows;
}

/// JSON text safe inside <script>: every '<' (only possible inside strings)
/// becomes \u003c, so no "</script" or "<!--" can end the element.
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json)
    if (c == '<')
      out += "\\u003c";
    else
      out.push_back(c);
  return out;
}

std::string html_escape(std::string_view text) {
  std::string out;
  for (const char c : text) switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out.push_back(c);
    }
  return out;
}

}  // namespace

void require_viewer() {
  if (!viewer_built())
    throw InputError(
        "--html: this inertigrasp was built without the viewer (INERTIGRASP_BUILD_VIEWER=OFF, or no Node.js and npm "
        "at configure time); reconfigure with both to write HTML pages");
}

std::string viewer_html(const nlohmann::json& plan, const geometry::TriangleMesh& object,
                        const std::vector<ViewerObstacle>& obstacles) {
  require_viewer();
  nlohmann::json scene = {{"format", "inertigrasp-viewer 1"}, {"plan", plan}, {"object", mesh_json(object, "object")}};
  nlohmann::json obstacle_list = nlohmann::json::array();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    nlohmann::json o = mesh_json(obstacles[i].mesh, "obstacle " + obstacles[i].name);
    o["name"] = obstacles[i].name;
    o["X_OB"] = matrix4(obstacles[i].X_OB);
    obstacle_list.push_back(std::move(o));
  }
  scene["obstacles"] = std::move(obstacle_list);

  std::string title = "inertigrasp plan";
  if (plan.contains("object") && plan["object"].contains("file") && plan["object"]["file"].is_string())
    title += ": " + plan["object"]["file"].get<std::string>();
  // error_handler::replace: a file name that is not UTF-8 must not throw here.
  const std::array<std::pair<std::string_view, std::string>, 3> fills{{
      {"@TITLE@", html_escape(title)},
      {"@SCENE@", script_safe(scene.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace))},
      {"@SCRIPT@", std::string(viewer_script())},
  }};
  // One pass over the template: filled text is never searched for markers.
  const std::string_view page = viewer_page_template();
  std::string out;
  out.reserve(page.size() + fills[1].second.size() + fills[2].second.size());
  std::size_t at = 0;
  while (at < page.size()) {
    std::size_t next = std::string_view::npos;
    const std::pair<std::string_view, std::string>* fill = nullptr;
    for (const auto& f : fills)
      if (const std::size_t p = page.find(f.first, at); p < next) {
        next = p;
        fill = &f;
      }
    if (fill == nullptr) {
      out.append(page.substr(at));
      break;
    }
    out.append(page.substr(at, next - at));
    out.append(fill->second);
    at = next + fill->first.size();
  }
  return out;
}

void write_viewer_html(const nlohmann::json& plan, const geometry::TriangleMesh& object,
                       const std::vector<ViewerObstacle>& obstacles, const std::string& file) {
  const std::string page = viewer_html(plan, object, obstacles);
  std::ofstream out(file, std::ios::binary);
  if (!out) throw InputError(file + ": cannot write the HTML page");
  out << page;
  if (!out.flush()) throw InputError(file + ": cannot write the HTML page");
}

}  // namespace inertigrasp::apps

// The viewer's page template and bundled script, compiled into the
// inertigrasp binary (apps/viewer/CMakeLists.txt, cmake/EmbedFile.cmake):
// the HTML pages it writes need no file or network at view time.
#pragma once

#include <cstddef>
#include <string_view>

namespace inertigrasp::embedded {
extern const unsigned char viewer_script[];
extern const std::size_t viewer_script_size;
extern const unsigned char viewer_page[];
extern const std::size_t viewer_page_size;
}  // namespace inertigrasp::embedded

namespace inertigrasp::apps {

/// False in a tool built without the viewer (apps/viewer/CMakeLists.txt):
/// then the page and the script below are empty.
inline bool viewer_built() { return embedded::viewer_script_size > 0; }

/// apps/viewer/page.html: the markers @TITLE@, @SCENE@ and @SCRIPT@ once each.
inline std::string_view viewer_page_template() {
  return {reinterpret_cast<const char*>(embedded::viewer_page), embedded::viewer_page_size};
}

/// src/*.js and three.js, bundled and minified (an IIFE, no "</script").
inline std::string_view viewer_script() {
  return {reinterpret_cast<const char*>(embedded::viewer_script), embedded::viewer_script_size};
}

}  // namespace inertigrasp::apps

// The viewer assets of a tool built without the viewer (no npm, or
// INERTIGRASP_BUILD_VIEWER=OFF; CMakeLists.txt): both empty, which
// viewer_built() reports.
#include <cstddef>

namespace inertigrasp::embedded {
extern const unsigned char viewer_script[];
extern const std::size_t viewer_script_size;
extern const unsigned char viewer_page[];
extern const std::size_t viewer_page_size;
const unsigned char viewer_script[] = {0x00};
const std::size_t viewer_script_size = 0;
const unsigned char viewer_page[] = {0x00};
const std::size_t viewer_page_size = 0;
}  // namespace inertigrasp::embedded

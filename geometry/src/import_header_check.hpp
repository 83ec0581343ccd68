// A guard in front of assimp: OFF and PLY headers state how many vertices
// and faces follow, and assimp's readers reserve that much memory before
// reading a byte of it. A 60-byte OFF file claiming 5e8 vertices made the
// importer take 5.9 GB and 20 s (found by the hostile-mesh corpus,
// tests/reliability). This compares the claimed counts with the smallest
// number of bytes they could occupy and refuses a header that cannot be true.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace inertigrasp::geometry::import_detail {

/// Why the header of an OFF or PLY file claims more elements than its
/// `file_size` bytes can hold, or nothing (also for other formats and for
/// headers it cannot parse: assimp reports those). A PLY header without
/// end_header is refused too (assimp's binary reader crashes on it).
[[nodiscard]] std::optional<std::string> implausible_header_counts(const std::filesystem::path& path,
                                                                   std::uintmax_t file_size);

/// For an ASCII OFF file: the first face that lists a negative vertex index
/// (assimp's OFF reader parses "-1" as 0 and builds a wrong face without a
/// word), or nothing. A line-based scan of the file: vertices one per line,
/// faces one per line, as every OFF writer does; other layouts pass.
[[nodiscard]] std::optional<std::string> negative_off_face_index(const std::filesystem::path& path);

}  // namespace inertigrasp::geometry::import_detail

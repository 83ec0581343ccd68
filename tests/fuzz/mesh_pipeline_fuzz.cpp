// Fuzz target: mesh bytes -> import -> repair -> mass properties (docs/reliability.md).
//
// Input: one flags byte, then the file's bytes.
//   flags bits 0-1: the extension the bytes are written under (the reader
//                   is picked from it): off, obj, stl, ply;
//   bit 2: the reader: assimp (with its JoinIdenticalVertices) when set, the
//          library's own (the file's indexing kept) when clear;
//   bit 3: RepairOptions::fill_holes (closing the solid);
//   bits 4-5: wrap policy: WhenNotClosed, Never (require_closed), Never
//             (accept open meshes), Always;
//   bit 6: check self-intersections;
//   bit 7: MassOptions::allow_inverted.
// import_mesh() reads files only, so the bytes go to a file in the temporary
// directory named after the process (one per fuzzing process).
//
// The contract checked: every step ends in a result or an InputError, and
// nothing else is ever thrown (a CGAL precondition, std::bad_alloc or a
// crash inside assimp are all failures). Invariants on success:
//  - an imported mesh is non-empty, finite, with valid indices;
//  - a repair gives a valid contact surface; one that says volume_valid
//    gives a valid solid with positive signed volume whose mass properties
//    (both methods; an InputError is allowed) are finite, agree on the
//    volume (1e-9 relative), with ascending principal moments;
//  - mass properties of the raw import either throw InputError or are finite
//    with a positive volume.
#include "fuzz_check.hpp"

#include <inertigrasp/geometry/error.hpp>
#include <inertigrasp/geometry/import.hpp>
#include <inertigrasp/geometry/mass_properties.hpp>
#include <inertigrasp/geometry/repair.hpp>

#include <unistd.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

namespace {

using namespace inertigrasp;

/// The file the bytes are written to; removed when the process exits.
class ScratchFile {
 public:
  explicit ScratchFile(const char* extension)
      : path_(std::filesystem::temp_directory_path() /
              ("inertigrasp_fuzz_" + std::to_string(::getpid()) + "." + extension)) {}
  ~ScratchFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path_;
  }

 private:
  std::filesystem::path path_;
};

ScratchFile& scratch(int format) {
  static std::array<ScratchFile, 4> files{ScratchFile("off"), ScratchFile("obj"), ScratchFile("stl"),
                                         ScratchFile("ply")};
  return files[static_cast<std::size_t>(format)];
}

void check_mesh_is_valid(const geometry::TriangleMesh& mesh, const char* what) {
  FUZZ_CHECK(!mesh.empty(), what << ": empty mesh returned");
  FUZZ_CHECK(geometry::all_finite(mesh), what << ": non-finite vertex returned");
  for (const auto& t : mesh.triangles)
    for (geometry::Index i : t)
      FUZZ_CHECK(i < mesh.num_vertices(), what << ": index " << i << " of " << mesh.num_vertices() << " vertices");
}

void check_mass_properties(const geometry::MassProperties& m, const char* what) {
  FUZZ_CHECK(std::isfinite(m.volume) && m.volume > 0.0, what << ": volume " << m.volume);
  FUZZ_CHECK(std::isfinite(m.mass) && m.mass > 0.0, what << ": mass " << m.mass);
  FUZZ_CHECK(m.center_of_mass.allFinite(), what << ": centre of mass not finite");
  FUZZ_CHECK(m.inertia.allFinite(), what << ": inertia not finite");
  FUZZ_CHECK(m.principal.moments.allFinite() && m.principal.axes.allFinite(), what << ": principal frame not finite");
  FUZZ_CHECK(m.principal.moments[0] <= m.principal.moments[1] && m.principal.moments[1] <= m.principal.moments[2],
             what << ": moments not ascending " << m.principal.moments.transpose());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t flags = data[0];
  geometry::ImportOptions import_options;
  import_options.join_identical_vertices = flags & 4;
  import_options.reader = (flags & 4) ? geometry::MeshReader::Assimp : geometry::MeshReader::Automatic;
  geometry::RepairOptions repair_options;
  repair_options.fill_holes = flags & 8;
  switch ((flags >> 4) & 3) {
    case 0: repair_options.wrap = geometry::WrapPolicy::WhenNotClosed; break;
    case 1: repair_options.wrap = geometry::WrapPolicy::Never; break;
    case 2:
      repair_options.wrap = geometry::WrapPolicy::Never;
      repair_options.require_closed = false;
      break;
    default: repair_options.wrap = geometry::WrapPolicy::Always; break;
  }
  repair_options.check_self_intersections = flags & 64;
  // A coarser envelope than the default (1/50, 1/600 of the diagonal): the
  // default wrap of even a holed cube takes over 10 s under ASan + coverage,
  // which would make every wrapped input a libFuzzer timeout. The code path
  // is the same.
  repair_options.wrap_alpha = 1.0 / 10;
  repair_options.wrap_offset = 1.0 / 100;
  geometry::MassOptions mass_options;
  mass_options.allow_inverted = flags & 128;

  const std::filesystem::path& file = scratch(flags & 3).write(data + 1, size - 1);
  std::optional<geometry::TriangleMesh> imported;
  try {
    imported = geometry::import_mesh(file, import_options);
  } catch (const InputError&) {
    return 0;
  }
  check_mesh_is_valid(*imported, "import");

  try {
    const geometry::MassProperties raw = geometry::mass_properties(*imported, mass_options);
    check_mass_properties(raw, "raw mass properties");
  } catch (const InputError&) {
  }

  std::optional<geometry::RepairedMesh> repaired;
  try {
    repaired = geometry::repair_mesh(*imported, repair_options);
  } catch (const InputError&) {
    return 0;
  }
  const geometry::RepairReport& report = repaired->report;
  FUZZ_CHECK(report.output_triangles == repaired->mesh.num_triangles(),
             "report says " << report.output_triangles << " triangles, mesh has " << repaired->mesh.num_triangles());
  check_mesh_is_valid(repaired->mesh, "repair (contact surface)");
  if (!report.volume_valid) return 0;
  const geometry::TriangleMesh& solid = repaired->solid_mesh();
  check_mesh_is_valid(solid, "repair (solid)");
  FUZZ_CHECK(report.signed_volume_after > 0.0, "volume_valid with signed volume " << report.signed_volume_after);
  FUZZ_CHECK(geometry::signed_volume(solid) > 0.0, "volume_valid with a solid of signed volume "
                                                       << geometry::signed_volume(solid));

  // mass_properties() may still refuse a valid solid with an InputError
  // (volume below 1e-12 bbox_diagonal^3, coordinates near the double range):
  // that is a clear error, allowed; anything else is not.
  geometry::MassOptions reference = mass_options;
  reference.allow_inverted = false;
  std::optional<geometry::MassProperties> mirtich, tetrahedra;
  try {
    mirtich = geometry::mass_properties(solid, reference);
    reference.method = geometry::MassMethod::SignedTetrahedra;
    tetrahedra = geometry::mass_properties(solid, reference);
  } catch (const InputError&) {
    return 0;
  }
  check_mass_properties(*mirtich, "mirtich after repair");
  check_mass_properties(*tetrahedra, "signed tetrahedra after repair");
  FUZZ_CHECK(std::abs(mirtich->volume - tetrahedra->volume) <= 1e-9 * mirtich->volume,
             "volumes differ: mirtich " << mirtich->volume << ", tetrahedra " << tetrahedra->volume);
  return 0;
}

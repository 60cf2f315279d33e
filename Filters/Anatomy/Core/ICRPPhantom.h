// The ICRP Publication 110 adult reference computational phantoms (ICRP 2009, Ann. ICRP 39(2)):
// reading the organ-id arrays in the two layouts they come in and the organ table, and the
// organ -> tissue table that maps each organ id to a tissue of Gabriel et al. 1996. Plain C++,
// no VTK types. pamtk ships no phantom data: a user passes the path of their own copy.
#ifndef pamtk_anatomy_ICRPPhantom_h
#define pamtk_anatomy_ICRPPhantom_h

#include "ImageGrid.h"

#include "Landmark.h"

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace pamtk
{
namespace anatomy
{
/// A phantom's voxel grid as Publication 110 (Table 3) gives it: columns (x, the body's right to
/// its left), rows (y, front to back), slices (z, toes up): LPS axes, spacing in mm; the origin
/// is the first voxel's centre, so that the phantom's box starts at 0.
struct ICRPGeometry : pamtk::GridGeometry
{
  std::string Name; ///< "AM" or "AF"
};

/// AM: 254 x 127 x 222 voxels of 2.137 x 2.137 x 8.0 mm; AF: 299 x 137 x 348 of
/// 1.775 x 1.775 x 4.84 mm. Throws std::invalid_argument for another name.
ICRPGeometry PublishedGeometry(const std::string& name);

/// The phantom whose dimensions these are (nullptr-like empty Name if neither).
ICRPGeometry GeometryOfDimensions(const std::array<int, 3>& dimensions);

/// Id 141, not in the organ tables: the skin of the first and last slices (the README of the
/// CD-ROM).
constexpr int EndSlicesSkinId = 141;

/// One row of an `*_organs.dat` table.
struct ICRPOrgan
{
  int Id = 0;
  std::string Name;
  int Medium = 0;
  double Density = 0.0; ///< g/cm^3
};

/// Reads `AM_organs.dat` / `AF_organs.dat`: header lines, then rows "id name medium density".
/// Throws std::runtime_error naming the file and line for an unreadable file or a malformed row.
std::vector<ICRPOrgan> ReadOrganTable(const std::string& path);

/// Organ ids, columns fastest, then rows, then slices (the arrays' own order).
struct ICRPPhantom
{
  ICRPGeometry Geometry;
  std::vector<std::uint8_t> Organs;
};

/// Reads the per-slice files `<prefix>_slice1.g4dat` .. `<prefix>_slice<nz>.g4dat` in
/// `directory` (Geant4's layout: three lines with the whole array's dimensions, then the slice's
/// ids, columns fastest). `prefix` "AM" or "AF", or empty: the one whose slice 1 is there. The
/// geometry is the published one of the dimensions in the files. Throws std::runtime_error for
/// no slice 1, dimensions of neither phantom, a missing slice, a slice with other dimensions or
/// the wrong count of ids, or an id that is not a number in 0..255 (naming file and count).
ICRPPhantom ReadSlices(const std::string& directory, const std::string& prefix = "");

/// Reads the single-file array `AM.dat` / `AF.dat` as ICRP distributes it (all ids in one
/// stream, 16 to a line, rows continuing mid-line) on `geometry`. Throws std::runtime_error for
/// an unreadable file, a truncated one (naming how many ids it holds of how many) or extra ids.
ICRPPhantom ReadArray(const std::string& path, const ICRPGeometry& geometry);

/// Which phantom's slices `directory` holds ("AM" or "AF": whose slice 1 is there; "" neither).
std::string PhantomOfSlices(const std::string& directory);

/// The phantom a file's name names ("AM" or "AF" at the start of its base name; "" neither).
std::string PhantomOfFileName(const std::string& path);

/// The organ table of phantom `name` for data at `path` (the slices' folder, or the array
/// file): `<name>_organs.dat` in that folder (the array's folder), or in ICRP's layout
/// `../P110_data_V1.2/<name>/` from the slices' folder; "" if none is there.
std::string FindOrganTable(const std::string& path, bool isDirectory, const std::string& name);

/// Writes the single-file format (16 ids to a line), e.g. to test ReadArray on slices.
void WriteArray(const ICRPPhantom& phantom, const std::string& path);

/// The organ -> tissue table: tissue names of Gabriel et al. 1996 (gabriel1996_colecole.tsv) or
/// "Background" (not conducting: outside the mesh), by organ id, 0 and 141 included.
using OrganTissues = std::map<int, std::string>;

/// Reads a tab-separated table with a header line "OrganId<TAB>Tissue[<TAB>...]" ('#' lines are
/// comments). Throws std::runtime_error naming the line for a malformed row or a repeated id.
OrganTissues ReadOrganTissues(const std::string& path);

/// The table shipped with pamtk (Filters/Anatomy/Data/icrp110_organ_tissues.tsv, embedded).
const OrganTissues& ShippedOrganTissues();

/// A named point [mm] in the reader's frame (voxel (i, j, k) at ((i + 1/2) dx, (j + 1/2) dy,
/// (k + 1/2) dz): LPS, the phantom's box from 0).
using ICRPLandmark = pamtk::Landmark;

/// Electrode landmarks from the organ ids, named as vtkReferenceBodySource's, for each side
/// ("Right": the columns right of the body's mean x):
/// - "RightHand": the centroid of the wrist and hand bones (ids 22, 23);
/// - "RightWrist": the centroid of the ulna and radius (19-21) within 12 mm of their lowest
///   point (the arms hang: distal is down);
/// - "RightFoot": the centroid of the anterior third (in y) of the ankle and foot bones (37,
///   38): the metatarsals, where a BIA current electrode goes;
/// - "RightAnkle": the centroid of the tibia and fibula (34-36) within 12 mm of their lowest
///   point;
/// - "RightShoulder", "HipJointRight", "RightKnee": the centroids of the top 16 mm of the
///   upper humerus (13-15), of the top 16 mm of the upper femur (28-30: the femoral head) and
///   of the bottom 16 mm of the lower femur (31-33), the joints of the limb axes;
/// - on the surface, for electrodes (the limb's last voxel before the outside: its skin, or the
///   tissue under it where a slice's top has no skin voxel): "RightHandDorsum" and
///   "RightWristDorsum", going posterior (+y) from the hand or wrist through the arm's organ ids
///   (the backs of the hands face posterior, as in the reference body); "RightFootDorsum", going
///   up (+z) from the foot through the leg's; "RightAnkleFront", going anterior (-y) from the
///   ankle;
/// and the same "Left...". Throws std::runtime_error naming the landmark if its bones are not
/// in the phantom.
std::vector<ICRPLandmark> FindLandmarks(const ICRPPhantom& phantom);

/// Sets to 0 (outside) every voxel whose organ `tissues` maps to `tissue`; returns how many.
/// For "Skin (Dry)": the phantom's one-voxel skin removed, for a chain that puts the paper's
/// prism skin layer on the body instead (vtkSurfaceLayerExtrusion).
std::size_t ClearTissue(
  ICRPPhantom& phantom, const OrganTissues& tissues, const std::string& tissue);

/// The organ ids of `phantom` that `tissues` does not map (sorted); empty: all mapped.
std::vector<int> UnmappedOrgans(const ICRPPhantom& phantom, const OrganTissues& tissues);

/// Each organ id's name (256 entries; "" where none): the organ table's and the end slices' skin.
std::vector<std::string> OrganNames(const std::vector<ICRPOrgan>& organs);

/// Throws std::invalid_argument naming the first organ id of the phantom that is not in the
/// organ table (nor the end slices' skin, nor 0), with its voxel count and first voxel (the
/// other phantom's table, or a damaged file), or the organ ids the tissue table does not map.
void CheckOrganIds(
  const ICRPPhantom& phantom, const std::vector<ICRPOrgan>& organs, const OrganTissues& tissues);

/// The phantom's voxels as tissue labels: Background 0, then every tissue of the table in
/// alphabetical order (`names`, indexed by label). Throws std::invalid_argument for more than
/// 255 tissues.
std::vector<std::uint8_t> MergeTissues(
  const ICRPPhantom& phantom, const OrganTissues& tissues, std::vector<std::string>& names);
}
}

#endif

// Quality of a multi-material tetrahedral mesh (the "mesh cosmetics" report of Sect. 9.3.1):
// per-tet measures, per-material statistics, dihedral histograms and a conformity check. Plain
// C++, no VTK types; vtkTetrahedralMeshQuality is its adapter.
#ifndef pamtk_MeshQuality_h
#define pamtk_MeshQuality_h

#include "TetMesh.h"

#include <array>
#include <cstddef>
#include <vector>

namespace pamtk::meshing
{
/// The signed volume of tet t (positive for the orientation of TetMesh).
double TetVolume(const TetMesh& mesh, std::size_t t);
/// The smallest and largest of the 6 dihedral angles of tet t [deg].
std::array<double, 2> TetDihedralRange(const TetMesh& mesh, std::size_t t);
/// Circumradius / (3 inradius) of the tet (a, b, c, d), either orientation; +inf when flat.
double TetRadiusRatio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
/// The same of the tet (a, b, c, d), either orientation.
std::array<double, 2> DihedralRange(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// A face of a tet: its points sorted, and the tet.
struct TetFace
{
  std::array<int, 3> Points;
  int Tet;
  bool operator<(const TetFace& o) const { return this->Points < o.Points; }
};
/// Every face of every tet (4 per tet), sorted so that the copies of one face are neighbours: a
/// run of one copy is a boundary face, of two an interior one (a vector, not a map and its
/// nodes). Throws std::invalid_argument for a tet naming a point out of range.
std::vector<TetFace> SortedTetFaces(const TetMesh& mesh);
/// Calls visit(first, count) for each run of equal faces of SortedTetFaces' output.
template <class Visit>
void ForEachFace(const std::vector<TetFace>& faces, Visit visit)
{
  for (std::size_t i = 0; i < faces.size();)
  {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].Points == faces[i].Points)
      ++j;
    visit(i, j - i);
    i = j;
  }
}

/// The measures of one tet.
struct TetQuality
{
  double MinDihedral = 0.0; ///< [deg]
  double MaxDihedral = 0.0; ///< [deg]
  /// Circumradius / (3 inradius): 1 for the regular tet, growing without bound for slivers,
  /// needles and caps (Verdict's and vtkMeshQuality's radius ratio). A flat tet: +inf.
  double RadiusRatio = 0.0;
  double Volume = 0.0; ///< signed; <= 0 is inverted or flat
};
TetQuality MeasureTetQuality(const TetMesh& mesh, std::size_t t);

/// The dihedral thresholds the report counts: tets whose smallest angle is under 5, 10 and 15
/// deg, and whose largest is over 165 deg.
constexpr std::array<double, 3> SmallDihedralThresholds{ 5.0, 10.0, 15.0 };
constexpr double LargeDihedralThreshold = 165.0;

/// The statistics of one material (or of the whole mesh).
struct MaterialQuality
{
  int Material = 0;
  long Tets = 0;
  long Inverted = 0; ///< volume <= 0
  double MinDihedral = 180.0;
  double MaxDihedral = 0.0;
  double MeanRadiusRatio = 0.0;
  double MaxRadiusRatio = 0.0;
  double Volume = 0.0;
  std::array<long, 3> UnderSmall{ 0, 0, 0 }; ///< smallest dihedral < each SmallDihedralThresholds
  long OverLarge = 0;                        ///< largest dihedral > LargeDihedralThreshold
};

/// Counts of tets per bin of BinWidth degrees from 0 to 180, of their smallest and of their
/// largest dihedral angle.
struct DihedralHistogram
{
  double BinWidth = 5.0;
  std::vector<long> Smallest, Largest;
};

struct QualityReport
{
  std::vector<TetQuality> Tets;           ///< per tet, in the mesh's order
  std::vector<MaterialQuality> Materials; ///< per material, ascending (mesh without materials: 0)
  MaterialQuality All;                    ///< the whole mesh (Material -1)
  std::vector<DihedralHistogram> Histograms; ///< per material, as Materials
  DihedralHistogram AllHistogram;
};

/// Measures every tet and summarizes per material. binWidth in (0, 180]; throws
/// std::invalid_argument otherwise or for a tet naming a point out of range.
QualityReport ReportQuality(const TetMesh& mesh, double binWidth = 5.0);

/// How the tets' faces are shared. A conformal mesh has every face in one tet (the boundary) or
/// two (interior), and no two tets with the same four points.
struct Conformity
{
  long BoundaryFaces = 0;   ///< in one tet
  long InteriorFaces = 0;   ///< in two tets
  long InterfaceFaces = 0;  ///< interior faces between two materials
  long OverSharedFaces = 0; ///< in three tets or more (non-conformal or duplicated)
  long DuplicateTets = 0;
  /// Edges of the boundary faces in an odd number of them: the boundary surface has a hole.
  long OpenBoundaryEdges = 0;
  /// Boundary vertices on a boundary face or edge they are not a corner of (hanging nodes: one
  /// tet's face against two faces of others, which the face counts above cannot see).
  long HangingVertices = 0;
  bool Conformal() const
  {
    return this->OverSharedFaces == 0 && this->DuplicateTets == 0 && this->OpenBoundaryEdges == 0 &&
      this->HangingVertices == 0;
  }
};
/// Throws std::invalid_argument for a tet naming a point out of range.
Conformity CheckConformity(const TetMesh& mesh);
}

#endif

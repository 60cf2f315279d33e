// A spatial index of the tubes around polylines with a radius per point: answers "is this
// point inside the tube of some polyline, and where does it project", the intersection test
// of Sect. 9.4.1 of the paper, in about constant time per query (uniform hash grid).
#ifndef pamtk_TubeIndex_h
#define pamtk_TubeIndex_h

#include "Geometry.h"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace pamtk
{
/// Where a point projects onto an indexed polyline: segment [a_k, a_{k+1}] of polyline
/// `Polyline` at lambda in [0, 1], the projection a*, the interpolated radius r_{k+0.5}(a*)
/// and the distance |a - a*|.
struct TubeLocation
{
  int Polyline = -1;
  int Segment = -1;
  double Lambda = 0.0;
  Vec3 Projection{ 0.0, 0.0, 0.0 };
  double Radius = 0.0;
  double Distance = 0.0;
  /// Parameter along the polyline: Segment + Lambda (0 at the first point).
  double Parameter() const { return Segment + Lambda; }
};

class TubeIndex
{
public:
  /// cellSize: edge of the hash grid cells, about the typical tube diameter.
  explicit TubeIndex(double cellSize);

  /// Adds polyline `id` (at least 2 points, radii > 0).
  void AddPolyline(int id, const std::vector<Vec3>& points, const std::vector<double>& radii);

  /// True if `a` lies in the tube of an indexed polyline: |a - a*| <= r_{k+0.5}(a*) with a* the
  /// projection of a onto a segment and r interpolated linearly (r = 0 when a* falls outside
  /// the segment), or |a - a_k| <= r_k (the spheres at the points close the wedge-shaped gaps
  /// the segment test leaves on the outside of bends). Among several tubes, the one with the
  /// smallest |a - a*| / r wins. `ignore` skips one polyline id.
  bool Locate(const Vec3& a, TubeLocation& location, int ignore = -1) const;

private:
  struct Segment
  {
    int Polyline;
    int Index;
    Vec3 A, B;
    double RA, RB;
  };
  std::int64_t Key(long ix, long iy, long iz) const;
  long Cell(double x) const;

  double CellSize;
  std::vector<Segment> Segments;
  std::unordered_map<std::int64_t, std::vector<int>> Cells;
};
}

#endif

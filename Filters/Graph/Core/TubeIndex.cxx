#include "TubeIndex.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace pamtk
{
TubeIndex::TubeIndex(double cellSize)
  : CellSize(cellSize)
{
  if (!(cellSize > 0.0) || !std::isfinite(cellSize))
  {
    throw std::invalid_argument("TubeIndex: the cell size must be positive and finite");
  }
}

long TubeIndex::Cell(double x) const
{
  return static_cast<long>(std::floor(x / this->CellSize));
}

std::int64_t TubeIndex::Key(long ix, long iy, long iz) const
{
  // 21 bits per axis: 2 million cells per axis, far beyond any anatomy at cell ~ a radius.
  constexpr std::int64_t offset = 1 << 20;
  constexpr std::int64_t mask = (1 << 21) - 1;
  return ((ix + offset) & mask) | (((iy + offset) & mask) << 21) | (((iz + offset) & mask) << 42);
}

void TubeIndex::AddPolyline(
  int id, const std::vector<Vec3>& points, const std::vector<double>& radii)
{
  for (std::size_t k = 0; k + 1 < points.size(); ++k)
  {
    const int segmentId = static_cast<int>(this->Segments.size());
    this->Segments.push_back(
      { id, static_cast<int>(k), points[k], points[k + 1], radii[k], radii[k + 1] });
    const double reach = std::max(radii[k], radii[k + 1]);
    long lo[3], hi[3];
    for (int d = 0; d < 3; ++d)
    {
      lo[d] = this->Cell(std::min(points[k][d], points[k + 1][d]) - reach);
      hi[d] = this->Cell(std::max(points[k][d], points[k + 1][d]) + reach);
    }
    for (long ix = lo[0]; ix <= hi[0]; ++ix)
      for (long iy = lo[1]; iy <= hi[1]; ++iy)
        for (long iz = lo[2]; iz <= hi[2]; ++iz)
        {
          this->Cells[this->Key(ix, iy, iz)].push_back(segmentId);
        }
  }
}

bool TubeIndex::Locate(const Vec3& a, TubeLocation& location, int ignore) const
{
  auto cell = this->Cells.find(this->Key(this->Cell(a[0]), this->Cell(a[1]), this->Cell(a[2])));
  if (cell == this->Cells.end())
  {
    return false;
  }
  double best = std::numeric_limits<double>::infinity();
  for (int segmentId : cell->second)
  {
    const Segment& s = this->Segments[segmentId];
    if (s.Polyline == ignore)
    {
      continue;
    }
    const Vec3 ab = s.B - s.A;
    const double ab2 = Dot(ab, ab);
    const double t = ab2 > 0.0 ? Dot(a - s.A, ab) / ab2 : 0.0;
    TubeLocation candidate;
    candidate.Polyline = s.Polyline;
    candidate.Segment = s.Index;
    if (t >= 0.0 && t <= 1.0)
    {
      // lambda = |a* - a_k| / |a_{k+1} - a_k|, r_{k+0.5}(a*) = r_k (1 - lambda) + r_{k+1} lambda
      candidate.Lambda = t;
      candidate.Projection = Lerp(s.A, s.B, t);
      candidate.Radius = s.RA * (1.0 - t) + s.RB * t;
    }
    else
    {
      // Outside the segment r_{k+0.5} = 0: only the sphere at the nearer end point counts.
      const bool atStart = t < 0.0;
      candidate.Lambda = atStart ? 0.0 : 1.0;
      candidate.Projection = atStart ? s.A : s.B;
      candidate.Radius = atStart ? s.RA : s.RB;
    }
    candidate.Distance = Distance(a, candidate.Projection);
    if (candidate.Distance <= candidate.Radius)
    {
      const double score = candidate.Distance / candidate.Radius;
      if (score < best)
      {
        best = score;
        location = candidate;
      }
    }
  }
  return best < std::numeric_limits<double>::infinity();
}
}

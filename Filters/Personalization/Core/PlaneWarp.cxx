#include "PlaneWarp.h"

#include <sstream>
#include <stdexcept>
#include <string>

#include <tbb/parallel_for.h>

namespace pamtk
{
namespace personalization
{
namespace
{
/// The map's triangles that touch the region (the others are the linear blend's).
PlaneMap RegionOnly(PlaneMap map, const std::vector<char>& region)
{
  std::vector<std::array<int, 3>> kept;
  for (const auto& tri : map.Triangles)
    if (region[std::size_t(tri[0])] || region[std::size_t(tri[1])] || region[std::size_t(tri[2])])
      kept.push_back(tri);
  map.Triangles.swap(kept);
  return map;
}

template <class Soa>
Soa ToArrays(const SampledPlaneMap& sampled)
{
  Soa soa;
  for (std::size_t p = 0; p < sampled.Reference.size(); ++p)
  {
    soa.X.push_back(sampled.Reference[p][0]);
    soa.Y.push_back(sampled.Reference[p][1]);
    soa.J0.push_back(sampled.Jacobian[p][0]);
    soa.J1.push_back(sampled.Jacobian[p][1]);
    soa.J2.push_back(sampled.Jacobian[p][2]);
    soa.J3.push_back(sampled.Jacobian[p][3]);
  }
  return soa;
}
}

PlaneWarp::PlaneWarp(std::vector<ControlPlane> planes, const VolumeGrid& output,
  PlaneMapOptions options, bool repairBlend)
  : Sorted(std::move(planes))
  , Grid(output)
{
  if (this->Sorted.empty())
    throw std::invalid_argument("no control plane: give at least one");
  for (int d = 0; d < 3; ++d)
  {
    if (output.Dimensions[d] < 1)
      throw std::invalid_argument("the output grid is empty");
    if (!(output.Spacing[d] > 0.0) || !std::isfinite(output.Spacing[d]))
      throw std::invalid_argument("the output grid's spacing must be positive");
  }
  std::stable_sort(this->Sorted.begin(), this->Sorted.end(),
    [](const ControlPlane& a, const ControlPlane& b)
    { return a.PatientPosition < b.PatientPosition; });
  for (std::size_t k = 0; k < this->Sorted.size(); ++k)
  {
    const ControlPlane& p = this->Sorted[k];
    if (!std::isfinite(p.PatientPosition) || !std::isfinite(p.ReferencePosition))
      throw std::invalid_argument(
        "control plane " + std::to_string(k) + ": its position is not finite");
    if (k == 0)
      continue;
    const ControlPlane& q = this->Sorted[k - 1];
    if (p.PatientPosition == q.PatientPosition)
      throw std::invalid_argument("two control planes at the patient position " +
        std::to_string(p.PatientPosition) + ": merge them or move one");
    if (!(p.ReferencePosition > q.ReferencePosition))
      throw std::invalid_argument("control planes in the wrong order: the planes at patient "
                                  "positions " +
        std::to_string(q.PatientPosition) + " and " + std::to_string(p.PatientPosition) +
        " have reference positions " + std::to_string(q.ReferencePosition) + " and " +
        std::to_string(p.ReferencePosition) + "; the reference order must be the patient order");
  }
  const double x1 = output.Origin[0] + (output.Dimensions[0] - 1) * output.Spacing[0];
  const double y1 = output.Origin[1] + (output.Dimensions[1] - 1) * output.Spacing[1];
  // The frame: the in-plane box of the pixel centres, widened by half a pixel so that control
  // points on the outermost pixels are inside.
  options.Frame = { output.Origin[0] - 0.5 * output.Spacing[0], x1 + 0.5 * output.Spacing[0],
    output.Origin[1] - 0.5 * output.Spacing[1], y1 + 0.5 * output.Spacing[1] };
  PlaneGrid& grid = this->InPlane;
  grid.X0 = output.Origin[0];
  grid.Y0 = output.Origin[1];
  grid.Dx = output.Spacing[0];
  grid.Dy = output.Spacing[1];
  grid.Nx = output.Dimensions[0];
  grid.Ny = output.Dimensions[1];
  for (std::size_t k = 0; k < this->Sorted.size(); ++k)
  {
    try
    {
      this->PlaneMaps.push_back(BuildPlaneMap(this->Sorted[k], options));
    }
    catch (const std::invalid_argument& e)
    {
      throw std::invalid_argument("control plane " + std::to_string(k) + " (patient z " +
        std::to_string(this->Sorted[k].PatientPosition) + "): " + e.what());
    }
    this->Soa.push_back(ToArrays<PlaneSamples>(SampleOnGrid(this->PlaneMaps.back(), grid)));
  }

  // The slices strictly between two planes, per pair; the linear blend checked on the overlay.
  const int nz = output.Dimensions[2];
  this->RepairedIndex.assign(std::size_t(nz), -1);
  std::vector<std::vector<int>> between(this->Sorted.size());
  for (int k = 0; k < nz; ++k)
  {
    const SliceBlend b = this->Blend(k);
    if (b.A != b.B && b.T > 0.0)
      between[std::size_t(b.A)].push_back(k);
  }
  // The pairs in parallel; each fills its own slices.
  this->RepairedMaps.resize(std::size_t(nz));
  std::vector<PairRepair> pairs(this->Sorted.size());
  std::vector<double> minDet(this->Sorted.size(), std::numeric_limits<double>::infinity());
  std::vector<std::string> errors(this->Sorted.size());
  tbb::parallel_for(std::size_t(0), this->Sorted.size() - 1,
    [&](std::size_t a)
    {
      if (between[a].empty())
        return;
      try
      {
        pairs[a] = this->BlendPair(a, between[a], options, repairBlend, minDet[a]);
      }
      catch (const std::invalid_argument& e)
      {
        errors[a] = e.what();
      }
      catch (const std::exception& e) // e.g. CGAL's or out of memory: not out of a TBB task
      {
        errors[a] = "the blend between control planes " + std::to_string(a) + " and " +
          std::to_string(a + 1) + " failed: " + e.what();
      }
    });
  for (std::size_t a = 0; a + 1 < this->Sorted.size(); ++a)
  {
    if (!errors[a].empty())
      throw std::invalid_argument(errors[a]);
    if (between[a].empty())
      continue;
    this->PairRepairs.push_back(pairs[a]);
    this->BlendMinDetJ = std::min(this->BlendMinDetJ, minDet[a]);
    if (pairs[a].RepairedSlices > 0)
      for (int k : between[a])
        this->RepairedIndex[std::size_t(k)] = k;
  }
}

PlaneWarp::PairRepair PlaneWarp::BlendPair(std::size_t a, const std::vector<int>& slices,
  const PlaneMapOptions& options, bool repair, double& linearMinDet)
{
  const PlaneOverlay overlay =
    OverlayPlaneMaps(this->PlaneMaps[a], this->PlaneMaps[a + 1], options.Frame);
  PairRepair pair;
  pair.A = int(a);
  for (int k : slices)
  {
    int folded = 0;
    linearMinDet = std::min(linearMinDet, MinBlendDetJ(overlay, this->Blend(k).T, &folded));
    pair.FoldedSlices += folded > 0;
  }
  const std::vector<char> folding = FoldingTriangles(overlay);
  for (char f : folding)
    pair.FoldingTriangles += f;
  if (pair.FoldingTriangles == 0 || !repair)
    return pair;
  // One region for every slice between the two planes (the map then changes continuously with
  // z), grown until every slice is fold-free.
  for (int rings = 2, previous = -1;; rings *= 2)
  {
    const std::vector<char> region = RepairRegion(overlay, folding, rings);
    int free = 0;
    for (char r : region)
      free += r;
    if (free == previous)
    {
      std::ostringstream s;
      s << "the blend between control planes " << a << " and " << a + 1
        << " folds and the barrier method leaves det J " << pair.MinDetJAfter
        << " with every vertex off the frame free: add a control plane between them or move "
           "their points";
      throw std::invalid_argument(s.str());
    }
    previous = free;
    // Continuation in t: each slice starts from the previous one's solution (the first from map
    // A, the solution at t = 0), so that the map follows one branch of minima; where that leaves
    // a fold, from the linear blend.
    pair.MinDetJAfter = std::numeric_limits<double>::infinity();
    std::vector<Point2> previousSolution = overlay.ReferenceA;
    for (int k : slices)
    {
      const double t = this->Blend(k).T;
      PlaneMap map =
        RepairedBlend(overlay, t, region, options.MaxUntangleRounds, &previousSolution);
      if (!(map.MinDetJ > 0.0)) // that branch ends: start again from the linear blend
        map = RepairedBlend(overlay, t, region, options.MaxUntangleRounds);
      pair.MinDetJAfter = std::min(pair.MinDetJAfter, map.MinDetJ);
      previousSolution = map.Reference;
      this->RepairedMaps[std::size_t(k)] = RegionOnly(std::move(map), region);
    }
    pair.Rings = rings;
    pair.FreeVertices = free;
    if (pair.MinDetJAfter > 0.0)
      break;
  }
  pair.RepairedSlices = int(slices.size());
  return pair;
}

PlaneWarp::SliceBlend PlaneWarp::Blend(int k) const
{
  const double z = this->Grid.Origin[2] + k * this->Grid.Spacing[2];
  const int n = int(this->Sorted.size());
  SliceBlend b;
  if (n == 1 || z <= this->Sorted.front().PatientPosition)
  {
    b.ReferenceZ =
      z + this->Sorted.front().ReferencePosition - this->Sorted.front().PatientPosition;
    return b;
  }
  if (z >= this->Sorted.back().PatientPosition)
  {
    b.A = b.B = n - 1;
    b.ReferenceZ = z + this->Sorted.back().ReferencePosition - this->Sorted.back().PatientPosition;
    return b;
  }
  int a = 0;
  while (this->Sorted[std::size_t(a + 1)].PatientPosition <= z)
    ++a;
  const ControlPlane &p = this->Sorted[std::size_t(a)], &q = this->Sorted[std::size_t(a + 1)];
  b.A = a;
  b.B = a + 1;
  b.T = (z - p.PatientPosition) / (q.PatientPosition - p.PatientPosition);
  b.ReferenceZ = (1.0 - b.T) * p.ReferencePosition + b.T * q.ReferencePosition;
  b.DzRef = (q.ReferencePosition - p.ReferencePosition) / (q.PatientPosition - p.PatientPosition);
  return b;
}
std::array<double, 3> PlaneWarp::ReferencePosition(int i, int j, int k) const
{
  const SliceBlend b = this->Blend(k);
  const std::size_t p = std::size_t(j) * this->Grid.Dimensions[0] + i;
  const PlaneSamples &pa = this->Soa[std::size_t(b.A)], &pb = this->Soa[std::size_t(b.B)];
  Point2 r{ (1.0 - b.T) * pa.X[p] + b.T * pb.X[p], (1.0 - b.T) * pa.Y[p] + b.T * pb.Y[p] };
  const int repaired = this->RepairedIndex[std::size_t(k)];
  if (repaired >= 0)
  {
    PlaneGrid one; // the voxel's own pixel
    one.X0 = this->InPlane.X0 + i * this->InPlane.Dx;
    one.Y0 = this->InPlane.Y0 + j * this->InPlane.Dy;
    one.Nx = one.Ny = 1;
    SampleInside(this->RepairedMaps[std::size_t(repaired)], one,
      [&](std::size_t, const Point2& inside, const std::array<double, 4>&) { r = inside; });
  }
  return { r[0], r[1], b.ReferenceZ };
}
}
}

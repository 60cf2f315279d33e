#include "PlaneWarp.h"

#include <stdexcept>
#include <string>

namespace pamtk
{
namespace personalization
{
PlaneWarp::PlaneWarp(
  std::vector<ControlPlane> planes, const VolumeGrid& output, PlaneMapOptions options)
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
  PlaneGrid grid;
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
    this->Samples.push_back(SampleOnGrid(this->PlaneMaps.back(), grid));
    const SampledPlaneMap& sampled = this->Samples.back();
    PlaneSamples soa;
    for (std::size_t p = 0; p < sampled.Reference.size(); ++p)
    {
      soa.X.push_back(sampled.Reference[p][0]);
      soa.Y.push_back(sampled.Reference[p][1]);
      soa.J0.push_back(sampled.Jacobian[p][0]);
      soa.J1.push_back(sampled.Jacobian[p][1]);
      soa.J2.push_back(sampled.Jacobian[p][2]);
      soa.J3.push_back(sampled.Jacobian[p][3]);
    }
    this->Soa.push_back(std::move(soa));
  }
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
  const Point2 &ra = this->Samples[std::size_t(b.A)].Reference[p],
               &rb = this->Samples[std::size_t(b.B)].Reference[p];
  return { (1.0 - b.T) * ra[0] + b.T * rb[0], (1.0 - b.T) * ra[1] + b.T * rb[1], b.ReferenceZ };
}
}
}

#include "GraphMesher.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pamtk
{
int NumberOfSegments(double length, double maximumSpacing, int minimumNodes)
{
  if (!(maximumSpacing > 0.0) || !std::isfinite(maximumSpacing))
  {
    throw std::invalid_argument("MaximumSpacing must be positive and finite");
  }
  if (minimumNodes < 2)
  {
    throw std::invalid_argument("MinimumNodesPerEdge must be at least 2 (the edge's end points)");
  }
  // A relative slack so that L = 10 h gives exactly 10 segments despite rounding.
  const double exact = std::max(std::ceil(length / maximumSpacing * (1.0 - 1e-12)), 1.0);
  const double n = std::max(exact, double(minimumNodes) - 1.0);
  if (!(n <= MaximumSegmentsPerEdge))
    throw std::invalid_argument("an edge of length " + std::to_string(length) +
      " at MaximumSpacing " + std::to_string(maximumSpacing) + " and MinimumNodesPerEdge " +
      std::to_string(minimumNodes) + " would have " + std::to_string(n) + " segments, more than " +
      std::to_string(MaximumSegmentsPerEdge) + ": raise the spacing or lower the node count");
  return int(n);
}

ResampledEdge ResampleEdge(const std::vector<Vec3>& points, const std::vector<double>& radii,
  double maximumSpacing, int minimumNodes)
{
  if (points.size() < 2 || radii.size() != points.size())
  {
    throw std::invalid_argument("an edge needs at least 2 points and one radius per point");
  }
  std::vector<double> s(points.size(), 0.0); // cumulative arc length at the input points
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    s[i] = s[i - 1] + Distance(points[i - 1], points[i]);
  }
  ResampledEdge out;
  out.Length = s.back();
  const int n = NumberOfSegments(out.Length, maximumSpacing, minimumNodes);
  out.Spacing = out.Length / n;
  std::size_t k = 0; // current input segment [k, k+1]
  for (int i = 0; i <= n; ++i)
  {
    if (i == n) // the end node exactly
    {
      out.Points.push_back(points.back());
      out.Radii.push_back(radii.back());
      out.Abscissas.push_back(out.Length);
      out.Segments.push_back(int(points.size()) - 2);
      out.Weights.push_back(1.0);
      break;
    }
    const double target = out.Spacing * i;
    while (k + 2 < points.size() && s[k + 1] < target)
      ++k;
    const double ds = s[k + 1] - s[k];
    const double t = ds > 0.0 ? std::clamp((target - s[k]) / ds, 0.0, 1.0) : 0.0;
    out.Points.push_back(Lerp(points[k], points[k + 1], t));
    out.Radii.push_back(radii[k] * (1.0 - t) + radii[k + 1] * t);
    out.Abscissas.push_back(target);
    out.Segments.push_back(int(k));
    out.Weights.push_back(t);
  }
  return out;
}
}

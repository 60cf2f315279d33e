#include "Geometry.h"

#include <numeric>

namespace pamtk
{
double PolylineLength(const std::vector<Vec3>& points)
{
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    length += Distance(points[i - 1], points[i]);
  }
  return length;
}

double LengthWeightedMean(const std::vector<Vec3>& points, const std::vector<double>& values)
{
  if (values.empty())
  {
    return 0.0;
  }
  double integral = 0.0;
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    const double ds = Distance(points[i - 1], points[i]);
    integral += 0.5 * (values[i - 1] + values[i]) * ds;
    length += ds;
  }
  if (length > 0.0)
  {
    return integral / length;
  }
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}
}

#include "SyntheticCenterlines.h"

#include <cmath>
#include <functional>
#include <random>

namespace pamtk::testing
{
namespace
{
Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
Vec3 Normalized(const Vec3& a)
{
  return (1.0 / Norm(a)) * a;
}

struct Segment
{
  Vec3 Start, End;
  double Radius;
};
}

Centerline MakeStraightLine(const Vec3& a, const Vec3& b, double r, double spacing)
{
  Centerline line;
  const int n = std::max(1, int(std::ceil(Distance(a, b) / spacing)));
  for (int i = 0; i <= n; ++i)
  {
    line.Points.push_back(Lerp(a, b, double(i) / n));
    line.Radii.push_back(r);
  }
  return line;
}

void AppendLine(Centerline& head, const Centerline& tail)
{
  std::size_t first = 0;
  if (!head.Points.empty() && !tail.Points.empty() &&
    Distance(head.Points.back(), tail.Points[0]) < 1e-12)
    first = 1;
  head.Points.insert(head.Points.end(), tail.Points.begin() + first, tail.Points.end());
  head.Radii.insert(head.Radii.end(), tail.Radii.begin() + first, tail.Radii.end());
}

SyntheticTree MakeSyntheticTree(const SyntheticTreeOptions& o)
{
  SyntheticTree tree;
  std::mt19937 random(o.Seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double angle = o.HalfAngleDegrees * M_PI / 180.0;

  // Every root-to-leaf path as a list of segments.
  std::vector<std::vector<Segment>> paths;
  std::function<void(std::vector<Segment>, Vec3, Vec3, Vec3, double, double, int)> grow =
    [&](std::vector<Segment> path, Vec3 start, Vec3 direction, Vec3 normal, double length,
      double radius, int level)
  {
    const Vec3 end = start + length * direction;
    path.push_back({ start, end, radius });
    tree.TotalLength += length;
    if (level == o.Levels)
    {
      paths.push_back(path);
      ++tree.Outlets;
      return;
    }
    tree.Bifurcations.push_back(end);
    tree.BifurcationRadius.push_back(radius);
    // Daughters at +-angle in the plane (direction, normal); the next plane is turned 90
    // degrees about the daughter's axis so the tree fills space.
    for (double side : { -1.0, 1.0 })
    {
      const Vec3 d = Normalized(std::cos(angle) * direction + (side * std::sin(angle)) * normal);
      const Vec3 n = Normalized(Cross(d, normal));
      grow(path, end, d, n, length * o.LengthRatio, radius * o.RadiusRatio, level + 1);
    }
  };
  grow({}, { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 1.0 }, { 1.0, 0.0, 0.0 }, o.RootLength, o.RootRadius, 0);

  if (o.MaximumCenterlines > 0 && int(paths.size()) > o.MaximumCenterlines)
  {
    paths.resize(o.MaximumCenterlines);
    tree.Outlets = o.MaximumCenterlines;
  }
  // Sample each path on its own: a random phase, a spacing proportional to the radius (or
  // uniform for a fixed point count), noise.
  for (const std::vector<Segment>& path : paths)
  {
    Centerline line;
    double phase = uniform(random);
    double pathLength = 0.0;
    for (const Segment& s : path)
      pathLength += Distance(s.Start, s.End);
    for (const Segment& s : path)
    {
      const double h = o.PointsPerCenterline > 1 ? pathLength / (o.PointsPerCenterline - 1)
                                                 : o.SpacingOverRadius * s.Radius;
      const double length = Distance(s.Start, s.End);
      for (double x = phase * h; x < length; x += h)
      {
        Vec3 a = Lerp(s.Start, s.End, x / length);
        for (int d = 0; d < 3; ++d)
          a[d] += o.NoiseOverRadius * s.Radius * gauss(random);
        line.Points.push_back(a);
        line.Radii.push_back(s.Radius * (1.0 + 0.02 * gauss(random)));
      }
      phase = 0.5;
    }
    line.Points.push_back(path.back().End);
    line.Radii.push_back(path.back().Radius);
    if (o.PointsPerCenterline > 1)
    {
      line.Points.resize(std::min<std::size_t>(line.Points.size(), o.PointsPerCenterline));
      line.Radii.resize(line.Points.size());
    }
    tree.Centerlines.push_back(std::move(line));
  }
  return tree;
}
}

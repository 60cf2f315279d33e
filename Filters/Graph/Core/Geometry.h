// Small 3D vector helpers shared by the Graph core (plain C++, no VTK types).
#ifndef pamtk_Geometry_h
#define pamtk_Geometry_h

#include <array>
#include <cmath>
#include <vector>

namespace pamtk
{
using Vec3 = std::array<double, 3>;

inline Vec3 operator+(const Vec3& a, const Vec3& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}
inline Vec3 operator-(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline Vec3 operator*(double s, const Vec3& a)
{
  return { s * a[0], s * a[1], s * a[2] };
}
inline double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}
inline double Distance(const Vec3& a, const Vec3& b)
{
  return Norm(a - b);
}
inline Vec3 Lerp(const Vec3& a, const Vec3& b, double t)
{
  return a + t * (b - a);
}

/// Arc length of a polyline.
double PolylineLength(const std::vector<Vec3>& points);

/// Length-weighted mean of a quantity given at the polyline's points (trapezoidal rule);
/// the plain mean for a polyline of zero length.
double LengthWeightedMean(const std::vector<Vec3>& points, const std::vector<double>& values);
}

#endif

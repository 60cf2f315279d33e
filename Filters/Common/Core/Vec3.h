// Small 3D vector helpers shared by the cores (plain C++).
#ifndef pamtk_Vec3_h
#define pamtk_Vec3_h

#include <array>
#include <cmath>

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
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
inline double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}
/// a / |a|, or zero for a zero vector.
inline Vec3 Normalized(const Vec3& a)
{
  const double n = Norm(a);
  return n > 0.0 ? Vec3{ a[0] / n, a[1] / n, a[2] / n } : Vec3{ 0.0, 0.0, 0.0 };
}
inline double Distance(const Vec3& a, const Vec3& b)
{
  return Norm(a - b);
}
inline Vec3 Lerp(const Vec3& a, const Vec3& b, double t)
{
  return a + t * (b - a);
}
/// 6 x the signed volume of the tet (a, b, c, d): positive when (b - a, c - a, d - a) is
/// right-handed.
inline double SixSignedVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return Dot(Cross(b - a, c - a), d - a);
}
}

#endif

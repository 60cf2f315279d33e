// Polyline helpers of the Graph core (plain C++, no VTK types); vectors from Common/Core/Vec3.h.
#ifndef pamtk_Geometry_h
#define pamtk_Geometry_h

#include "Vec3.h"

#include <vector>

namespace pamtk
{
/// Arc length of a polyline.
double PolylineLength(const std::vector<Vec3>& points);

/// Length-weighted mean of a quantity given at the polyline's points (trapezoidal rule);
/// the plain mean for a polyline of zero length.
double LengthWeightedMean(const std::vector<Vec3>& points, const std::vector<double>& values);
}

#endif

// Checks every pamtk adapter makes of its input before handing it to a core: finite point
// coordinates, image geometry, array values and parameters. Each returns what it found so that
// the adapter's vtkErrorMacro can name it (the point, the array and its tuple, the parameter).
#ifndef pamtkInputChecks_h
#define pamtkInputChecks_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPoints.h"

#include <cmath>
#include <initializer_list>
#include <utility>

namespace pamtk
{
/// The first point with a NaN or infinite coordinate, or -1 (also for no points).
inline vtkIdType FirstNonFinitePoint(vtkPoints* points)
{
  if (!points)
    return -1;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double x[3];
    points->GetPoint(i, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
      return i;
  }
  return -1;
}

/// The first tuple of `array` with a NaN or infinite component, or -1.
inline vtkIdType FirstNonFiniteTuple(vtkDataArray* array)
{
  if (!array)
    return -1;
  const int nc = array->GetNumberOfComponents();
  for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
    for (int c = 0; c < nc; ++c)
      if (!std::isfinite(array->GetComponent(t, c)))
        return t;
  return -1;
}

/// True when the image's origin is finite and its spacing finite and positive (or, with
/// `negativeSpacing`, non-zero: for filters that take its magnitude).
inline bool ImageGeometryIsValid(vtkImageData* image, bool negativeSpacing = false)
{
  const double* o = image->GetOrigin();
  const double* s = image->GetSpacing();
  for (int d = 0; d < 3; ++d)
    if (!std::isfinite(o[d]) || !std::isfinite(s[d]) ||
      !((negativeSpacing ? std::abs(s[d]) : s[d]) > 0.0))
      return false;
  return true;
}

/// The name of the first parameter whose value is NaN or infinite, or nullptr.
inline const char* FirstNonFiniteParameter(
  std::initializer_list<std::pair<const char*, double>> parameters)
{
  for (const auto& [name, value] : parameters)
    if (!std::isfinite(value))
      return name;
  return nullptr;
}
}

#endif

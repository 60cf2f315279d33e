// Checks every pamtk adapter makes of its input before handing it to a core: finite point
// coordinates, image geometry, array values and parameters. As pamtkLabelArrays.h's, each
// returns false and sets `error` to the whole message (naming the point, the array and its
// tuple, or the parameter, and the fix), so that checks chain with && and the adapter's
// vtkErrorMacro(<< error) says it:
//
//   std::string error;
//   if (!pamtk::FinitePoints(input->GetPoints(), error) ||
//     !pamtk::FiniteParameters({ { "Thickness", this->Thickness } }, error))
//   {
//     vtkErrorMacro(<< error);
//     return 0;
//   }
#ifndef pamtkInputChecks_h
#define pamtkInputChecks_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPoints.h"

#include <cmath>
#include <initializer_list>
#include <string>
#include <utility>

namespace pamtk
{
/// False, naming the first point with a NaN or infinite coordinate (no points: true).
inline bool FinitePoints(vtkPoints* points, std::string& error)
{
  if (!points)
    return true;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double x[3];
    points->GetPoint(i, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      error = "Point " + std::to_string(i) + " of the input is not finite (" +
        std::to_string(x[0]) + ", " + std::to_string(x[1]) + ", " + std::to_string(x[2]) +
        "): remove or repair it.";
      return false;
    }
  }
  return true;
}

/// False, naming the first tuple of `array` (a cell or point array the filter reads) with a
/// NaN or infinite component (no array: true).
inline bool FiniteTuples(vtkDataArray* array, std::string& error)
{
  if (!array)
    return true;
  const int nc = array->GetNumberOfComponents();
  for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
    for (int c = 0; c < nc; ++c)
      if (!std::isfinite(array->GetComponent(t, c)))
      {
        error = "Tuple " + std::to_string(t) + " of the array " +
          (array->GetName() ? array->GetName() : "(unnamed)") +
          " is NaN or infinite: give finite values (integers for labels and ids).";
        return false;
      }
  return true;
}

/// False unless the image's origin is finite and its spacing finite and positive (or, with
/// `negativeSpacing`, non-zero: for filters that take its magnitude).
inline bool ValidImageGeometry(
  vtkImageData* image, std::string& error, bool negativeSpacing = false)
{
  const double* o = image->GetOrigin();
  const double* s = image->GetSpacing();
  for (int d = 0; d < 3; ++d)
    if (!std::isfinite(o[d]) || !std::isfinite(s[d]) ||
      !((negativeSpacing ? std::abs(s[d]) : s[d]) > 0.0))
    {
      error = std::string("The image's origin or spacing is NaN, infinite or ") +
        (negativeSpacing ? "zero" : "not positive") +
        ": fix its geometry (vtkImageChangeInformation).";
      return false;
    }
  return true;
}

/// False, naming the first parameter whose value is NaN or infinite.
inline bool FiniteParameters(
  std::initializer_list<std::pair<const char*, double>> parameters, std::string& error)
{
  for (const auto& [name, value] : parameters)
    if (!std::isfinite(value))
    {
      error = std::string("The parameter ") + name + " is NaN or infinite: give a finite value.";
      return false;
    }
  return true;
}
}

#endif

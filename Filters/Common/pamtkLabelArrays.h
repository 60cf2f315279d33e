// The label array of a labeled vtkImageData, shared by the meshing filters: which array, and
// its values as labels 0..255 with an error naming the first voxel that is not one.
#ifndef pamtkLabelArrays_h
#define pamtkLabelArrays_h

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace pamtk
{
namespace labels
{
/// The point array `name` (null or empty, as ParaView passes "none": the active scalars) if it
/// has one component; else null, with `error` saying what to set.
inline vtkDataArray* Find(vtkImageData* image, const char* name, std::string& error)
{
  const bool named = name && *name;
  vtkDataArray* labels =
    named ? image->GetPointData()->GetArray(name) : image->GetPointData()->GetScalars();
  if (labels && labels->GetNumberOfComponents() == 1)
    return labels;
  error = std::string("The input has no one-component label array ") +
    (named ? name : "(active scalars)") + ": set LabelArrayName or the active point scalars.";
  return nullptr;
}

/// The labels as bytes; false, with `error` naming the voxel, if one is not an integer 0..255.
inline bool ToBytes(vtkDataArray* labels, std::vector<std::uint8_t>& out, std::string& error)
{
  const vtkIdType n = labels->GetNumberOfTuples();
  out.resize(std::size_t(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double v = labels->GetComponent(i, 0);
    if (!(v >= 0.0 && v <= 255.0) || v != std::floor(v))
    {
      std::ostringstream message;
      message << "Voxel " << i << " has the label " << v
              << ": labels must be integers 0..255 (cast or relabel the image, e.g. "
                 "vtkImageCast to unsigned char).";
      error = message.str();
      return false;
    }
    out[std::size_t(i)] = static_cast<std::uint8_t>(v);
  }
  return true;
}
}
}

#endif

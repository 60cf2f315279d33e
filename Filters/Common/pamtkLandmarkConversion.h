// Landmarks (Common/Core/Landmark.h) as VTK data: one vertex per landmark with point data Name,
// the second output of vtkReferenceBodySource and vtkICRPPhantomReader.
#ifndef pamtkLandmarkConversion_h
#define pamtkLandmarkConversion_h

#include "Landmark.h"
#include "pamtkFiltersModule.h"

#include <vector>

class vtkPolyData;

namespace pamtk
{
PAMTKFILTERS_EXPORT void WriteLandmarks(
  const std::vector<Landmark>& landmarks, vtkPolyData* output);
}

#endif

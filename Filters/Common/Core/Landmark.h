// A named point (an electrode site, a joint) in a body's frame [mm]: what the reference body and
// the ICRP phantoms find and Filters/Common/pamtkLandmarkConversion.h writes as a vtkPolyData.
#ifndef pamtk_Landmark_h
#define pamtk_Landmark_h

#include <array>
#include <string>

namespace pamtk
{
struct Landmark
{
  std::string Name;
  std::array<double, 3> Position{ 0.0, 0.0, 0.0 };
};
}

#endif

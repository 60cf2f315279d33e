// The parts of a standing body along its axis by the segment proportions of Drillis & Contini
// (1966), as fractions of the stature H from the sole: the borders of the default parts of
// personalization (vtkAnthropometricScaling) and of the Python CLI's demo patient.
#ifndef pamtk_BodyParts_h
#define pamtk_BodyParts_h

#include <array>

namespace pamtk
{
/// Feet | ankle 0.039 | Shanks | knee 0.285 | Thighs | hip 0.530 | Pelvis | iliac crest 0.620 |
/// Trunk | shoulder 0.815 | Neck | chin 0.885 | Head.
constexpr int DefaultBodyPartCount = 7;
constexpr std::array<double, DefaultBodyPartCount + 1> DefaultBodyPartBorders{ 0.0, 0.039, 0.285,
  0.530, 0.620, 0.815, 0.885, 1.0 };
constexpr std::array<const char*, DefaultBodyPartCount> DefaultBodyPartNames{ "Feet", "Shanks",
  "Thighs", "Pelvis", "Trunk", "Neck", "Head" };
}

#endif

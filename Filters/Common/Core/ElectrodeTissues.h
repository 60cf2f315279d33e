// The electrode materials vtkSurfaceLayerExtrusion adds and vtkBioimpedanceSolver knows by name:
// they are not in Gabriel et al.'s tissue table, so their fixed properties live here, once.
#ifndef pamtk_ElectrodeTissues_h
#define pamtk_ElectrodeTissues_h

#include <array>

namespace pamtk
{
struct ElectrodeTissue
{
  const char* Name;
  double Conductivity;         ///< [S/m]
  double RelativePermittivity; ///< eps_r
};

/// An electrolyte gel (1 S/m, eps_r 80, water's) and a metal a thousand times more conductive
/// than the gel (enough for the plate to be equipotential next to tissue, without the
/// conditioning of a true metal's 1e7 S/m).
constexpr ElectrodeTissue ElectrodeGel{ "Electrode Gel", 1.0, 80.0 };
constexpr ElectrodeTissue ElectrodeMetal{ "Electrode Metal", 1e3, 1.0 };
constexpr std::array<ElectrodeTissue, 2> ElectrodeTissues{ ElectrodeGel, ElectrodeMetal };
}

#endif

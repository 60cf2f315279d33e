// P1 finite elements for the bioimpedance problem (the paper's eqs 9.1-9.5), issue 5's second
// piece: div(C grad U) = 0 with complex C per tet, (J, n) = +-I0 / S on the current
// electrodes, no flux elsewhere, U = 0 at the ground vertex. Plain C++, SI units; Eigen's
// sparse LU for now (the COCG + AMG for the body's size is still to come).
#ifndef pamtk_BioimpedanceFEM_h
#define pamtk_BioimpedanceFEM_h

#include <array>
#include <complex>
#include <vector>

namespace pamtk::bioimpedance
{
using Complex = std::complex<double>;

struct ConductorMesh
{
  std::vector<std::array<double, 3>> Points; ///< [m]
  std::vector<std::array<int, 4>> Tets;
  std::vector<Complex> Conductivity; ///< sigma* per tet [S/m]
};

/// An electrode: boundary faces (triangles of point ids) it covers.
using Electrode = std::vector<std::array<int, 3>>;

struct Injection
{
  int Source = 0;       ///< the electrode the current I0 enters by
  int Sink = 1;         ///< the electrode it leaves by
  double Current = 1.0; ///< I0 [A]
  int Ground = -1;      ///< the vertex held at U = 0 (-1: the farthest from both electrodes)
};

struct FieldSolution
{
  std::vector<Complex> Potential;          ///< per point [V]
  std::vector<Complex> ElectrodePotential; ///< each electrode's mean over its surface [V]
  /// The physical current density -C grad U per tet [A/m^2] (the paper's J = C grad U of
  /// (9.5) with (J, n) = +I0 / S on the source is its negative).
  std::vector<std::array<Complex, 3>> Current;
  double RelativeResidual = 0.0; ///< |K U - f| / |f|
};

/// Assembles and solves. Throws std::invalid_argument for an empty mesh, a conductivity that
/// is zero or not finite, a degenerate or inverted tet, fewer than two electrodes, an empty or
/// shared electrode, the same source and sink, or a ground outside the mesh; std::runtime_error
/// when the factorisation fails (a mesh in several pieces).
FieldSolution SolveInjection(
  const ConductorMesh& mesh, const std::vector<Electrode>& electrodes, const Injection& injection);

/// The transfer impedance of a measuring pair: (U+ - U-) / I0 with the electrodes' mean
/// potentials.
Complex TransferImpedance(
  const FieldSolution& solution, int plus, int minus, const Injection& injection);
}

#endif

// P1 finite elements for the bioimpedance problem (the paper's eqs 9.1-9.5): div(C grad U) = 0
// with a complex conductivity C per tet, (J, n) = +-I0 / S on the current electrodes, no flux
// elsewhere, U = 0 at a ground vertex. Plain C++, SI units.
//
// The complex symmetric system K(C) U = f is solved with an algebraic multigrid V-cycle
// (hypre BoomerAMG) of the real SPD matrix K(Re C + |Im C|) as the inner preconditioner (dry
// skin at 50 kHz is almost purely capacitive, sigma 7e-5 S/m, so a preconditioner of Re C
// alone would see it as an insulator): GMRES with PRESB on the real block form when the
// multigrid was built for the solve (KrylovMethod::PresbGmres, for Im C >= 0), else COCG
// (conjugate orthogonal conjugate gradients: CG with the unconjugated bilinear form u^T v).
// ConductorSystem builds the geometry, electrodes and matrix pattern once and keeps the multigrid
// across the solves of a frequency sweep while the conductivities stay close to those it was built
// from (SolverOptions::RebuildSpread), and starts each solve from the Galerkin projection on the
// earlier solutions of the same current pair (and the warm start given), which a sweep of a few
// materials needs only a few iterations from.
//
// Distributed (a ProcessGroup of several MPI ranks): every rank holds the whole mesh, its points
// are split among the ranks (MeshPartition.h), and each rank assembles, stores and iterates on the
// rows of its own points only; hypre's matrices and vectors span the group's communicator and the
// Krylov method's products and sums are the group's, so every rank takes the same iterations and
// ends with the same solution, gathered.
#ifndef pamtk_BioimpedanceFEM_h
#define pamtk_BioimpedanceFEM_h

#include "AlgebraicMultigrid.h"
#include "MeshPartition.h"
#include "TetMesh.h"

#include <array>
#include <cmath>
#include <complex>
#include <memory>
#include <utility>
#include <vector>

namespace pamtk::bioimpedance
{
using Complex = std::complex<double>;
class DistributedRows;
class ProcessGroup;

/// A tet mesh [m] with a conductivity per tet (Materials unused).
struct ConductorMesh : pamtk::TetMesh
{
  std::vector<Complex> Conductivity; ///< sigma* per tet [S/m]
};

using pamtk::FlatTetTolerance; // TetMesh.h
using pamtk::MeasureTet;
using pamtk::TetMeasure;

/// An electrode: boundary faces (triangles of point ids) it covers.
using Electrode = std::vector<std::array<int, 3>>;

/// Transversely isotropic tets (e.g. skeletal muscle): the conductivity tensor
/// C I + (C_l - C) d d^T with C the tet's (transverse) conductivity, C_l its conductivity along
/// the unit fibre direction d. A zero direction leaves the tet isotropic.
struct Fibres
{
  std::vector<std::array<double, 3>> Direction; ///< per tet, unit or zero
  std::vector<Complex> Longitudinal;            ///< C_l per tet [S/m]
};

struct Injection
{
  int Source = 0;       ///< the electrode the current I0 enters by
  int Sink = 1;         ///< the electrode it leaves by
  double Current = 1.0; ///< I0 [A]
};

/// The Krylov iteration of the complex symmetric system K(C) U = f.
enum class KrylovMethod
{
  /// GMRES on the real two-by-two block form [W -T; T W] of K = W + jT preconditioned by
  /// PRESB [W -T; T W + 2T] (Axelsson, Neytcheva & Ahmad 2014), whose two inner solves with
  /// W + T are multigrid V-cycles: for W, T positive semidefinite the preconditioned
  /// spectrum lies in [1/2, 1] whatever the frequency and the tissues, where COCG's spreads
  /// along both the real and the imaginary axis (the capacitive skin). Needs Im C >= 0 in
  /// every tet (passive tissue); otherwise the solve falls back to COCG.
  PresbGmres,
  /// COCG (conjugate orthogonal CG) with the multigrid on the real and imaginary parts.
  Cocg,
};

struct SolverOptions
{
  /// The iteration stops when its residual reaches Tolerance |f|: COCG's recursive residual;
  /// GMRES's estimate, with the residual recomputed from U within 100 x Tolerance |f| or at its
  /// rounding floor eps (| |K| |U| | + |f|) (rounding holds it at about 4e-10 |f| on the
  /// reference body at 50 kHz, 1e-8 |f| at 1 kHz).
  double Tolerance = 1e-10;
  int MaxIterations = 500; ///< more is an error (std::runtime_error)
  KrylovMethod Method = KrylovMethod::PresbGmres;
  int Restart = 60; ///< GMRES restart length (PresbGmres)
  /// The multigrid is rebuilt when the coefficients Re C + |Im C| of the tets have changed by
  /// ratios whose max / min exceeds this since it was built (a sweep over decades of frequency
  /// changes dry skin's |Im C| tenfold per decade), or when a solve took more than twice the
  /// iterations of the first after the build.
  double RebuildSpread = 10.0;
  /// The solutions of earlier solves with the same current pair kept to start the next from
  /// the best combination of them (a Galerkin projection; 0: off).
  int RecycledSolutions = 8;
  /// The multigrid coarsens its first level aggressively from this many unknowns on (see
  /// AlgebraicMultigrid).
  int AggressiveCoarseningRows = 100000;
  /// Whether the solve computes FieldSolution::Current (off: left empty; a sweep needs it at
  /// its field frequency only).
  bool CurrentDensity = true;
};

struct FieldSolution
{
  std::vector<Complex> Potential;          ///< per point [V]
  std::vector<Complex> ElectrodePotential; ///< each electrode's mean over its surface [V]
  /// The physical current density -C grad U per tet [A/m^2] (the paper's J = C grad U of
  /// (9.5) with (J, n) = +I0 / S on the source is its negative).
  std::vector<std::array<Complex, 3>> Current;
  double RelativeResidual = 0.0; ///< |f - K U| / |f| reached (COCG: its recursive residual)
  int Iterations = 0;            ///< Krylov iterations (one preconditioner application each)
  KrylovMethod Method = KrylovMethod::PresbGmres; ///< the method the solve used
  /// |current through the ground vertex| / I0: what the discrete solution fails to conserve
  /// (the sum of the currents in and out of the mesh).
  double GroundCurrent = 0.0;
  double AssemblySeconds = 0.0;
  double PreconditionerSeconds = 0.0; ///< 0 when the multigrid of an earlier solve was reused
  double SolveSeconds = 0.0;
};

/// A mesh with its electrodes, ready for solves at any conductivity and current pair.
class ConductorSystem
{
public:
  /// Checks and prepares. Throws std::invalid_argument for an empty mesh, a point id outside
  /// the mesh, an inverted tet or a flat one (MeasureTet), fewer than two electrodes, an empty
  /// electrode, electrodes sharing a vertex, a mesh in several pieces, or a ground outside the
  /// mesh. ground < 0: the vertex farthest from its nearest electrode.
  ///
  /// contactImpedance: empty for the paper's model (the current density +-I0 / S imposed on
  /// the current electrodes, the others ideal voltmeters over their surface), or one contact
  /// impedance z_e [ohm m^2] > 0 per electrode for the complete electrode model (Somersalo,
  /// Cheney & Isaacson 1992, as EIDORS): each electrode is a conductor at potential V_e with
  /// U + z_e (J, n) = V_e under it and the net current I_e through it, V_e unknowns of the
  /// system; the measured potential of an electrode is its V_e.
  ///
  /// group: the ranks solving together, each given the same mesh (see above; null: this process
  /// alone). Construction and every Solve are then collective on the group, and every rank
  /// throws the same errors. partition: how the points are split among the group's ranks.
  ConductorSystem(std::vector<std::array<double, 3>> points, std::vector<std::array<int, 4>> tets,
    std::vector<Electrode> electrodes, int ground = -1, std::vector<double> contactImpedance = {},
    std::shared_ptr<const ProcessGroup> group = {},
    PartitionMethod partition = PartitionMethod::CoordinateBisection);
  ~ConductorSystem();

  /// Solves for one conductivity per tet and one current pair, from `initial` when given (a
  /// warm start, e.g. the previous frequency's potential). Throws std::invalid_argument for a
  /// conductivity that is zero or not finite or a bad pair, std::runtime_error when the Krylov
  /// iteration does not reach the tolerance.
  /// `fibres` (optional) makes tets anisotropic.
  FieldSolution Solve(const std::vector<Complex>& conductivity, const Injection& injection,
    const SolverOptions& options = {}, const std::vector<Complex>* initial = nullptr,
    const Fibres* fibres = nullptr);

  int Ground() const { return this->GroundVertex; }
  int NumberOfElectrodes() const { return int(this->Electrodes.size()); }
  double ElectrodeArea(int e) const { return this->Area[std::size_t(e)]; }
  int PreconditionerBuilds() const { return this->Builds; }

private:
  struct Weight
  {
    int Vertex;
    double Share; ///< the vertex's part of the electrode's surface
  };
  void Assemble(const std::vector<Complex>& c, const Fibres* fibres, std::vector<Complex>& k,
    std::vector<double>* kReal);
  int Slot(int row, int column) const;

  std::vector<std::array<double, 3>> Points;
  std::vector<std::array<int, 4>> Tets;
  std::vector<Electrode> Electrodes;
  std::vector<double> Area;
  std::vector<std::vector<Weight>> Weights;
  std::vector<int> GroundTets;
  std::shared_ptr<const ProcessGroup> Group;
  std::unique_ptr<DistributedRows> Layout; ///< the ranks' rows of K
  std::vector<int> Permutation;    ///< point -> its global row (each part along a Hilbert curve)
  std::vector<int> OwnedPoints;    ///< the points of the rank's rows, in row order
  std::vector<int> LocalIndex;     ///< point -> local index (own rows, then ghosts; -1: neither)
  std::vector<int> ElectrodeIndex; ///< complete electrode model: electrode -> local index
  std::vector<int> LocalTets;      ///< the tets with a point of the rank's rows
  std::vector<std::array<double, 10>> Local; ///< V grad(phi_a) . grad(phi_b), a <= b, per local tet
  std::vector<std::complex<double>> LocalConductivity; ///< per local tet, the assembly's workspace
  std::vector<int> TetStart, TetOfVertex; ///< own point -> 4 x local tet + its place in the tet
  std::vector<int> Slots;        ///< per TetOfVertex entry, the 4 entries of K its row gets
  std::vector<double> BuiltFrom; ///< Re C + |Im C| the multigrid was built from, per local tet
  std::vector<double> Contact;   ///< z_e [ohm m^2]; empty: no electrode unknowns
  std::vector<std::vector<Complex>> Basis; ///< earlier solutions, orthonormal
  std::pair<int, int> BasisPair{ -1, -1 }; ///< their current pair
  int GroundVertex = -1;
  CsrMatrix<double> Pattern; ///< structure of the rank's rows of K (local columns; values unused)
  std::unique_ptr<AlgebraicMultigrid> Multigrid;
  int Builds = 0;
  /// The iterations of the first solve by BaselineMethod on the current multigrid (the
  /// rebuild rule compares later solves by the same method with it).
  int BaselineIterations = 0;
  KrylovMethod BaselineMethod = KrylovMethod::Cocg;
  bool Fresh = false;
};

/// One solve with the default options (a convenience for a single frequency and pair).
FieldSolution SolveInjection(const ConductorMesh& mesh, const std::vector<Electrode>& electrodes,
  const Injection& injection, int ground = -1);

/// The transfer impedance of a measuring pair: (U+ - U-) / I0 with the electrodes' mean
/// potentials.
Complex TransferImpedance(
  const FieldSolution& solution, int plus, int minus, const Injection& injection);
}

#endif

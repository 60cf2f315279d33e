// A bioimpedance measurement from a labeled tet mesh to its impedance table (the paper's Sect.
// 9.2, the steps vtkBioimpedanceSolver runs): electrodes from marked tets or selected faces,
// each material's properties (Gabriel's Cole-Cole by tissue name, the electrode tissues, or
// the user's fixed values), contact impedances, then the sweep over frequencies on one
// ConductorSystem with its warm starts. Plain C++, SI units; bad input throws
// std::invalid_argument with a whole sentence naming the problem and the fix.
#ifndef pamtk_ImpedanceSweep_h
#define pamtk_ImpedanceSweep_h

#include "BioimpedanceFEM.h"
#include "TissueProperties.h"

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace pamtk::bioimpedance
{
/// The highest frequency accepted [Hz]: Gabriel et al.'s Cole-Cole fits span 10 Hz .. 20 GHz;
/// 100 GHz leaves room for a sweep's end without inventing tissue properties far beyond it.
constexpr double MaximumFrequency = 100e9;

/// A material's properties: Cole-Cole (a tissue) or fixed (sigma, eps_r) values.
struct MaterialProperty
{
  bool Fixed = false;
  double Sigma = 0.0; ///< [S/m] (Fixed)
  double EpsR = 0.0;  ///< relative permittivity (Fixed)
  ColeCole Tissue;
  Complex At(double frequency) const;
};

/// A user's frequency-independent values for one label (a row of the material table).
struct FixedMaterial
{
  int Label = 0;
  double Conductivity = 0.0;
  double RelativePermittivity = 0.0;
};

/// The properties of each of `labels`: the user's rows first, then the tissue named for the
/// label (tissueNames[label]: Gabriel's table or an electrode tissue). Throws for a user row
/// with non-finite or negative values (or both zero) and for labels left without properties.
std::map<int, MaterialProperty> ResolveMaterials(const std::vector<int>& labels,
  const std::vector<std::string>& tissueNames, const std::vector<FixedMaterial>& user = {});

/// The boundary faces (faces of one tet only) of the tets of each electrode
/// (electrodeOfTet[t] = its electrode, < 0: none).
std::vector<Electrode> ElectrodeSurfaces(const std::vector<std::array<int, 4>>& tets,
  const std::vector<int>& electrodeOfTet, std::size_t points);

/// Electrodes from selected faces (point ids, electrode id; ids < 0 skipped): throws when a face
/// is not a boundary face of the mesh.
std::vector<Electrode> ElectrodesOfFaces(const std::vector<std::array<int, 4>>& tets,
  std::size_t points, const std::vector<std::pair<std::array<int, 3>, int>>& faces);

/// Each electrode's contact impedance [ohm m^2]: `common` for all, then the given ones; empty
/// (the paper's model) when common <= 0 and none is given. Throws for an electrode that does not
/// exist or an impedance that is not > 0.
std::vector<double> ContactImpedances(
  int electrodes, double common, const std::vector<std::pair<int, double>>& perElectrode);

struct SweepOptions
{
  std::vector<double> Frequencies;        ///< [Hz], each in (0, MaximumFrequency]
  Injection Current;                      ///< the current pair and I0
  std::vector<std::pair<int, int>> Pairs; ///< measuring pairs; empty: the current pair
  SolverOptions Solver;
  int FieldFrequency = 0;                    ///< the frequency whose fields are kept
  std::map<int, double> Anisotropy;          ///< label -> longitudinal / transverse ratio
  std::vector<std::array<double, 3>> Fibres; ///< per tet (needed with Anisotropy)
  int Ground = -1;                           ///< the ground vertex (< 0: automatic)
  std::vector<double> Contact;               ///< ContactImpedances(...)
  /// The MPI ranks solving each frequency together, each with the same mesh and options (the
  /// distributed ConductorSystem; null: this process alone). RunSweep is then collective on them.
  std::shared_ptr<const ProcessGroup> Group;
  PartitionMethod Partition = PartitionMethod::CoordinateBisection; ///< the points among its ranks
};

struct FrequencyResult
{
  double Frequency = 0.0;
  std::vector<Complex> Impedance; ///< per measuring pair [ohm]
  int Iterations = 0;
  KrylovMethod Method = KrylovMethod::PresbGmres;
  double Residual = 0.0, GroundCurrent = 0.0;
  double AssemblySeconds = 0.0, PreconditionerSeconds = 0.0, SolveSeconds = 0.0;
};

struct SweepResult
{
  std::vector<std::pair<int, int>> Pairs; ///< the measuring pairs the rows hold
  std::vector<FrequencyResult> Rows;      ///< in the order of the frequencies
  FieldSolution Field;                    ///< at FieldFrequency
  std::vector<Complex> FieldConductivity; ///< per tet at FieldFrequency
  int Ground = -1;
  std::vector<double> ElectrodeArea; ///< [m^2]
  double SetupSeconds = 0.0;         ///< the ConductorSystem's construction
};

/// Checks the frequencies and pairs, builds the system once and solves each frequency from the
/// previous ones' potentials (the line in log f through the last two); progress(fraction)
/// after the set-up and after each frequency. `mesh`: points [m], positively oriented tets,
/// Materials; `materials`: every label's (ResolveMaterials). Throws std::invalid_argument for bad
/// input (naming it) and std::runtime_error, prefixed by the frequency, when a solve fails.
/// The mesh's points and tets become the solver's (a caller done with its mesh moves it in:
/// on the paper body 72 MB per rank not copied).
SweepResult RunSweep(TetMesh mesh, const std::vector<Electrode>& electrodes,
  const std::map<int, MaterialProperty>& materials, const SweepOptions& options,
  const std::function<void(double)>& progress = {});
}

#endif

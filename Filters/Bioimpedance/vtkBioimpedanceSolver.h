/**
 * @class   vtkBioimpedanceSolver
 * @brief   complex P1 finite elements for bioimpedance on a tetrahedral body mesh (Sect. 9.2)
 *
 * Solves the paper's eqs 9.1-9.5: div(C grad U) = 0 in the mesh with the complex conductivity
 * C = sigma + j omega eps0 eps_r of each material, (J, n) = +-I0 / S on the source and sink
 * electrodes, no flux through the rest of the boundary, U = 0 at one vertex (the ground), with
 * conventional P1 (piecewise linear) elements on tetrahedra; SI units inside (LengthUnit
 * converts the mesh, default 1e-3 m per unit: millimetres).
 *
 * Input 0: a vtkUnstructuredGrid of tetrahedra with cell data `Material` (int label) and
 * `ElectrodeId` (k >= 0 on the cells of electrode k, -1 elsewhere), as
 * vtkLabelImageTetrahedralMesher -> vtkSurfaceLayerExtrusion write them. Electrode k's contact
 * surface is the boundary faces of its cells (for vtkSurfaceLayerExtrusion's electrodes: the
 * metal's outer face and the rims of the gel and metal). Or input 2 (optional), a face
 * selection: a vtkPolyData or vtkUnstructuredGrid of triangles on the mesh's boundary (e.g.
 * cells picked on vtkDataSetSurfaceFilter's output) with cell data ElectrodeId, matched to the
 * mesh's points by position; it replaces the cells' ElectrodeId (which is then not needed).
 *
 * Material properties, per frequency: by tissue name (field data `TissueNames`, a string array
 * indexed by label) from Gabriel, Lau & Gabriel's (1996) four-pole Cole-Cole model (the shipped
 * table Filters/Bioimpedance/Data/gabriel1996_colecole.tsv, compiled in); or user values from
 * input 1 (optional vtkTable with columns `Material`, `Conductivity` [S/m] and
 * `RelativePermittivity`, frequency-independent), which take precedence. Built in for the
 * electrode materials of vtkSurfaceLayerExtrusion: "Electrode Gel" sigma 1 S/m, eps_r 80 (an
 * electrolyte gel) and "Electrode Metal" sigma 1e3 S/m, eps_r 1 (a conductor a thousand times
 * better than any tissue, so the plate is close to equipotential; a metal's true 1e7 S/m would
 * only make the system stiffer). A material with no properties is an error. Optionally
 * anisotropic materials along cell data FibreDirection (SetMaterialAnisotropy).
 *
 * Frequencies: AddFrequency (a list is a sweep; default 50 kHz; 0 < f <= 100 GHz). The current I0
 * (Current, default 1 mA) enters by SourceElectrode and leaves by SinkElectrode;
 * AddMeasuringPair(plus, minus) adds voltage pairs (none: the current pair itself). Z = (U+ - U-) /
 * I0 with U+- the mean potential over each electrode's surface (weighted as the current is spread,
 * so the measurement is reciprocal).
 *
 * Solver: an algebraic multigrid V-cycle (hypre BoomerAMG) of the real SPD matrix
 * K(Re C + |Im C|) (dry skin is almost purely capacitive at 50 kHz, so Re C alone would see it
 * as an insulator), built once and reused across the frequencies of a sweep (rebuilt when the
 * coefficients Re C + |Im C| have spread tenfold since, or the iterations double), preconditions
 * the Krylov iteration. SolverMethod PRESB_GMRES (default): GMRES on the real block form
 * [W -T; T W] of K = W + jT with the PRESB preconditioner [W -T; T W + 2T] (Axelsson et al.
 * 2014; two V-cycles of W + T per iteration), whose spectrum lies in [1/2, 1] for any tissues;
 * it is used when the multigrid was built for the frequency and Im C >= 0 everywhere (passive
 * tissue), and COCG (the multigrid on the real and imaginary parts) otherwise, a reused
 * multigrid included (COCG's iterations grow less with it). SolverMethod COCG: always COCG.
 * Each frequency starts from the Galerkin projection on the earlier frequencies' potentials
 * and the line through the last two in log f. Tolerance (relative residual, default 1e-10)
 * and MaxIterations (default 500) are properties; not converging is an error. Optionally the
 * complete electrode model with contact impedances (ContactImpedance).
 *
 * MPI: under `mpirun -np N` (or pvbatch on N ranks) every rank must run the filter, and the
 * ranks solve each frequency together: every rank holds the whole mesh, METIS splits its points
 * among the ranks, each rank assembles and iterates on the rows of its points, hypre's
 * multigrid and the Krylov method run across the ranks, and every rank ends with the same
 * table and fields (Z as the serial solve's within its tolerance). The whole mesh on each rank
 * is either read by each (`mpirun -np N python3 -m pamtk bioimpedance MESH.vtu`) or gathered from
 * pvbatch's pieces (merged by the point data's global ids, else by position; ghost cells left
 * out), and then output 0 is this rank's piece with its points' and cells' fields; the face
 * selection (input 2) and GroundPointId then refer to the whole mesh. FrequencyGroups splits the
 * ranks into groups, each solving its own frequencies; Distributed off makes each rank solve
 * alone. An error on any rank before the solve (a rank's piece without cells, ...) is every
 * rank's, prefixed with the rank, and no rank is left waiting.
 *
 * Output 0: the input mesh with point data `Potential` (2 components: real, imaginary) [V] and
 * `PotentialMagnitude`; cell data `CurrentDensity` (the real, in-phase part of J = -C grad U,
 * a vector for streamlines) [A/m^2], `CurrentDensityImaginary`, `CurrentDensityMagnitude`
 * (|J| of the complex vector) and `Conductivity` (2 components) [S/m], all at the frequency
 * FieldFrequencyIndex (default 0); field data, per frequency f and measuring pair p (tuple
 * f * pairs + p): `Impedance` (R, X) [ohm], `ImpedanceMagnitude`, `ImpedancePhase` [deg];
 * `Frequency` [Hz], `MeasuringPairs` (plus, minus), and per frequency `SolverIterations`,
 * `SolverMethod` (0 PRESB_GMRES, 1 COCG), `SolverResidual`, `GroundCurrent` (current through the
 * ground / I0: what the discrete solution fails to conserve), `AssemblySeconds`,
 * `PreconditionerSeconds`, `SolveSeconds`; `SystemSetupSeconds` (checks, electrodes, matrix
 * pattern: once per run), `GroundPointId`, `ElectrodeArea` [m^2], `Units`. Output 1: a vtkTable
 * with one row per frequency and pair: Frequency, Plus, Minus, R, X, ImpedanceMagnitude, Phase (the
 * data of a Cole plot).
 *
 * Bad input (no tets or other cells, no Material, no ElectrodeId or fewer than two electrodes,
 * an electrode without boundary faces, electrodes sharing vertices, a material without
 * properties, a non-finite point or property, a mesh in several pieces, a pair out of range, a
 * non-positive frequency, not converging) gives an error naming it, and RequestData returns 0.
 *
 * @sa vtkSurfaceLayerExtrusion vtkLabelImageTetrahedralMesher vtkAssignTissueNames
 */
#ifndef vtkBioimpedanceSolver_h
#define vtkBioimpedanceSolver_h

#include "pamtkFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

#include <utility>
#include <vector>

class vtkTable;

class PAMTKFILTERS_EXPORT vtkBioimpedanceSolver : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkBioimpedanceSolver* New();
  vtkTypeMacro(vtkBioimpedanceSolver, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Metres per mesh unit. Default 1e-3 (millimetres). */
  vtkSetClampMacro(LengthUnit, double, 1e-12, 1e12);
  vtkGetMacro(LengthUnit, double);
  ///@}
  ///@{
  /** The frequencies [Hz] solved, in order. Default: 50 kHz alone. */
  void AddFrequency(double hertz);
  void RemoveAllFrequencies();
  /** Shorthand for RemoveAllFrequencies() then AddFrequency(hertz) (a ParaView property). */
  void SetFrequency(double hertz);
  int GetNumberOfFrequencies() const { return int(this->Frequencies.size()); }
  double GetFrequency(int i) const { return this->Frequencies.at(std::size_t(i)); }
  ///@}
  ///@{
  /** The current pair: I0 enters by SourceElectrode (default 0) and leaves by SinkElectrode
   * (default 1). */
  vtkSetMacro(SourceElectrode, int);
  vtkGetMacro(SourceElectrode, int);
  vtkSetMacro(SinkElectrode, int);
  vtkGetMacro(SinkElectrode, int);
  ///@}
  ///@{
  /** I0 [A]. Default 1e-3 (1 mA; whole-body analysers inject about 0.8 mA). */
  vtkSetMacro(Current, double);
  vtkGetMacro(Current, double);
  ///@}
  ///@{
  /** Voltage pairs measured: Z = (U_plus - U_minus) / I0. None: the current pair. */
  void AddMeasuringPair(int plus, int minus);
  void RemoveAllMeasuringPairs();
  int GetNumberOfMeasuringPairs() const { return int(this->Pairs.size() / 2); }
  ///@}
  ///@{
  /**
   * Complete electrode model (beyond the paper; Somersalo, Cheney & Isaacson 1992, as EIDORS):
   * with a contact impedance z_e [ohm m^2] > 0 each electrode is a conductor at potential V_e,
   * U + z_e (J, n) = V_e under it, the net current I0 through the current pair; Z uses the
   * V_e. ContactImpedance applies to every electrode (default 0: off, the paper's imposed
   * current density); SetElectrodeContactImpedance(e, z) overrides one electrode.
   */
  vtkSetClampMacro(ContactImpedance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ContactImpedance, double);
  void SetElectrodeContactImpedance(int electrode, double z);
  void RemoveAllElectrodeContactImpedances();
  ///@}
  ///@{
  /**
   * Anisotropic materials (e.g. skeletal muscle, which conducts better along its fibres): the
   * material's conductivity (Gabriel's or the table's) is taken across the fibres and `ratio`
   * times it along them, the fibres given per cell by cell data `FibreDirection` (3
   * components, normalised here; zero: isotropic). Default: every material isotropic.
   */
  void SetMaterialAnisotropy(int material, double ratio);
  void RemoveAllMaterialAnisotropies();
  ///@}
  ///@{
  /**
   * The shipped tissue values (Gabriel et al. 1996's four-pole Cole-Cole model, the table the
   * solver uses for materials without user values): a tissue's conductivity [S/m] and relative
   * permittivity at a frequency [Hz] > 0, by its name in the table (e.g. "Muscle"); NaN for a
   * name the table does not hold or a frequency that is not positive. For user tables built
   * from the shipped values (e.g. one tissue replaced, the others as shipped).
   */
  static double GetTissueConductivity(const char* tissue, double frequency);
  static double GetTissueRelativePermittivity(const char* tissue, double frequency);
  ///@}
  ///@{
  /** The point held at U = 0; < 0 (default): the vertex farthest from its nearest electrode. */
  vtkSetMacro(GroundPointId, vtkIdType);
  vtkGetMacro(GroundPointId, vtkIdType);
  ///@}
  ///@{
  /** The Krylov method (PRESB_GMRES, default, or COCG; see above). */
  enum SolverMethods
  {
    PRESB_GMRES = 0,
    COCG = 1
  };
  vtkSetClampMacro(SolverMethod, int, PRESB_GMRES, COCG);
  vtkGetMacro(SolverMethod, int);
  ///@}
  ///@{
  /** The relative residual tolerance (default 1e-10: the iteration's own residual estimate;
   * the recomputed |f - K U| / |f| is reported and accepted within 100x of it or at the
   * rounding floor eps (| |K| |U| | + |f|) / |f|, rounding bounding it at about 4e-10 on the
   * reference body at 50 kHz and 1e-8 at 1 kHz) and the iteration limit (default 500). */
  vtkSetClampMacro(Tolerance, double, 1e-16, 1e-2);
  vtkGetMacro(Tolerance, double);
  vtkSetClampMacro(MaxIterations, int, 1, 100000);
  vtkGetMacro(MaxIterations, int);
  ///@}
  ///@{
  /** The frequency (index into the list) whose fields go to the point and cell data. Default
   * 0. */
  vtkSetClampMacro(FieldFrequencyIndex, int, 0, VTK_INT_MAX);
  vtkGetMacro(FieldFrequencyIndex, int);
  ///@}
  ///@{
  /**
   * Under MPI (`mpirun -np N ...`), the ranks split into this many groups of N / groups ranks,
   * each group solving its contiguous block of the frequencies, each frequency distributed over
   * the group's ranks (see "MPI" above); the impedance table and FieldFrequencyIndex's fields
   * are then the same on every rank (gathered in frequency order; Z as the serial sweep's within
   * its tolerance). Default 1: every frequency solved by all the ranks together. It must divide
   * N and be at most the number of frequencies; one rank: the serial sweep. Each block starts
   * cold (its own multigrid and warm starts).
   */
  vtkSetClampMacro(FrequencyGroups, int, 1, VTK_INT_MAX);
  vtkGetMacro(FrequencyGroups, int);
  ///@}
  ///@{
  /**
   * Under MPI, whether the ranks solve together (default on; see "MPI" above). Off: every rank
   * solves its own input alone, as in a serial program (e.g. different bodies on different
   * ranks of an mpi4py job); FrequencyGroups is then unused.
   */
  vtkSetMacro(Distributed, bool);
  vtkGetMacro(Distributed, bool);
  vtkBooleanMacro(Distributed, bool);
  ///@}
  ///@{
  /**
   * How the mesh's points are split among the ranks of a distributed solve: COORDINATE_BISECTION
   * (default; recursive halving across the longest extent, 0.015 s on the paper-density body)
   * or METIS (METIS 5.1's k-way partition of the nodal graph: 39% fewer tets across 2 ranks,
   * 2.0 s there). See Benchmarks/README.md.
   */
  enum PartitionMethods
  {
    COORDINATE_BISECTION = 0,
    METIS = 1
  };
  vtkSetClampMacro(PartitionMethod, int, COORDINATE_BISECTION, METIS);
  vtkGetMacro(PartitionMethod, int);
  ///@}
  /** User material properties: shorthand for SetInputConnection(1, ...). */
  void SetMaterialPropertiesConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(1, output);
  }
  /** Electrodes as a face selection: shorthand for SetInputConnection(2, ...). */
  void SetElectrodeFacesConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(2, output);
  }
  /** The impedance table (output 1). */
  vtkTable* GetImpedanceTable();

protected:
  vtkBioimpedanceSolver();
  ~vtkBioimpedanceSolver() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double LengthUnit = 1e-3;
  std::vector<double> Frequencies{ 50e3 };
  int SourceElectrode = 0;
  int SinkElectrode = 1;
  double Current = 1e-3;
  std::vector<int> Pairs; // plus, minus per pair
  vtkIdType GroundPointId = -1;
  double ContactImpedance = 0.0;
  std::vector<std::pair<int, double>> ElectrodeContact;
  std::vector<std::pair<int, double>> Anisotropy; // material, longitudinal / transverse
  double Tolerance = 1e-10;
  int MaxIterations = 500;
  int SolverMethod = PRESB_GMRES;
  int FieldFrequencyIndex = 0;
  int FrequencyGroups = 1;
  bool Distributed = true;
  int PartitionMethod = COORDINATE_BISECTION;

private:
  vtkBioimpedanceSolver(const vtkBioimpedanceSolver&) = delete;
  void operator=(const vtkBioimpedanceSolver&) = delete;
};

#endif

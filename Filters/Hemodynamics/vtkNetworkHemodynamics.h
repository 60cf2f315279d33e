/**
 * @class   vtkNetworkHemodynamics
 * @brief   1D blood flow on a vascular graph (Sect. 9.2 of the paper, eqs 9.6-9.12)
 *
 * Input 0: a vascular graph or its 1D mesh (vtkCenterlineGraphBuilder port 0 or
 * vtkCenterlineGraphMesher): one polyline per vessel, oriented in the flow direction, graph
 * nodes shared point ids. Geometry in input units, converted with LengthUnit (default 1e-3 m
 * per unit); everything inside and every output array is SI.
 * Input 1 (optional): a vtkTable of the inlet flow over one cardiac cycle, columns
 * InletTimeArrayName [s] and InletFlowArrayName [m^3/s]; without it a constant InletFlow.
 * The table's times increase, start at t >= 0 and span at most CardiacPeriod (a table from 0
 * to T, or one whose last sample precedes T: it is interpolated from the last sample back to
 * the first across the period's end). Negative times or a longer span are errors naming the
 * figures (the samples past t0 + T would otherwise be dropped silently).
 *
 * Model, per vessel k: mass dS/dt + d(S u)/dx = 0 (9.6); momentum du/dt + d(u^2/2 + p/rho)/dx =
 * f_fr (9.7); friction the paper's f_fr = -(4 pi nu u / (S S~))(S~ + 1/S~) (9.8) or the velocity
 * profile law -2 (gamma + 2) pi nu u / S; wall law the paper's p - p* = rho c_k^2 f(S~) (9.11,
 * 9.12) or the beta law p = p_ext + beta (sqrt(S~) - 1). Junctions: (9.9) p_k - p_node =
 * eps_k R_k S_k u_k and (9.10) sum eps_k S_k u_k = 0 with the compatibility condition of each
 * vessel's outgoing characteristic, solved by Newton; JunctionPressure TOTAL_PRESSURE matches
 * p_k + rho u_k^2 / 2 instead of p_k. Time stepping (TimeScheme): for a graph by default the
 * explicit hybrid scheme of pamtk::hemo::NetworkSolver (second-order Lax-Wendroff where smooth,
 * first-order monotone where it would create a new extremum), dt from the CFL condition; or the
 * implicit box scheme (pamtk::hemo::ImplicitNetworkScheme) at ImplicitTimeStep.
 *
 * Vessel parameters from the input's cell data, each optional:
 * - `Length` [input units] (else the polyline's arc length);
 * - `ReferenceRadius` [input units], else `MeanRadius` (vtkCenterlineGraphBuilder's): S0;
 * - `WaveSpeed` [m/s]: c_k; else from `YoungModulus` E [Pa] and `WallThickness` h [input units]
 *   by Moens-Korteweg, c_k = sqrt(E h / (2 rho r)); else DefaultWaveSpeed. For the beta law
 *   `Beta` [Pa] (else beta = 2 rho c_k^2, so that both laws share c at S~ = 1);
 * - `StenosisDiameterFactor` (S0 x factor^2) and `StenosisResistanceFactor` (f_fr x factor):
 *   the paper's stenosis is 0.4 and 3. A narrowed vessel (factor < 1) also loses, at its
 *   distal end, the expansion loss of Young and Tsai (J. Biomech. 6, 1973),
 *   Kt rho / 2 (1 / S_s - 1 / S_0)^2 |Q| Q with S_s, S_0 the narrowed and normal areas and Kt
 *   `StenosisExpansionCoefficient` (default 1.52; 0 turns it off): added to R_k^l Q in (9.9)
 *   at a junction, to R1 Q at a resistance or Windkessel outlet;
 * - `StartResistance`, `EndResistance` [Pa s/m^3]: R_k^l of (9.9) at each end (default 0).
 * Inlets are the nodes of degree 1 where a vessel starts (a flow, velocity or pressure per
 * InletQuantity), outlets where one ends. Outlets: a resistance to VenousPressure
 * (OutletResistance), a three-element Windkessel (R1, C, R2) or a reflection coefficient, per
 * OutletModel; point arrays `OutletResistance`, `WindkesselR1`, `WindkesselR2`, `WindkesselC`,
 * `ReflectionCoefficient` on the node points override the defaults per outlet.
 *
 * The simulation runs cardiac cycles of CardiacPeriod (an inlet table repeats with it) until the
 * largest cycle-to-cycle change of a vessel's mid-point pressure is below
 * ConvergenceTolerance x its pulse pressure, at most MaximumCycles; not converging is an error
 * that names the worst vessel and the change reached.
 *
 * Output 0: the input geometry with point data `Pressure` [Pa], `Velocity` [m/s], `Area` [m^2],
 * `Flow` [m^3/s] at one of NumberOfTimeSteps times of the last cycle (temporal pipeline:
 * TIME_STEPS are the times within the cycle, 0 <= t < T). Values along each vessel are
 * interpolated in arc length from its uniform computational nodes (CellSize); at a shared node
 * point the values are those of the lowest-numbered vessel ending or starting there. Field data:
 * per vessel `PeakVelocity`, `MeanVelocity`, `PeakFlow`, `MeanFlow`, `PeakPressure`,
 * `MeanPressure` at the vessel's mid-point over every time step of the last cycle; `CyclesRun`,
 * `ConvergenceNorm`, `WorstConvergenceVessel`, `InflowVolume`, `OutflowVolume` over the last cycle;
 * `Units`. Output 1: a vtkTable of the last cycle at the vessels' mid-points: `Time`, then
 * `Pressure_<k>`, `Velocity_<k>`, `Flow_<k>` per vessel k.
 *
 * **An svOneDSolver deck instead of a graph** (DeckFileName): SimVascular's 1D input deck
 * (pamtk::hemo::svoned: MODEL, NODE, JOINT, JOINTINLET/OUTLET, SEGMENT, DATATABLE, MATERIAL
 * OLUFSEN or LINEAR, SOLVEROPTIONS, OUTPUT; CGS units) defines the whole model and the run;
 * input 0 is then not needed and the filter's model settings are not used. The network: a
 * vessel per SEGMENT with the deck's elements as cells, a static-pressure junction per JOINT,
 * Olufsen's wall p = p_ref + (4/3) Eh/r0 (1 - sqrt(S0/S)) with r0 linear along the segment, the
 * friction and momentum flux (1 + 1/(n + 1)) Q^2/S of the material's velocity profile of
 * exponent n; inlet FLOW or PRESSURE_WAVE (the table repeats
 * with its last time), outlets RESISTANCE (R, Pd), RCR (Rp, C, Rd, Pd), CORONARY (Ra, Ram, Ca,
 * Cim, Rv, then the intramyocardial pressure over time; its Pv is not used, as in svOneDSolver),
 * PRESSURE; Young and Tsai's STENOSIS. The run starts at the reference pressure with the segments'
 * initial flows and goes to the deck's dt x steps (or, with DeckUntilPeriodic, on in whole cycles
 * until periodic), the state saved every dt x saveIncrement; a steady deck (constant inlet) goes on
 * until steady. By default (TimeScheme AUTOMATIC) a deck runs the implicit box scheme at the
 * deck's own dt, as svOneDSolver does. What pamtk's model lacks (the BRANCH_*
 * minor losses, time-varying outlet values, materials of different blood) is an error naming
 * the card, its line and the keyword. Outputs: 0 the segments as polylines through their nodes (the
 * NODE cards' positions, cm -> m; one point per JOINT) at the last cycle's saved times
 * (TIME_STEPS; a steady deck: its final time), field data as for a graph plus `SegmentName` and
 * `SegmentEndStatistics` (per segment 12 components: inlet then outlet pressure mean, min, max
 * [Pa] and flow mean, min, max [m^3/s] over the last cycle's saved samples, a steady deck's
 * final state); 1 every saved sample: `Time`, then `<segment>_inlet_Pressure`, `_inlet_Flow`,
 * `_outlet_Pressure`, `_outlet_Flow` per segment.
 *
 * **A graph as a deck** (DeckOutputFileName, graph input): the network built from the graph is
 * also written as an svOneDSolver deck (dt DeckTimeStep, CardiacPeriod x MaximumCycles
 * simulated), so that svOneDSolver runs it. With WallLaw OLUFSEN and PROFILE_FRICTION the deck
 * is the same model (read back, it gives the same result); other walls are written as Olufsen's
 * with the same wave speed at the reference area, with a warning. Reflection outlets, inlet
 * velocities and junction resistances have no svOneDSolver card: errors.
 *
 * Bad input (no lines, non-positive or NaN radius or length, c <= 0, no inlet, a connected
 * part of the network without an inlet (its vessels are named), a bad inlet table) and failures
 * (negative area, Newton failure at a junction, no convergence) give an error naming the vessel or
 * node and the time, and RequestData returns 0.
 *
 * @sa vtkCenterlineGraphBuilder vtkCenterlineGraphMesher
 */
#ifndef vtkNetworkHemodynamics_h
#define vtkNetworkHemodynamics_h

#include "pamtkFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>
#include <vector>

class vtkDataArray;
class vtkTable;
namespace pamtk
{
namespace hemo
{
struct GraphNetworkOptions;
struct GraphVessel;
struct SolverOptions;
struct VesselState;
}
}

class PAMTKFILTERS_EXPORT vtkNetworkHemodynamics : public vtkPolyDataAlgorithm
{
public:
  static vtkNetworkHemodynamics* New();
  vtkTypeMacro(vtkNetworkHemodynamics, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum WallLaws
  {
    EXP_LN = 0, ///< the paper's (9.11, 9.12)
    BETA = 1,   ///< p = p_ext + beta (sqrt(S/S0) - 1)
    OLUFSEN = 2 ///< p = p_ref + E (1 - sqrt(S0/S)), E = 2 rho c_k^2 (or `Beta`): svOneDSolver's
  };
  enum FrictionModels
  {
    PAPER_FRICTION = 0,  ///< (9.8)
    PROFILE_FRICTION = 1 ///< -2 (gamma + 2) pi nu u / S
  };
  enum OutletModels
  {
    RESISTANCE = 0,
    WINDKESSEL = 1,
    REFLECTION = 2 ///< a reflection coefficient (linearised about VenousPressure)
  };
  enum JunctionPressures
  {
    STATIC_PRESSURE = 0, ///< the paper's (9.9): p_k - p_node = eps_k R_k S_k u_k
    TOTAL_PRESSURE = 1   ///< p_k + rho u_k^2 / 2 in (9.9) (Bernoulli across the junction)
  };
  enum InletQuantities
  {
    FLOW = 0,     ///< [m^3/s]
    VELOCITY = 1, ///< [m/s]
    PRESSURE = 2  ///< [Pa]
  };

  ///@{
  ///@{
  /**
   * An svOneDSolver deck (.in) to run instead of the graph input (see above); empty (default):
   * the graph. DeckOutputFileName: also write the graph's network as a deck there.
   * DeckTimeStep: its dt [s] (default 1e-3; svOneDSolver's implicit step).
   */
  vtkSetStringMacro(DeckFileName);
  vtkGetStringMacro(DeckFileName);
  vtkSetStringMacro(DeckOutputFileName);
  vtkGetStringMacro(DeckOutputFileName);
  vtkSetClampMacro(DeckTimeStep, double, 1e-9, 1e3);
  vtkGetMacro(DeckTimeStep, double);
  ///@}

  ///@{
  /**
   * Run a pulsatile deck until periodic instead of to its end time (default off): on in whole
   * cycles until its segment ends' pressures and flows of two cycles differ by less than
   * ConvergenceTolerance / 10 x their range, at most MaximumCycles (an error beyond).
   */
  vtkSetMacro(DeckUntilPeriodic, bool);
  vtkGetMacro(DeckUntilPeriodic, bool);
  vtkBooleanMacro(DeckUntilPeriodic, bool);
  ///@}

  /** Metres per input unit. Default 1e-3 (input in mm). */
  vtkSetClampMacro(LengthUnit, double, 1e-12, 1e12);
  vtkGetMacro(LengthUnit, double);
  ///@}

  ///@{
  /** Blood density [kg/m^3] (default 1050) and dynamic viscosity [Pa s] (default 0.004). */
  vtkSetClampMacro(Density, double, 1e-6, 1e6);
  vtkGetMacro(Density, double);
  vtkSetClampMacro(Viscosity, double, 0.0, 1e3);
  vtkGetMacro(Viscosity, double);
  ///@}

  ///@{
  /** Wall law (EXP_LN default, BETA or OLUFSEN), its reference pressure p* / p_ext [Pa] (default
   * 0). */
  vtkSetClampMacro(WallLaw, int, EXP_LN, OLUFSEN);
  vtkGetMacro(WallLaw, int);
  vtkSetMacro(ReferencePressure, double);
  vtkGetMacro(ReferencePressure, double);
  ///@}

  ///@{
  /** c_k [m/s] where the input has no `WaveSpeed` cell array. Default 8. */
  vtkSetClampMacro(DefaultWaveSpeed, double, 1e-6, 1e6);
  vtkGetMacro(DefaultWaveSpeed, double);
  ///@}

  ///@{
  /** Friction law (PAPER_FRICTION default) and the velocity profile gamma (default 2). */
  vtkSetClampMacro(FrictionModel, int, PAPER_FRICTION, PROFILE_FRICTION);
  vtkGetMacro(FrictionModel, int);
  vtkSetClampMacro(VelocityProfileGamma, double, 0.0, 1e3);
  vtkGetMacro(VelocityProfileGamma, double);
  /**
   * The momentum-flux (Coriolis) coefficient alpha in d(alpha Q^2/S)/dx: 1 (default: a flat
   * profile in the convective term, the paper's and openBF's), 4/3 for Poiseuille's profile,
   * 1 + 1/(gamma + 1) for a profile of order gamma (svOneDSolver's). A deck sets its own.
   */
  vtkSetClampMacro(MomentumFluxCoefficient, double, 1.0, 2.0);
  vtkGetMacro(MomentumFluxCoefficient, double);
  ///@}

  ///@{
  /**
   * What the inlet prescribes: FLOW (default), VELOCITY or PRESSURE; the inlet table's second
   * column (InletFlowArrayName) or InletFlow then holds that quantity.
   */
  vtkSetClampMacro(InletQuantity, int, FLOW, PRESSURE);
  vtkGetMacro(InletQuantity, int);
  ///@}

  ///@{
  /** Inlet value (a flow [m^3/s] by default 5e-6) without an inlet table, the table's columns. */
  vtkSetMacro(InletFlow, double);
  vtkGetMacro(InletFlow, double);
  vtkSetStringMacro(InletTimeArrayName);
  vtkGetStringMacro(InletTimeArrayName);
  vtkSetStringMacro(InletFlowArrayName);
  vtkGetStringMacro(InletFlowArrayName);
  ///@}

  ///@{
  /** Outlets: RESISTANCE (default), WINDKESSEL or REFLECTION; their default values [SI]. */
  /// The pressure that (9.9) matches at junctions: static (default, the paper's) or total.
  vtkSetClampMacro(JunctionPressure, int, STATIC_PRESSURE, TOTAL_PRESSURE);
  vtkGetMacro(JunctionPressure, int);
  vtkSetClampMacro(OutletModel, int, RESISTANCE, REFLECTION);
  vtkGetMacro(OutletModel, int);
  vtkSetClampMacro(OutletResistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(OutletResistance, double);
  vtkSetClampMacro(WindkesselR1, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(WindkesselR1, double);
  vtkSetClampMacro(WindkesselR2, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(WindkesselR2, double);
  vtkSetClampMacro(WindkesselC, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(WindkesselC, double);
  vtkSetMacro(VenousPressure, double);
  vtkGetMacro(VenousPressure, double);
  vtkSetClampMacro(OutletReflection, double, -1.0, 1.0);
  vtkGetMacro(OutletReflection, double);
  ///@}

  ///@{
  /** Node spacing of the computation along each vessel [input units]. Default 1 (mm). */
  vtkSetClampMacro(CellSize, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(CellSize, double);
  vtkSetClampMacro(Courant, double, 0.05, 1.0);
  vtkGetMacro(Courant, double);
  ///@}

  ///@{
  /**
   * The time scheme. AUTOMATIC (default): a deck runs IMPLICIT at its own dt, a graph
   * EXPLICIT. EXPLICIT: the hybrid Lax-Wendroff / Rusanov scheme, its step Courant x the CFL
   * step of the shortest cell. IMPLICIT: the box scheme (pamtk::hemo::ImplicitNetworkScheme:
   * no stability limit, mass conserved exactly), its step ImplicitTimeStep [s] (0: the deck's dt,
   * or 1 ms for a graph; the steps also end at every saved sample, so a step longer than the
   * sampling interval is cut to it) and time weight ImplicitTheta (0.55 default; 0.5: second
   * order, undamped); it has no reflection outlets (an error: use resistance or Windkessel
   * outlets).
   */
  enum TimeSchemes
  {
    AUTOMATIC = 0,
    EXPLICIT = 1,
    IMPLICIT = 2
  };
  vtkSetClampMacro(TimeScheme, int, AUTOMATIC, IMPLICIT);
  vtkGetMacro(TimeScheme, int);
  vtkSetClampMacro(ImplicitTimeStep, double, 0.0, 1e3);
  vtkGetMacro(ImplicitTimeStep, double);
  vtkSetClampMacro(ImplicitTheta, double, 0.5, 1.0);
  vtkGetMacro(ImplicitTheta, double);
  ///@}

  ///@{
  /** Cardiac period [s] (default 1; an inlet table repeats with it), cycles, convergence. */
  vtkSetClampMacro(CardiacPeriod, double, 1e-6, 1e6);
  vtkGetMacro(CardiacPeriod, double);
  vtkSetClampMacro(MaximumCycles, int, 1, 100000);
  vtkGetMacro(MaximumCycles, int);
  vtkSetClampMacro(ConvergenceTolerance, double, 0.0, 1.0);
  vtkGetMacro(ConvergenceTolerance, double);
  vtkSetClampMacro(NumberOfTimeSteps, int, 2, 100000);
  vtkGetMacro(NumberOfTimeSteps, int);
  ///@}

protected:
  vtkNetworkHemodynamics();
  ~vtkNetworkHemodynamics() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* DeckFileName = nullptr;
  char* DeckOutputFileName = nullptr;
  double DeckTimeStep = 1e-3;
  bool DeckUntilPeriodic = false;
  double LengthUnit = 1e-3;
  double Density;   // pamtk::BloodDensity (the constructor)
  double Viscosity; // pamtk::BloodViscosity
  int WallLaw = EXP_LN;
  double ReferencePressure = 0.0;
  double DefaultWaveSpeed = 8.0;
  int FrictionModel = PAPER_FRICTION;
  double VelocityProfileGamma = 2.0;
  double MomentumFluxCoefficient = 1.0;
  double InletFlow = 5e-6;
  char* InletTimeArrayName = nullptr;
  char* InletFlowArrayName = nullptr;
  int JunctionPressure = STATIC_PRESSURE;
  int OutletModel = RESISTANCE;
  double OutletResistance = 1e9;
  double WindkesselR1 = 1e8;
  double WindkesselR2 = 1e9;
  double WindkesselC = 1e-10;
  double VenousPressure = 0.0;
  double OutletReflection = 0.0;
  int InletQuantity = FLOW;
  double CellSize = 1.0;
  double Courant = 0.9;
  int TimeScheme = AUTOMATIC;
  double ImplicitTimeStep = 0.0;
  double ImplicitTheta = 0.55;
  /// The solver options of these settings, for a deck of step deckStep (0: a graph).
  pamtk::hemo::SolverOptions MakeSolverOptions(double deckStep) const;
  double CardiacPeriod = 1.0;
  int MaximumCycles = 30;
  double ConvergenceTolerance = 1e-3;
  int NumberOfTimeSteps = 50;

private:
  vtkNetworkHemodynamics(const vtkNetworkHemodynamics&) = delete;
  void operator=(const vtkNetworkHemodynamics&) = delete;
  struct Simulation;
  // The steps of RequestData: the network built from the graph and run until periodic (null,
  // with an error, when it fails), one snapshot on the graph's points, the cycle's statistics.
  std::unique_ptr<Simulation> Simulate(vtkPolyData* input, vtkTable* inletTable);
  // The deck's network run to its end (null, with an error, when it fails), its geometry.
  std::unique_ptr<Simulation> SimulateDeck();
  bool WriteGraphDeck(const Simulation& sim);
  void WriteDeckTable(const Simulation& sim, vtkPolyData* output, vtkTable* table);
  int RequestDeck(vtkInformationVector* outputVector, vtkPolyData* output, vtkTable* table);
  void WriteState(const Simulation& sim, const std::vector<pamtk::hemo::VesselState>& state,
    vtkPolyData* input, vtkPolyData* output);
  void WriteCycle(const Simulation& sim, vtkPolyData* output, vtkTable* table);
  // The filter's settings as the core's options (false, with an error, for a bad inlet table)
  // and the graph's polylines as the core's vessels.
  bool NetworkOptions(vtkTable* inletTable, pamtk::hemo::GraphNetworkOptions& options);
  void GraphVessels(vtkPolyData* input, vtkDataArray* radius,
    std::vector<pamtk::hemo::GraphVessel>& vessels,
    std::vector<std::vector<vtkIdType>>& edgePoints);
  std::unique_ptr<Simulation> Result; // the last run, reused for other time steps
  vtkMTimeType ResultTime = 0;
};

#endif

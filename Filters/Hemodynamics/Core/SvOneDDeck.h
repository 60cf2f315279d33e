// svOneDSolver's input decks (SimVascular's 1D solver, its legacy text format): read, write, and
// turn into pamtk's network model. Plain C++, no VTK.
//
// A deck is a list of cards, one per line, fields separated by blanks, tabs or commas, `#`
// comments: MODEL name; NODE name x y z; JOINT name node inletList outletList; JOINTINLET /
// JOINTOUTLET name count segment ids; SEGMENT name id length elements inNode outNode inletArea
// outletArea initialFlow material lossType branchAngle upstreamSegment branchSegment boundary
// dataTable; DATATABLE name LIST, then "time value" rows, then ENDDATATABLE; MATERIAL name
// OLUFSEN density viscosity pRef exponent k1 k2 k3, or LINEAR density viscosity pRef exponent
// EHR; SOLVEROPTIONS dt saveIncrement steps quadraturePoints inletTable inletType tolerance
// formulation stabilization; OUTPUT TEXT|VTK|BOTH [vtkType]. Units are CGS (cm, g, s, dyn/cm^2,
// mL/s), as the decks use; the network is SI.
#ifndef pamtk_SvOneDDeck_h
#define pamtk_SvOneDDeck_h

#include "NetworkSolver.h"
#include "PeriodicSimulation.h"

#include <array>
#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace pamtk::hemo::svoned
{
/// A malformed deck, or a card pamtk's model cannot represent: the message names the card, the
/// line and the keyword.
class DeckError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

struct Node
{
  std::string Name;
  double X = 0, Y = 0, Z = 0;
};
struct Joint
{
  std::string Name, NodeName, InletList, OutletList;
  int Line = 0;
};
struct SegmentList // JOINTINLET or JOINTOUTLET
{
  std::string Name;
  std::vector<int> Segments;
  int Line = 0;
};
struct Segment
{
  std::string Name;
  int Id = 0;
  double Length = 0;
  int Elements = 0;
  int InNode = 0, OutNode = 0;
  double InletArea = 0, OutletArea = 0, InitialFlow = 0;
  std::string Material;
  std::string Loss = "NONE";
  double BranchAngle = 0;
  int UpstreamSegment = 0, BranchSegment = 0;
  std::string Boundary = "NOBOUND";
  std::string Table = "NONE";
  int Line = 0;
};
struct DataTable
{
  std::string Name, Type = "LIST";
  std::vector<double> Times, Values;
  int Line = 0;
};
struct Material
{
  std::string Name, Type;
  double Density = 1.06, Viscosity = 0.04, ReferencePressure = 0, Exponent = 2;
  std::vector<double> Parameters; // OLUFSEN: k1 k2 k3; LINEAR: EHR
  int Line = 0;
};
struct SolverOptions
{
  double TimeStep = 0;
  long SaveIncrement = 1, Steps = 0;
  int QuadraturePoints = 2;
  std::string InletTable, InletType = "FLOW";
  double Tolerance = 1e-6;
  int Formulation = 1, Stabilization = 1;
  int Line = 0;
};

struct Deck
{
  std::string ModelName;
  std::vector<Node> Nodes;
  std::vector<Joint> Joints;
  std::vector<SegmentList> JointInlets, JointOutlets;
  std::vector<Segment> Segments;
  std::vector<DataTable> Tables;
  std::vector<Material> Materials;
  SolverOptions Options;
  bool HasOptions = false;
  std::string Output = "TEXT";
  const DataTable* FindTable(const std::string& name) const;
};

/// Reads a deck; throws DeckError naming the line for a malformed card (a wrong field count, a
/// field that is not a number, an unknown card, an unterminated DATATABLE, a missing MODEL or
/// SOLVEROPTIONS).
Deck ReadDeck(std::istream& in, const std::string& source = "deck");
Deck ReadDeckFile(const std::string& fileName);
/// Writes the deck's cards in the format ReadDeck (and svOneDSolver) read, every number with
/// the digits that read back as the same double.
void WriteDeck(const Deck& deck, std::ostream& out);
void WriteDeckFile(const Deck& deck, const std::string& fileName);

/// A deck as pamtk's network, in SI units.
struct DeckModel
{
  Network Net;
  double InitialPressure = 0;      ///< [Pa] the materials' reference pressure, where the run starts
  std::vector<double> InitialFlow; ///< per vessel [m^3/s] (the SEGMENT cards'), at that pressure
  double TimeStep = 0;             ///< svOneDSolver's dt [s] (pamtk's own steps are the CFL's)
  double EndTime = 0;              ///< dt x steps [s]
  double SaveInterval = 0;         ///< dt x saveIncrement [s]: the output samples
  double Period = 0;               ///< the inlet table's period [s]; 0 for a steady deck
  bool Steady = false;             ///< every boundary value is constant in time
  int InletSegment = 0;            ///< the segment whose start is the inlet
  /// A steady deck runs past EndTime until its end pressures and flows change by less than
  /// SteadyTolerance (relative to the largest pressure above the initial one, and to the
  /// largest flow) between two saved samples twice in a row, up to MaximumSteadyTime [s].
  double SteadyTolerance = 1e-6;
  double MaximumSteadyTime = 60.0;
  /// A pulsatile deck run until periodic instead of to EndTime: on past EndTime in whole cycles
  /// until the end pressures and flows of two cycles differ by less than PeriodicTolerance x
  /// their range over the cycle, at most MaximumCycles (an error beyond). Its save interval must
  /// divide its period.
  bool UntilPeriodic = false;
  double PeriodicTolerance = 1e-4;
  int MaximumCycles = 30;
  /// Per segment (= per vessel, in the deck's order): its points along the segment from the
  /// deck's node coordinates [m], Cells + 1 of them.
  std::vector<std::vector<std::array<double, 3>>> Points;
  /// Notes on what svOneDSolver computes differently from pamtk's model for this deck (none is
  /// an error; each is stated so that no approximation is silent).
  std::vector<std::string> Notes;
};

/// The deck as a network: a vessel per SEGMENT (its nodes the deck's elements + 1), a junction
/// per JOINT, the inlet where a segment starts in no JOINT, an outlet where one ends in none.
/// Throws DeckError naming the card, the line and the keyword for what
/// the model cannot represent: the BRANCH_* minor losses, an inlet type other
/// than FLOW or PRESSURE_WAVE, a time-varying outlet value, materials of different blood
/// (density, viscosity, profile exponent) or reference pressure, a segment with no material,
/// table or node of that name, a network with other than one inlet.
DeckModel ToNetwork(const Deck& deck);

/// The deck of a pamtk network: every vessel a SEGMENT (its wall law OLUFSEN with k1 = 0,
/// k3 = 3/4 E where its law is Olufsen's, or an Olufsen wall of the same wave speed at the
/// reference area otherwise: stated in the returned notes), every inlet table and outlet value
/// a DATATABLE. Throws DeckError for what a deck cannot hold (more than one inlet, an inlet
/// velocity, a reflection-coefficient outlet, junction resistances or losses other than a
/// stenosis, node-wise wall laws of another type).
struct DeckWriteOptions
{
  std::string ModelName = "pamtk";
  double TimeStep = 1e-3, EndTime = 1.0, SaveInterval = 1e-2;
  double ReferencePressure = 0.0; ///< [Pa]
  /// The vessels' end points [m] (the deck's NODE cards); empty: along z.
  std::vector<std::array<double, 3>> NodePositions;
};
Deck FromNetwork(
  const Network& net, const DeckWriteOptions& options, std::vector<std::string>* notes = nullptr);

/// The statistics of one segment end over the last cycle (steady decks: the final state).
struct EndStatistics
{
  double PressureMean = 0, PressureMin = 0, PressureMax = 0; // [Pa]
  double FlowMean = 0, FlowMin = 0, FlowMax = 0;             // [m^3/s]
};

/// The state a deck starts from: the initial pressure, each segment's initial flow.
std::vector<VesselState> InitialState(const NetworkSolver& solver, const DeckModel& model);

/// A deck run: from InitialState to EndTime (a steady deck: on until steady), the
/// state saved every SaveInterval. Throws SimulationError (a steady deck not steady by
/// MaximumSteadyTime, the solver's failures).
struct DeckResult
{
  std::vector<double> Times; ///< every saved time, t = 0 first
  /// Per saved time, per vessel: inlet pressure, inlet flow, outlet pressure, outlet flow.
  std::vector<std::vector<std::array<double, 4>>> Ends;
  /// The last cycle's saved states (steady decks: the final one) and their times.
  std::vector<double> LastCycleTimes;
  std::vector<std::vector<VesselState>> LastCycle;
  std::vector<std::array<EndStatistics, 2>> Statistics; ///< per vessel: inlet, outlet
  double InflowVolume = 0, OutflowVolume = 0;           ///< over the last cycle [m^3] (every step)
  long Steps = 0;
  long long NodeUpdates = 0; ///< steps x nodes: the cell updates
  double PeriodicChange = 0; ///< run until periodic: the last cycle-to-cycle change
};

DeckResult RunDeck(NetworkSolver& solver, const DeckModel& model,
  const std::function<void(double fraction)>& progress = {});

/// The run's last cycle in the form of a periodic run's (RunCycles'): its saved states and
/// times; the mid-point statistics over those samples; the cycle's volumes (steady decks: the
/// final flows [m^3/s]); Cycles the whole cycles simulated (steady: 1).
CycleResult LastCycle(const DeckResult& result, const DeckModel& model);
}

#endif

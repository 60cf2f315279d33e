// svOneDSolver's decks (../shared/data/hemodynamics/svonedsolver/cases, from svOneDSolver's own
// tests): every shipped deck reads or fails with a clear error; the steady decks give the
// analytical values written in the decks (their "results to be checked") within 0.1%; a deck
// written back from its network runs to the same result; malformed decks name their line.
#include "SvOneDDeck.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

using namespace pamtk::hemo;
namespace sv = pamtk::hemo::svoned;

namespace
{
const std::string Cases = PAMTK_SVONED_CASES;
const std::string Reference = PAMTK_SVONED_REFERENCE;
constexpr double Dyn = 0.1, Ml = 1e-6; // dyn/cm^2 -> Pa, mL/s -> m^3/s

struct DeckRun
{
  sv::DeckModel Model;
  sv::DeckResult Result;
  const sv::EndStatistics& End(const std::string& segment, int end) const
  {
    for (std::size_t k = 0; k < this->Model.Net.Vessels.size(); ++k)
      if (this->Model.Net.Vessels[k].Name == segment)
        return this->Result.Statistics[k][end];
    throw std::runtime_error("no segment " + segment);
  }
};

/// The explicit scheme (the CFL step) or the implicit one at the deck's dt.
DeckRun RunModel(sv::DeckModel model, bool implicit = false)
{
  DeckRun run{ std::move(model), {} };
  SolverOptions options;
  if (implicit)
  {
    options.Scheme = TimeScheme::Implicit;
    options.TimeStep = run.Model.TimeStep;
  }
  NetworkSolver solver(run.Model.Net, options, run.Model.InitialPressure);
  run.Result = sv::RunDeck(solver, run.Model);
  return run;
}

DeckRun RunFile(const std::string& name, bool implicit = false)
{
  return RunModel(sv::ToNetwork(sv::ReadDeckFile(Cases + "/" + name)), implicit);
}

/// The deck's expected pressures [dyn/cm^2] at (segment, end) and flows [mL/s], within 0.1%,
/// by both schemes.
void ExpectValues(const std::string& deck,
  const std::vector<std::tuple<std::string, int, double>>& pressures,
  const std::vector<std::tuple<std::string, int, double>>& flows)
{
  for (const bool implicit : { false, true })
  {
    const DeckRun run = RunFile(deck, implicit);
    const char* scheme = implicit ? " (implicit)" : " (explicit)";
    EXPECT_TRUE(run.Model.Steady) << deck;
    for (const auto& [segment, end, p] : pressures)
    {
      const double got = run.End(segment, end).PressureMean / Dyn;
      std::cout << deck << scheme << " " << segment << (end ? " outlet" : " inlet")
                << " p = " << got << " dyn/cm^2 (expected " << p << ", " << (got - p) / p * 100
                << " %)\n";
      EXPECT_NEAR(got, p, 1e-3 * std::abs(p)) << deck << scheme << " " << segment << " " << end;
    }
    for (const auto& [segment, end, q] : flows)
    {
      const double got = run.End(segment, end).FlowMean / Ml;
      EXPECT_NEAR(got, q, 1e-3 * std::abs(q)) << deck << scheme << " " << segment << " " << end;
    }
  }
}
}

TEST(SvOneDDecks, Tubes)
{
  // Poiseuille R1 = 8 mu L pi / A^2 = 10.05309649 and the outlet's R2 = 100 (or the pressure).
  const double in = 11005.30965, inPd = 12005.30965;
  ExpectValues("tube_r.in", { { "seg0", 0, in }, { "seg0", 1, 10000 } }, { { "seg0", 1, 100 } });
  ExpectValues("tube_r_Pd.in", { { "seg0", 0, inPd }, { "seg0", 1, 11000 } }, {});
  ExpectValues("tube_r_stab.in", { { "seg0", 0, in }, { "seg0", 1, 10000 } }, {});
  ExpectValues("tube_rcr.in", { { "seg0", 0, in }, { "seg0", 1, 10000 } }, {});
  ExpectValues("tube_rcr_Pd.in", { { "seg0", 0, inPd }, { "seg0", 1, 11000 } }, {});
  ExpectValues("tube_pressure.in", { { "seg0", 0, in }, { "seg0", 1, 10000 } }, {});
  ExpectValues("tube_pressure_wave.in", { { "seg0", 0, 10000 }, { "seg0", 1, 9086.52306835 } }, {});
}

TEST(SvOneDDecks, Stenosis)
{
  // Young and Tsai's loss, Kt = 1.52, in a 10 / 5 / 10 cm^2 tube.
  ExpectValues("tube_stenosis_r.in", { { "seg0", 0, 10150.68211 }, { "seg2", 1, 10000 } },
    { { "seg1", 0, 100 } });
}

TEST(SvOneDDecks, Bifurcations)
{
  const std::vector<std::tuple<std::string, int, double>> r = { { "seg0", 0, 3997.46433118937 },
    { "seg0", 1, 3984.67700709878 }, { "seg1", 0, 3984.67700709878 }, { "seg1", 1, 3958.0048 },
    { "seg2", 1, 3958.0048 } };
  const std::vector<std::tuple<std::string, int, double>> q = { { "seg1", 0, 3.9925 },
    { "seg2", 1, 3.9925 } };
  ExpectValues("bifurcation_R.in", r, q);
  ExpectValues("bifurcation_R_stab.in", r, q);
  ExpectValues("bifurcation_RCR_staticFunc.in", r, q); // C = 0: Rp + Rd
}

TEST(SvOneDDecks, BifurcationPressureOutlets)
{
  // The outlets at 4000 dyn/cm^2 (the deck's own expected values; ../shared/data/README.md
  // lists the resistance decks' for it).
  ExpectValues("bifurcation_P.in",
    { { "seg0", 0, 4039.45953118937 }, { "seg0", 1, 4026.67220709878 }, { "seg1", 1, 4000 } },
    { { "seg1", 0, 3.9925 } });
}

TEST(SvOneDDecks, MomentumFluxInATaperedTube)
{
  // A tube narrowing from 2 to 1 cm^2 over 10 cm (r linear), Q = 100 mL/s, an outlet
  // resistance of 100 dyn s/cm^5 (10000 dyn/cm^2, the reference pressure), Olufsen's wall.
  // Steady, the momentum equation (S, Q form, svOneDSolver's) d(alpha Q^2/S)/dx + S/rho dp/dx =
  // N Q / S, N = -8 pi nu, with S = S0(x) / (1 - (p - pref) / E)^2, is an ODE for p(x),
  // integrated here (RK4) from the outlet: the expected inlet pressure for svOneDSolver's alpha
  // (4/3 for the profile exponent n = 2) and for alpha = 1 (pamtk's default).
  std::istringstream in(
    "MODEL taper\nNODE 0 0 0 0\nNODE 1 0 0 10\n"
    "SEGMENT s 0 10 100 0 1 2 1 0 MAT1 NONE 0 0 0 RESISTANCE R\n"
    "DATATABLE Q LIST\n0 100\n10 100\nENDDATATABLE\n"
    "DATATABLE R LIST\n0 100\nENDDATATABLE\n"
    "SOLVEROPTIONS 0.001 100 200 2 Q FLOW 1e-8 1 1\n"
    "MATERIAL MAT1 OLUFSEN 1.06 0.04 10000 2 2e7 -22.5267 8.65e5\nOUTPUT TEXT\n");
  sv::DeckModel model = sv::ToNetwork(sv::ReadDeck(in, "taper"));
  EXPECT_NEAR(model.Net.MomentumFluxCoefficient, 4.0 / 3.0, 1e-15);
  const double L = 10.0, r0 = std::sqrt(2.0 / M_PI), r1 = std::sqrt(1.0 / M_PI), Q = 100.0;
  const double rho = 1.06, nu = 0.04 / 1.06, N = -8.0 * M_PI * nu, pref = 10000.0;
  const auto expected = [&](double alpha)
  {
    const auto slope = [&](double x, double p) // dp/dx
    {
      const double r = r0 + (r1 - r0) * x / L, S0 = M_PI * r * r,
                   dS0 = 2.0 * M_PI * r * (r1 - r0) / L;
      const double E = 4.0 / 3.0 * (2e7 * std::exp(-22.5267 * r) + 8.65e5);
      const double a = 1.0 - (p - pref) / E, S = S0 / (a * a);
      const double Sp = 2.0 * S / (E * a), Sx = dS0 / (a * a); // E's change with r neglected
      return (N * Q / S + alpha * Q * Q * Sx / (S * S)) / (S / rho - alpha * Q * Q * Sp / (S * S));
    };
    double p = 10000.0; // R Q
    const int m = 20000;
    const double h = -L / m;
    for (int i = 0; i < m; ++i)
    {
      const double x = L + i * h;
      const double k1 = slope(x, p), k2 = slope(x + h / 2, p + h / 2 * k1),
                   k3 = slope(x + h / 2, p + h / 2 * k2), k4 = slope(x + h, p + h * k3);
      p += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return p;
  };
  double inlet[2];
  for (const double alpha : { 4.0 / 3.0, 1.0 })
  {
    model.Net.MomentumFluxCoefficient = alpha;
    const DeckRun run = RunModel(model);
    const double got = run.End("s", 0).PressureMean / Dyn, want = expected(alpha);
    std::cout << "tapered tube, alpha " << alpha << ": inlet " << got << " dyn/cm^2, expected "
              << want << " (drop " << (got - 10000.0) / (want - 10000.0) - 1.0 << " off)\n";
    EXPECT_NEAR(got - 10000.0, want - 10000.0, 5e-3 * (want - 10000.0));
    inlet[alpha == 1.0] = got;
  }
  // The momentum flux's own share of the drop, within 1%.
  const double share = expected(4.0 / 3.0) - expected(1.0);
  EXPECT_NEAR(inlet[0] - inlet[1], share, 0.01 * share);
}

TEST(SvOneDDecks, PulsatileBifurcation)
{
  // Two cycles from rest (svOneDSolver's own second-cycle figures in ../shared/data/README.md:
  // inlet pressure mean / max / min 123878.02 / 168182.37 / 89237.64, mean inlet flow 7.5571,
  // outlet flow mean 3.8390). A transient, from a start that differs (svOneDSolver's implicit
  // steps of 1.087 ms), so within 2%, not 0.1%; the mean inflow is the table's.
  for (const bool implicit : { false, true })
  {
    const DeckRun run = RunFile("bifurcation_RCR.in", implicit);
    EXPECT_FALSE(run.Model.Steady);
    EXPECT_NEAR(run.Model.Period, 1.087, 1e-12);
    const sv::EndStatistics& in = run.End("seg0", 0);
    const sv::EndStatistics& out = run.End("seg1", 1);
    std::cout << (implicit ? "implicit: " : "explicit: ")
              << "bifurcation_RCR, 2nd cycle: inlet p mean / max / min " << in.PressureMean / Dyn
              << " / " << in.PressureMax / Dyn << " / " << in.PressureMin / Dyn
              << " dyn/cm^2, inlet Q " << in.FlowMean / Ml << ", outlet Q mean / max / min "
              << out.FlowMean / Ml << " / " << out.FlowMax / Ml << " / " << out.FlowMin / Ml
              << "\n";
    EXPECT_NEAR(in.PressureMean / Dyn, 123878.02, 0.02 * 123878.02);
    EXPECT_NEAR(in.PressureMax / Dyn, 168182.37, 0.02 * 168182.37);
    EXPECT_NEAR(in.PressureMin / Dyn, 89237.64, 0.02 * 89237.64);
    EXPECT_NEAR(in.FlowMean / Ml, 7.5571, 1e-3 * 7.5571);
    EXPECT_NEAR(out.FlowMean / Ml, 3.8390, 0.02 * 3.8390);
  }
}

TEST(SvOneDDecks, PulsatileBifurcationUntilPeriodic)
{
  // The same deck run in whole cycles until periodic: its cycle-to-cycle change, the volume in
  // and out over the last cycle (the explicit scheme conserves volume to O(h^2) in tapered
  // vessels: measured 7.7e-4 here; the implicit one exactly, to the periodicity left: 2.6e-5),
  // pressures in the physiological range.
  sv::DeckModel model = sv::ToNetwork(sv::ReadDeckFile(Cases + "/bifurcation_RCR.in"));
  model.UntilPeriodic = true;
  for (const bool implicit : { false, true })
  {
    const DeckRun run = RunModel(model, implicit);
    const double in = run.Result.InflowVolume, out = run.Result.OutflowVolume;
    const double cycles = run.Result.Times.back() / run.Model.Period;
    std::cout << (implicit ? "implicit: " : "explicit: ")
              << "bifurcation_RCR until periodic: " << cycles << " cycles, change "
              << run.Result.PeriodicChange << ", in " << in << " m^3, out " << out
              << " m^3, (in - out) / in " << (in - out) / in << "\n";
    EXPECT_LT(run.Result.PeriodicChange, 1e-4);
    EXPECT_NEAR(std::round(cycles), cycles, 1e-9);
    EXPECT_NEAR(in, 7.5571 * Ml * 1.087, 1e-3 * in); // the inlet table's volume
    EXPECT_LT(std::abs(in - out) / in, implicit ? 1e-4 : 1e-3);
    EXPECT_EQ(run.Result.LastCycleTimes.size(), 100u);
    const sv::EndStatistics& inlet = run.End("seg0", 0);
    const double mmHg = 133.322;
    EXPECT_GT(inlet.PressureMin / mmHg, 40.0);
    EXPECT_LT(inlet.PressureMax / mmHg, 180.0);
    EXPECT_GT(inlet.PressureMean / mmHg, 70.0);
    EXPECT_LT(inlet.PressureMean / mmHg, 110.0);
  }
  // A save interval that does not divide the period cannot tile the cycles.
  model.SaveInterval = 0.0013;
  EXPECT_THROW(RunModel(model), SimulationError);
}

namespace
{
/// svOneDSolver's own segments.csv of 12_AortoFem_Pulse_R: (segment, end) -> the 6 columns.
std::map<std::pair<std::string, int>, std::array<double, 6>> ReadReference(const std::string& path)
{
  std::ifstream in(path);
  std::string line;
  std::getline(in, line); // the header
  std::map<std::pair<std::string, int>, std::array<double, 6>> rows;
  while (std::getline(in, line))
  {
    std::stringstream fields(line);
    std::string segment, end, value;
    std::getline(fields, segment, ',');
    std::getline(fields, end, ',');
    std::array<double, 6> v{};
    for (double& x : v)
    {
      std::getline(fields, value, ',');
      x = std::stod(value);
    }
    rows[{ segment, end == "outlet" }] = v;
  }
  return rows;
}
}

TEST(SvOneDDecks, AortoFemoralImplicitAgainstSvOneDSolver)
{
  // 12_AortoFem_Pulse_R (124 segments, 6200 elements) at its own dt (0.01 s) until periodic:
  // inflow = outflow over the last cycle, and every segment end's mean pressure and flow as
  // svOneDSolver computes them (../shared/data/hemodynamics/svonedsolver/reference) within
  // 0.1% (flows: of the mean inflow). The waveforms' comparison and the speed are benchmarks
  // (Benchmarks/svonedsolver_decks.py).
  sv::DeckModel model = sv::ToNetwork(sv::ReadDeckFile(Cases + "/12_AortoFem_Pulse_R.in"));
  model.UntilPeriodic = true;
  const DeckRun run = RunModel(model, true);
  const double in = run.Result.InflowVolume, out = run.Result.OutflowVolume;
  std::cout << "12_AortoFem_Pulse_R implicit until periodic: " << run.Result.Times.back()
            << " s, (in - out) / in " << (in - out) / in << "\n";
  EXPECT_LT(std::abs(in - out) / in, 1e-3);
  const auto reference = ReadReference(Reference + "/12_AortoFem_Pulse_R_segments.csv");
  ASSERT_EQ(reference.size(), 248u);
  const double inflow = reference.at({ "aorta_0", 0 })[3];
  double worstP = 0.0, worstQ = 0.0;
  for (std::size_t k = 0; k < run.Model.Net.Vessels.size(); ++k)
    for (int e = 0; e < 2; ++e)
    {
      const std::array<double, 6>& want = reference.at({ run.Model.Net.Vessels[k].Name, e });
      const sv::EndStatistics& got = run.Result.Statistics[k][e];
      worstP = std::max(worstP, std::abs(got.PressureMean - want[0]) / want[0]);
      worstQ = std::max(worstQ, std::abs(got.FlowMean - want[3]) / inflow);
    }
  std::cout << "  against svOneDSolver: mean pressure within " << worstP << ", mean flow within "
            << worstQ << " of the inflow\n";
  EXPECT_LT(worstP, 1e-3);
  EXPECT_LT(worstQ, 1e-3);
  const sv::EndStatistics& inlet = run.End("aorta_0", 0);
  const double mmHg = 133.322;
  EXPECT_GT(inlet.PressureMin / mmHg, 40.0);
  EXPECT_LT(inlet.PressureMax / mmHg, 180.0);
}

TEST(SvOneDDecks, AortoFemoralWindkesselsImplicit)
{
  // 14_AortoFem_Pulse_RCR (14950 elements, 1000 in some celiac segments) at its dt (1 ms) to its
  // end (0.64 s, less than a cycle: its run until periodic, 10 cycles, is a benchmark):
  // pressures in the physiological range at every segment end.
  const DeckRun run = RunFile("14_AortoFem_Pulse_RCR.in", true);
  EXPECT_EQ(run.Result.Steps, 640);
  const double mmHg = 133.322;
  double lo = 1e300, hi = -1e300;
  for (const auto& ends : run.Result.Statistics)
    for (const sv::EndStatistics& e : ends)
      lo = std::min(lo, e.PressureMin), hi = std::max(hi, e.PressureMax);
  std::cout << "14_AortoFem_Pulse_RCR implicit: pressures " << lo / mmHg << " - " << hi / mmHg
            << " mmHg\n";
  EXPECT_GT(lo / mmHg, 30.0);
  EXPECT_LT(hi / mmHg, 200.0);
}

TEST(SvOneDDecks, EveryShippedDeckReads)
{
  for (const char* name : { "02_simpleArtery_Resistance.in", "04_simpleArtery_Pressure.in",
         "05_bifurcation_RCR.in", "12_AortoFem_Pulse_R.in", "14_AortoFem_Pulse_RCR.in",
         "Left_coronary_inlet_pressure_wave_outlet_coronary.in", "bifurcation_P.in",
         "bifurcation_R.in", "bifurcation_RCR.in", "bifurcation_RCR_staticFunc.in",
         "bifurcation_R_stab.in", "tube_pressure.in", "tube_pressure_wave.in", "tube_r.in",
         "tube_r_Pd.in", "tube_r_stab.in", "tube_rcr.in", "tube_rcr_Pd.in", "tube_stenosis_r.in" })
  {
    const sv::Deck deck = sv::ReadDeckFile(Cases + "/" + name);
    EXPECT_FALSE(deck.Segments.empty()) << name;
    const sv::DeckModel model = sv::ToNetwork(deck);
    EXPECT_EQ(model.Net.Vessels.size(), deck.Segments.size()) << name;
  }
  // The aorto-femoral deck's topology is its JOINT cards' (its branches start at other NODE
  // cards than the aorta's ends): 124 segments, 9 resistance outlets.
  const sv::DeckModel aorta = sv::ToNetwork(sv::ReadDeckFile(Cases + "/12_AortoFem_Pulse_R.in"));
  int outlets = 0;
  for (const NodeCondition& c : aorta.Net.Nodes)
    outlets += c.Kind == NodeKind::OutletResistance;
  EXPECT_EQ(outlets, 9);
  EXPECT_EQ(aorta.Net.Vessels[0].Cells, 50);
  EXPECT_NEAR(aorta.Period, 0.8, 1e-12);
  EXPECT_NEAR(aorta.EndTime, 4.8, 1e-12);
}

TEST(SvOneDDecks, AortoFemoralWindkesselsImplicitUntilPeriodic)
{
  // 14_AortoFem_Pulse_RCR until periodic (10 cycles of 0.8 s at 1 ms, about 45 s: a long
  // test): inflow = outflow over the last cycle within 0.1% (measured 1.3e-6), pressures at
  // every segment end in the physiological range (measured 66.5 - 134.6 mmHg).
  sv::DeckModel model = sv::ToNetwork(sv::ReadDeckFile(Cases + "/14_AortoFem_Pulse_RCR.in"));
  model.UntilPeriodic = true;
  const DeckRun run = RunModel(model, true);
  const double in = run.Result.InflowVolume, out = run.Result.OutflowVolume;
  const double mmHg = 133.322;
  double lo = 1e300, hi = -1e300;
  for (const auto& ends : run.Result.Statistics)
    for (const sv::EndStatistics& e : ends)
      lo = std::min(lo, e.PressureMin), hi = std::max(hi, e.PressureMax);
  std::cout << "14_AortoFem_Pulse_RCR implicit until periodic: " << run.Result.Times.back()
            << " s, change " << run.Result.PeriodicChange << ", (in - out) / in " << (in - out) / in
            << ", pressures " << lo / mmHg << " - " << hi / mmHg << " mmHg\n";
  EXPECT_LT(run.Result.PeriodicChange, model.PeriodicTolerance);
  EXPECT_LT(std::abs(in - out) / in, 1e-3);
  EXPECT_GT(lo / mmHg, 40.0);
  EXPECT_LT(hi / mmHg, 180.0);
}

TEST(SvOneDDecks, CoronaryDeckImplicitUntilPeriodic)
{
  // The left coronary tree (86 segments; a pressure-wave inlet, 6 CORONARY outlets: Ra, Ram,
  // Ca, Cim, Rv and the intramyocardial pressure) at its dt (5 ms) until periodic: the volume
  // in and out over the last cycle, pressures and the inflow in the physiological range. (The
  // explicit scheme stops at its start, a 76 mmHg step from rest at the inlet: an error naming
  // the vessel.)
  sv::DeckModel model = sv::ToNetwork(
    sv::ReadDeckFile(Cases + "/Left_coronary_inlet_pressure_wave_outlet_coronary.in"));
  int coronaries = 0;
  for (const NodeCondition& c : model.Net.Nodes)
    coronaries += c.Kind == NodeKind::OutletCoronary;
  EXPECT_EQ(coronaries, 6);
  bool pvNote = false; // svOneDSolver reads Pv but does not use it: a note says so
  for (const std::string& n : model.Notes)
    pvNote =
      pvNote || (n.find("CORONARY") != std::string::npos && n.find("Pv") != std::string::npos);
  EXPECT_TRUE(pvNote);
  model.UntilPeriodic = true;
  const DeckRun run = RunModel(model, true);
  const double in = run.Result.InflowVolume, out = run.Result.OutflowVolume;
  const sv::EndStatistics& inlet = run.Result.Statistics[0][0];
  const double mmHg = 133.322;
  std::cout << "coronary deck implicit until periodic: " << run.Result.Times.back()
            << " s, (in - out) / in " << (in - out) / in << ", inlet p " << inlet.PressureMin / mmHg
            << " - " << inlet.PressureMax / mmHg << " mmHg, mean inflow " << inlet.FlowMean / Ml
            << " mL/s\n";
  EXPECT_LT(std::abs(in - out) / in, 1e-3);
  EXPECT_GT(inlet.PressureMin / mmHg, 40.0);
  EXPECT_LT(inlet.PressureMax / mmHg, 180.0);
  EXPECT_GT(inlet.FlowMean / Ml, 0.5); // a left coronary artery's 0.5 - 3 mL/s
  EXPECT_LT(inlet.FlowMean / Ml, 3.0);
}

TEST(SvOneDDecks, WrittenDeckRunsTheSame)
{
  // network -> deck -> text -> deck -> network -> run: the stenosis-free bifurcation, and the
  // same with a coronary bed at one outlet (its CORONARY table written back; implicit).
  for (const bool coronary : { false, true })
  {
    const std::string name =
      coronary ? "bifurcation_RCR.in with a coronary outlet" : "bifurcation_RCR.in";
    const bool implicit = coronary;
    sv::DeckModel original = sv::ToNetwork(sv::ReadDeckFile(Cases + "/bifurcation_RCR.in"));
    if (coronary)
    {
      NodeCondition& c = original.Net.Nodes[original.Net.Vessels[1].EndNode];
      const double R = c.R1 + c.R2;
      c.Kind = NodeKind::OutletCoronary;
      c.R1 = 0.3 * R, c.R2 = 0.5 * R, c.R3 = 0.2 * R, c.C2 = 2.0 * c.C;
      c.VenousPressure = 0.0;
      c.Table.Times = { 0.0, 0.3, 0.6, 1.087 };
      c.Table.Values = { 2e3, 1.2e4, 3e3, 2e3 };
    }
    sv::DeckWriteOptions o;
    o.ModelName = "roundtrip";
    o.TimeStep = original.TimeStep;
    o.EndTime = original.EndTime;
    o.SaveInterval = original.SaveInterval;
    o.ReferencePressure = original.InitialPressure;
    std::vector<std::string> notes;
    const sv::Deck written = sv::FromNetwork(original.Net, o, &notes);
    std::ostringstream text;
    sv::WriteDeck(written, text);
    std::istringstream in(text.str());
    const sv::DeckModel again = sv::ToNetwork(sv::ReadDeck(in, "written"));
    ASSERT_EQ(again.Net.Vessels.size(), original.Net.Vessels.size()) << name;
    if (coronary)
    {
      EXPECT_NE(text.str().find("CORONARY"), std::string::npos);
      EXPECT_EQ(again.Net.Nodes[again.Net.Vessels[1].EndNode].Kind, NodeKind::OutletCoronary);
    }
    EXPECT_EQ(again.EndTime, original.EndTime);
    EXPECT_EQ(again.Period, original.Period);
    const DeckRun a = RunModel(original, implicit), b = RunModel(again, implicit);
    for (std::size_t k = 0; k < original.Net.Vessels.size(); ++k)
      for (int e = 0; e < 2; ++e)
      {
        EXPECT_NEAR(b.Result.Statistics[k][e].PressureMean, a.Result.Statistics[k][e].PressureMean,
          1e-9 * a.Result.Statistics[k][e].PressureMean)
          << name;
        EXPECT_NEAR(b.Result.Statistics[k][e].FlowMax, a.Result.Statistics[k][e].FlowMax,
          1e-9 * std::abs(a.Result.Statistics[k][e].FlowMax))
          << name;
      }
  }
}

TEST(SvOneDDecks, MalformedDecksNameTheirLine)
{
  // The deck's error, empty when it reads and converts.
  const auto error = [](const std::string& text)
  {
    std::istringstream in(text);
    try
    {
      sv::ToNetwork(sv::ReadDeck(in, "bad.in"));
    }
    catch (const sv::DeckError& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string head = "MODEL m\nNODE 0 0 0 0\nNODE 1 0 0 10\n";
  const std::string seg = "SEGMENT s 0 10 50 0 1 1 1 0 MAT1 NONE 0 0 0 RESISTANCE R\n";
  const std::string tail = "DATATABLE Q LIST\n0 100\n10 100\nENDDATATABLE\n"
                           "DATATABLE R LIST\n0 100\nENDDATATABLE\n"
                           "SOLVEROPTIONS 0.001 100 100 2 Q FLOW 1e-8 1 1\n"
                           "MATERIAL MAT1 OLUFSEN 1.06 0.04 0 2 1e15 -20 1e9\nOUTPUT TEXT\n";
  const auto segment = [&](const std::string& fields)
  { return head + "SEGMENT s 0 " + fields + "\n" + tail; };
  std::string nan = tail, rcr = tail;
  nan.replace(nan.find("0 100\n10 100"), 12, "0 nan\n10 100");
  rcr.replace(rcr.find("0 100\nENDDATATABLE\nSOLVER"), 5, "0 1\n0 2\n0 3\n0 4\n0 5");
  EXPECT_EQ(error(head + seg + tail), "");
  const std::pair<std::string, std::string> cases[] = {
    { segment("10 50 0 1 1 1 0 MAT1 NONE 0 0 0 RESISTANCE"), "line 4: SEGMENT has 15 fields" },
    { segment("ten 50 0 1 1 1 0 MAT1 NONE 0 0 0 RESISTANCE R"), "'ten' is not a finite number" },
    { head + seg + "DATATABLE Q LIST\n0 100\n", "no ENDDATATABLE" },
    { head + seg + tail + "VESSEL x\n", "unknown card 'VESSEL'" },
    { segment("10 50 0 1 1 1 0 MAT1 BRANCH_SIDE_DIVIDING 0 0 0 RESISTANCE R"),
      "BRANCH_SIDE_DIVIDING" },
    { segment("10 50 0 1 1 1 0 MAT2 NONE 0 0 0 RESISTANCE R"), "no MATERIAL MAT2" },
    { segment("10 50 0 1 1 1 0 MAT1 NONE 0 0 0 RESISTANCE NOPE"), "no DATATABLE NOPE" },
    { segment("10 50 0 1 1 1 0 MAT1 NONE 0 0 0 NOBOUND NONE"),
      "give the outlet a boundary condition" },
    { head + seg + nan, "'nan' is not a finite number" },
    { "NODE 0 0 0 0\n" + seg + tail, "no MODEL card" },
    { head + seg + rcr, "RESISTANCE takes R and Pd" },
    { segment("10 50 0 1 1 1 0 MAT1 NONE 0 0 0 CORONARY R"),
      "CORONARY takes Ra, Ram, Ca, Cim, Rv and Pv at time -1" },
  };
  for (const auto& [deck, expected] : cases)
    EXPECT_NE(error(deck).find(expected), std::string::npos)
      << error(deck) << " (expected: " << expected << ")";
}

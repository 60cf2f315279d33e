// svOneDSolver's decks run by pamtk: wall time, time steps, cell updates per second, and the
// per-segment statistics of the last cycle (the columns of `pamtk hemodynamics`' segments.csv).
//   pamtkBenchmarkSvOneDDecks DECK.in [segments.csv [waveforms.csv]]
#include "SvOneDDeck.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

using namespace pamtk::hemo;

namespace
{
std::string Num(double x)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}
}

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::cerr << "usage: pamtkBenchmarkSvOneDDecks DECK.in [segments.csv [waveforms.csv]]\n";
    return 2;
  }
  try
  {
    svoned::DeckModel model = svoned::ToNetwork(svoned::ReadDeckFile(argv[1]));
    // PAMTK_UNTIL_PERIODIC=1: a pulsatile deck run in whole cycles until periodic.
    model.UntilPeriodic = std::getenv("PAMTK_UNTIL_PERIODIC") != nullptr;
    if (const char* alpha = std::getenv("PAMTK_ALPHA"))
      model.Net.MomentumFluxCoefficient = std::atof(alpha);
    if (const char* tolerance = std::getenv("PAMTK_PERIODIC_TOLERANCE"))
      model.PeriodicTolerance = std::atof(tolerance);
    const auto t0 = std::chrono::steady_clock::now();
    SolverOptions options;
    if (const char* cfl = std::getenv("PAMTK_COURANT")) // the CFL number (default 0.9)
      options.Courant = std::atof(cfl);
    // The implicit scheme at the deck's dt (PAMTK_DT overrides; PAMTK_THETA), as
    // vtkNetworkHemodynamics runs decks; PAMTK_SCHEME=explicit: the CFL step (PAMTK_COURANT).
    const char* scheme = std::getenv("PAMTK_SCHEME");
    const bool implicit = !scheme || std::string(scheme) != "explicit";
    if (implicit)
    {
      options.Scheme = TimeScheme::Implicit;
      options.TimeStep = model.TimeStep;
      if (const char* dt = std::getenv("PAMTK_DT"))
        options.TimeStep = std::atof(dt);
      if (const char* theta = std::getenv("PAMTK_THETA"))
        options.Theta = std::atof(theta);
    }
    NetworkSolver solver(model.Net, options, model.InitialPressure);
    const svoned::DeckResult r = svoned::RunDeck(solver, model);
    const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf(
      "%s (%s): %zu segments, %.3f s simulated (the deck's end time %.3f s), %ld steps, %.3g cell "
      "updates, wall %.3f s, %.3g cell updates/s, %.2fx real time\n",
      argv[1], implicit ? "implicit" : "explicit", model.Net.Vessels.size(), r.Times.back(),
      model.EndTime, r.Steps, double(r.NodeUpdates), wall, double(r.NodeUpdates) / wall,
      wall / r.Times.back());
    if (implicit)
      std::printf("  implicit: dt %.3g s, theta %.3g, %.3f Newton iterations per step\n",
        options.TimeStep, options.Theta, double(solver.ImplicitIterations()) / double(r.Steps));
    std::printf("  %s: inflow %.8g, outflow %.8g (in - out) / in = %.3g; simulated %.3f s%s\n",
      model.Steady ? "steady, final flows [m^3/s]" : "last cycle's volumes [m^3]", r.InflowVolume,
      r.OutflowVolume, (r.InflowVolume - r.OutflowVolume) / r.InflowVolume, r.Times.back(),
      model.UntilPeriodic && !model.Steady ? (", periodic to " + Num(r.PeriodicChange)).c_str()
                                           : "");
    if (argc > 2)
    {
      std::ofstream out(argv[2]);
      out << "Segment,End,PressureMean,PressureMin,PressureMax,FlowMean,FlowMin,FlowMax\n";
      out.precision(17);
      for (std::size_t k = 0; k < model.Net.Vessels.size(); ++k)
        for (int e = 0; e < 2; ++e)
        {
          const svoned::EndStatistics& s = r.Statistics[k][e];
          out << model.Net.Vessels[k].Name << (e ? ",outlet," : ",inlet,") << s.PressureMean << ','
              << s.PressureMin << ',' << s.PressureMax << ',' << s.FlowMean << ',' << s.FlowMin
              << ',' << s.FlowMax << '\n';
        }
    }
    if (argc > 3)
    {
      std::ofstream out(argv[3]);
      out.precision(12);
      out << "Time";
      for (std::size_t k = 0; k < model.Net.Vessels.size(); ++k)
        for (const char* e : { "_inlet", "_outlet" })
          out << ',' << model.Net.Vessels[k].Name << e << "_Pressure," << model.Net.Vessels[k].Name
              << e << "_Flow";
      out << '\n';
      for (std::size_t i = 0; i < r.Times.size(); ++i)
      {
        out << r.Times[i];
        for (const auto& v : r.Ends[i])
          out << ',' << v[0] << ',' << v[1] << ',' << v[2] << ',' << v[3];
        out << '\n';
      }
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << argv[1] << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}

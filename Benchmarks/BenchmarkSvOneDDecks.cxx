// svOneDSolver's decks run by pamtk: wall time, time steps, cell updates per second, and the
// per-segment statistics of the last cycle (the columns of `pamtk hemodynamics`' segments.csv).
//   pamtkBenchmarkSvOneDDecks DECK.in [segments.csv [waveforms.csv]]
#include "SvOneDDeck.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

using namespace pamtk::hemo;

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::cerr << "usage: pamtkBenchmarkSvOneDDecks DECK.in [segments.csv [waveforms.csv]]\n";
    return 2;
  }
  try
  {
    const svoned::DeckModel model = svoned::ToNetwork(svoned::ReadDeckFile(argv[1]));
    const auto t0 = std::chrono::steady_clock::now();
    NetworkSolver solver(model.Net, {}, model.InitialPressure);
    const svoned::DeckResult r = svoned::RunDeck(solver, model);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s: %zu segments, %.3f s simulated, %ld steps, %.3g cell updates, wall %.3f s, "
                "%.3g cell updates/s, %.1fx real time\n",
      argv[1], model.Net.Vessels.size(), model.EndTime, r.Steps, double(r.NodeUpdates), wall,
      double(r.NodeUpdates) / wall, wall / model.EndTime);
    std::printf("  last cycle: inflow %.8g m^3, outflow %.8g m^3 (steady: flows [m^3/s])\n",
      r.InflowVolume, r.OutflowVolume);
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

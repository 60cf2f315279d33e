// The shared core layer and the cores' new steps against known answers: Common/Core's grid,
// tet measure, vectors and large arrays; the bioimpedance sweep (ImpedanceSweep.h) on a bar whose
// impedance is L / (C A) exactly for P1, its material and electrode steps and their errors; the
// graph -> network step of the hemodynamics core (GraphNetwork.h): lengths, Moens-Korteweg wave
// speed, the Young-Tsai stenosis loss, inlets, outlets and junctions.
#include "BodyParts.h"
#include "ElectrodeTissues.h"
#include "FrequencyGroups.h"
#include "GraphNetwork.h"
#include "ImageGrid.h"
#include "ImpedanceSweep.h"
#include "LargeArrays.h"
#include "PhysicalConstants.h"
#include "TetMesh.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

namespace bio = pamtk::bioimpedance;
namespace hemo = pamtk::hemo;

namespace
{
/// A bar [0, L] x [0, 1] x [0, 1] of n x 1 x 1 cubes, 6 positively oriented tets each, material
/// 1; the faces at x = 0 and x = L as electrodes 0 and 1.
struct Bar
{
  pamtk::TetMesh Mesh;
  std::vector<std::pair<std::array<int, 3>, int>> EndFaces;
};

Bar MakeBar(double L, int n)
{
  Bar b;
  auto id = [&](int i, int j, int k) { return (k * 2 + j) * (n + 1) + i; };
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= n; ++i)
        b.Mesh.Points.push_back({ L * i / n, double(j), double(k) });
  const int paths[6][2] = { { 1, 3 }, { 1, 5 }, { 2, 3 }, { 2, 6 }, { 4, 5 }, { 4, 6 } };
  for (int i = 0; i < n; ++i)
  {
    auto corner = [&](int bits) { return id(i + (bits & 1), (bits >> 1) & 1, (bits >> 2) & 1); };
    for (const auto& p : paths)
    {
      std::array<int, 4> t = { corner(0), corner(p[0]), corner(p[1]), corner(7) };
      if (pamtk::MeasureTet(
            b.Mesh.Points[t[0]], b.Mesh.Points[t[1]], b.Mesh.Points[t[2]], b.Mesh.Points[t[3]])
            .SixVolume < 0.0)
        std::swap(t[2], t[3]);
      b.Mesh.Tets.push_back(t);
      b.Mesh.Materials.push_back(1);
    }
  }
  for (int e = 0; e < 2; ++e)
  {
    const int i = e == 0 ? 0 : n;
    b.EndFaces.push_back({ { id(i, 0, 0), id(i, 1, 0), id(i, 1, 1) }, e });
    b.EndFaces.push_back({ { id(i, 0, 0), id(i, 1, 1), id(i, 0, 1) }, e });
  }
  return b;
}

template <class F>
std::string ErrorOf(F&& f)
{
  try
  {
    f();
  }
  catch (const std::exception& e)
  {
    return e.what();
  }
  return "";
}
}

TEST(CommonCore, GridIndexAndCentre)
{
  pamtk::Grid<int> g;
  g.Dimensions = { 3, 4, 5 };
  g.Origin = { 1.0, 2.0, 3.0 };
  g.Spacing = { 0.5, 1.0, 2.0 };
  EXPECT_EQ(g.Count(), 60u);
  EXPECT_EQ(g.Index(2, 3, 4), 59u);
  EXPECT_EQ(g.Index(1, 0, 1), 13u);
  const auto c = g.Centre(2, 1, 3);
  EXPECT_DOUBLE_EQ(c[0], 2.0);
  EXPECT_DOUBLE_EQ(c[1], 3.0);
  EXPECT_DOUBLE_EQ(c[2], 9.0);
}

TEST(CommonCore, TetMeasureAndConstants)
{
  const pamtk::TetMeasure unit =
    pamtk::MeasureTet({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 });
  EXPECT_DOUBLE_EQ(unit.SixVolume, 1.0);
  EXPECT_DOUBLE_EQ(unit.LongestEdge, std::sqrt(2.0));
  EXPECT_FALSE(unit.Flat());
  EXPECT_LT(pamtk::MeasureTet({ 0, 0, 0 }, { 0, 1, 0 }, { 1, 0, 0 }, { 0, 0, 1 }).SixVolume, 0.0);
  EXPECT_TRUE(pamtk::MeasureTet({ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 1e-13 }).Flat());
  EXPECT_EQ(pamtk::BloodDensity, 1050.0);
  EXPECT_EQ(pamtk::DefaultBodyPartBorders[3], 0.530);
  EXPECT_STREQ(pamtk::DefaultBodyPartNames[3], "Pelvis");
  EXPECT_STREQ(pamtk::ElectrodeGel.Name, "Electrode Gel");
}

namespace
{
/// The VmFlags of the mapping holding `address` (/proc/self/smaps), "" where there is none.
std::string MappingFlags(const void* address)
{
  std::ifstream smaps("/proc/self/smaps");
  const auto at = reinterpret_cast<std::uintptr_t>(address);
  bool inside = false;
  for (std::string line; std::getline(smaps, line);)
  {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream range(line);
    if (std::isxdigit(static_cast<unsigned char>(line[0])) &&
      (range >> std::hex >> begin >> dash >> end) && dash == '-')
      inside = begin <= at && at < end;
    else if (inside && line.rfind("VmFlags:", 0) == 0)
      return line;
  }
  return "";
}

/// Whether the kernel gives huge pages on request (Debian: "always [madvise] never").
bool HugePagesOnRequest()
{
  std::ifstream setting("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string text;
  std::getline(setting, text);
  return text.find("[madvise]") != std::string::npos || text.find("[always]") != std::string::npos;
}
}

TEST(CommonCore, LargeArraysHoldTheValuesAndAskForHugePages)
{
  const std::size_t small = 1000, large = (std::size_t(64) << 20) / sizeof(double);
  for (std::size_t n : { small, large })
  {
    auto v = pamtk::LargeVector<double>(n, 2.5);
    ASSERT_EQ(v.size(), n);
    EXPECT_EQ(v.front(), 2.5);
    EXPECT_EQ(v.back(), 2.5);
    v[n / 2] = -1.0;
    const auto copy = pamtk::LargeCopy(v);
    EXPECT_EQ(copy, v);
    // Room already held is reused (its pages are touched): assign's semantics.
    const double* before = v.data();
    pamtk::AssignLarge(v, n / 2, 7.0);
    EXPECT_EQ(v.data(), before);
    EXPECT_EQ(v.size(), n / 2);
    EXPECT_EQ(v.back(), 7.0);
    std::vector<int> filled{ 1, 2, 3 };
    pamtk::ReserveLarge(filled, n);
    EXPECT_GE(filled.capacity(), n);
    EXPECT_EQ(filled, (std::vector<int>{ 1, 2, 3 }));
  }
  if (!HugePagesOnRequest())
  {
    std::cout << "transparent huge pages are off on this kernel: only the values checked\n";
    return;
  }
  // The advice is on the mapping ("hg" in its VmFlags), whether or not the kernel then finds free
  // huge pages.
  const auto v = pamtk::LargeVector<double>(large);
  EXPECT_NE(MappingFlags(v.data() + large / 2).find(" hg"), std::string::npos)
    << MappingFlags(v.data() + large / 2);
}

TEST(ImpedanceSweep, BarImpedanceIsLOverCAAtEveryFrequency)
{
  const double L = 4.0;
  const Bar bar = MakeBar(L, 8);
  const auto electrodes =
    bio::ElectrodesOfFaces(bar.Mesh.Tets, bar.Mesh.Points.size(), bar.EndFaces);
  ASSERT_EQ(electrodes.size(), 2u);
  EXPECT_EQ(electrodes[0].size(), 2u);
  const auto materials = bio::ResolveMaterials({ 1 }, {}, { { 1, 0.5, 1e4 } });
  bio::SweepOptions options;
  options.Frequencies = { 1e3, 1e4, 1e5, 1e6 };
  options.FieldFrequency = 2;
  int calls = 0;
  double last = 0.0;
  const bio::SweepResult r = bio::RunSweep(bar.Mesh, electrodes, materials, options,
    [&](double f)
    {
      EXPECT_GT(f, last);
      last = f;
      ++calls;
    });
  EXPECT_EQ(calls, 5); // the set-up, then each frequency
  EXPECT_DOUBLE_EQ(last, 1.0);
  ASSERT_EQ(r.Rows.size(), 4u);
  ASSERT_EQ(r.Pairs.size(), 1u);
  for (const bio::FrequencyResult& row : r.Rows)
  {
    const bio::Complex c = materials.at(1).At(row.Frequency);
    const bio::Complex expected = L / (c * 1.0);
    EXPECT_NEAR(std::abs(row.Impedance[0] - expected) / std::abs(expected), 0.0, 1e-8)
      << row.Frequency;
  }
  EXPECT_EQ(r.Field.Potential.size(), bar.Mesh.Points.size());
  EXPECT_EQ(r.FieldConductivity[0], materials.at(1).At(1e5));
  EXPECT_NEAR(r.ElectrodeArea[0], 1.0, 1e-12);
}

// FrequencyGroups: run by ctest on one rank (the serial sweep itself) and, as
// FrequencyGroups.TwoRanks and .FourRanks, under mpirun -np 2 and 4 (each group of ranks a block
// of the frequencies, each frequency distributed over its group's ranks).
/// The bar of MakeBar(4, 8) with its end electrodes, of a fixed material (0.5 S/m, eps_r 1e4).
struct BarProblem
{
  Bar B = MakeBar(4.0, 8);
  std::vector<bio::Electrode> Electrodes =
    bio::ElectrodesOfFaces(B.Mesh.Tets, B.Mesh.Points.size(), B.EndFaces);
  std::map<int, bio::MaterialProperty> Materials =
    bio::ResolveMaterials({ 1 }, {}, { { 1, 0.5, 1e4 } });
};

TEST(FrequencyGroups, EveryRankEndsWithTheSerialSweep)
{
  const BarProblem problem;
  const Bar& bar = problem.B;
  const auto& electrodes = problem.Electrodes;
  const auto& materials = problem.Materials;
  bio::SweepOptions options;
  options.Frequencies = { 1e3, 3e3, 1e4, 3e4, 1e5 };
  options.FieldFrequency = 3;
  const bio::SweepResult serial = bio::RunSweep(bar.Mesh, electrodes, materials, options);
  const auto [rank, size] = bio::WorldRankAndSize();
  // One group of every rank (each frequency distributed), one rank per group, and groups of
  // two ranks when there are four ranks or more.
  std::vector<int> groupings = { 1, size };
  if (size >= 4 && size % 2 == 0)
    groupings.push_back(size / 2);
  for (int groups : groupings)
  {
    const bio::SweepResult split =
      bio::RunSweepInFrequencyGroups(bar.Mesh, electrodes, materials, options, groups);
    ASSERT_EQ(split.Rows.size(), serial.Rows.size());
    ASSERT_EQ(split.Pairs, serial.Pairs);
    double worst = 0.0;
    for (std::size_t k = 0; k < serial.Rows.size(); ++k)
    {
      EXPECT_EQ(split.Rows[k].Frequency, serial.Rows[k].Frequency);
      ASSERT_EQ(split.Rows[k].Impedance.size(), 1u);
      const bio::Complex a = split.Rows[k].Impedance[0], b = serial.Rows[k].Impedance[0];
      worst = std::max(worst, std::abs(a - b) / std::abs(b));
    }
    EXPECT_LT(worst, 1e-8) << groups;
    ASSERT_EQ(split.Field.Potential.size(), serial.Field.Potential.size());
    double scale = 0.0, field = 0.0;
    for (std::size_t i = 0; i < serial.Field.Potential.size(); ++i)
    {
      scale = std::max(scale, std::abs(serial.Field.Potential[i]));
      field = std::max(field, std::abs(split.Field.Potential[i] - serial.Field.Potential[i]));
    }
    EXPECT_LT(field, 1e-8 * scale) << groups;
    ASSERT_EQ(split.Field.Current.size(), serial.Field.Current.size());
    for (std::size_t t = 0; t < serial.Field.Current.size(); ++t)
      for (std::size_t d = 0; d < 3; ++d)
        EXPECT_NEAR(std::abs(split.Field.Current[t][d] - serial.Field.Current[t][d]), 0.0,
          1e-8 * std::abs(serial.Field.Current[t][0]));
    EXPECT_EQ(split.FieldConductivity, serial.FieldConductivity);
    // The field's solve figures are those of its frequency's row, on every rank.
    EXPECT_EQ(split.Field.Iterations, split.Rows[3].Iterations);
    EXPECT_EQ(split.Field.Method, split.Rows[3].Method);
    EXPECT_EQ(split.Field.RelativeResidual, split.Rows[3].Residual);
    EXPECT_EQ(split.Ground, serial.Ground);
    EXPECT_EQ(split.ElectrodeArea, serial.ElectrodeArea);
    if (rank == 0)
      std::cout << "measured: " << size << " ranks, " << groups
                << " groups, largest |Z - Z serial| / |Z serial| " << worst << ", potential "
                << field / scale << " of its largest\n";
  }
}

TEST(FrequencyGroups, BadGroupsAndFailuresAreErrorsOnEveryRank)
{
  const BarProblem problem;
  const Bar& bar = problem.B;
  const auto& electrodes = problem.Electrodes;
  const auto& materials = problem.Materials;
  bio::SweepOptions options;
  options.Frequencies = { 1e3, 1e4, 1e5, 1e6 };
  const auto [rank, size] = bio::WorldRankAndSize();
  auto run = [&](const pamtk::TetMesh& mesh, const bio::SweepOptions& o, int groups)
  { bio::RunSweepInFrequencyGroups(mesh, electrodes, materials, o, groups); };
  if (size == 1)
  {
    // One rank: the serial sweep, whatever the groups.
    EXPECT_EQ(ErrorOf([&] { run(bar.Mesh, options, 2); }), "");
    return;
  }
  EXPECT_THROW(run(bar.Mesh, options, size + 1), std::invalid_argument);
  EXPECT_NE(
    ErrorOf([&] { run(bar.Mesh, options, size + 1); }).find("give a divisor"), std::string::npos);
  bio::SweepOptions few = options;
  few.Frequencies.resize(std::size_t(size - 1));
  EXPECT_NE(ErrorOf([&] { run(bar.Mesh, few, size); }).find("give at most"), std::string::npos);
  // Rank 1 holding another mesh (as pvbatch's pieces would).
  pamtk::TetMesh other = bar.Mesh;
  if (rank == 1)
    other.Points[0][0] += 1e-3;
  EXPECT_NE(ErrorOf([&] { run(other, options, size); }).find("whole mesh"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { run(other, options, 1); }).find("whole mesh"), std::string::npos);
  // A frequency only the last rank's block holds fails there: every rank throws its error.
  bio::SweepOptions beyond = options;
  beyond.Frequencies.back() = 2.0 * bio::MaximumFrequency;
  EXPECT_THROW(run(bar.Mesh, beyond, size), std::invalid_argument);
  const std::string e = ErrorOf([&] { run(bar.Mesh, beyond, size); });
  EXPECT_NE(e.find("On rank " + std::to_string(size - 1)), std::string::npos) << e;
  EXPECT_NE(e.find("beyond"), std::string::npos) << e;
  // In one distributed group, every rank throws the sweep's own error.
  EXPECT_NE(ErrorOf([&] { run(bar.Mesh, beyond, 1); }).find("beyond"), std::string::npos);
  // And the job goes on: a good sweep after the failures.
  EXPECT_EQ(ErrorOf([&] { run(bar.Mesh, options, size); }), "");
}

TEST(ImpedanceSweep, MaterialsByNameElectrodeTissuesAndErrors)
{
  const auto m =
    bio::ResolveMaterials({ 0, 1, 2 }, { "Muscle", "Electrode Gel", "Electrode Metal" });
  EXPECT_FALSE(m.at(0).Fixed);
  EXPECT_TRUE(m.at(1).Fixed);
  EXPECT_EQ(m.at(1).Sigma, pamtk::ElectrodeGel.Conductivity);
  EXPECT_EQ(m.at(2).EpsR, pamtk::ElectrodeMetal.RelativePermittivity);
  EXPECT_NE(ErrorOf(
              [] {
                bio::ResolveMaterials({ 0, 7 }, { "Muscle" });
              })
              .find("No electrical properties for material(s) 7"),
    std::string::npos);
  EXPECT_NE(ErrorOf(
              [] {
                bio::ResolveMaterials({ 3 }, {}, { { 3, -1.0, 1.0 } });
              })
              .find("Row 0 of the material table"),
    std::string::npos);
  // The user's row overrides the name.
  EXPECT_TRUE(bio::ResolveMaterials({ 0 }, { "Muscle" }, { { 0, 1.0, 1.0 } }).at(0).Fixed);
}

TEST(ImpedanceSweep, ElectrodeAndContactErrors)
{
  const Bar bar = MakeBar(2.0, 2);
  auto inner = bar.EndFaces;
  inner[0].first = { bar.Mesh.Tets[0][0], bar.Mesh.Tets[0][1], bar.Mesh.Tets[0][3] };
  const std::string e =
    ErrorOf([&] { bio::ElectrodesOfFaces(bar.Mesh.Tets, bar.Mesh.Points.size(), inner); });
  EXPECT_TRUE(e.find("inside the mesh") != std::string::npos ||
    e.find("not a face of the mesh") != std::string::npos)
    << e;
  EXPECT_TRUE(bio::ContactImpedances(2, 0.0, {}).empty());
  EXPECT_EQ(bio::ContactImpedances(3, 0.01, { { 1, 0.02 } })[1], 0.02);
  EXPECT_NE(ErrorOf(
              [] {
                bio::ContactImpedances(2, 0.01, { { 5, 0.02 } });
              })
              .find("electrode 5"),
    std::string::npos);
  // Marked tets: the boundary faces of the first cell's 6 tets (2 end + 4 side triangles).
  std::vector<int> marked(bar.Mesh.Tets.size(), -1);
  for (int t = 0; t < 6; ++t)
    marked[std::size_t(t)] = 0;
  const auto surfaces = bio::ElectrodeSurfaces(bar.Mesh.Tets, marked, bar.Mesh.Points.size());
  ASSERT_EQ(surfaces.size(), 1u);
  EXPECT_EQ(surfaces[0].size(), 10u); // the end (2), four sides (2 each)
  const auto electrodes =
    bio::ElectrodesOfFaces(bar.Mesh.Tets, bar.Mesh.Points.size(), bar.EndFaces);
  const auto materials = bio::ResolveMaterials({ 1 }, { "", "Muscle" });
  bio::SweepOptions o;
  EXPECT_NE(
    ErrorOf([&] { bio::RunSweep(bar.Mesh, electrodes, materials, o); }).find("No frequency"),
    std::string::npos);
  o.Frequencies = { 2e11 };
  EXPECT_NE(ErrorOf([&] { bio::RunSweep(bar.Mesh, electrodes, materials, o); }).find("beyond"),
    std::string::npos);
  o.Frequencies = { 5e4 };
  o.Pairs = { { 0, 0 } };
  EXPECT_NE(ErrorOf([&] { bio::RunSweep(bar.Mesh, electrodes, materials, o); }).find("twice"),
    std::string::npos);
  o.Pairs.clear();
  o.Anisotropy = { { 1, 2.0 } };
  EXPECT_NE(
    ErrorOf([&] { bio::RunSweep(bar.Mesh, electrodes, materials, o); }).find("FibreDirection"),
    std::string::npos);
}

TEST(GraphNetwork, VesselsNodesAndWallModels)
{
  // A Y: vessel 0 from point 10 to the junction 11, vessels 1 and 2 from 11 to 12 and 13.
  auto vessel = [](long long a, long long b, double length, double radius)
  {
    hemo::GraphVessel v;
    v.Points = { a, (a + b) * 100, b };
    v.Positions = { { 0, 0, 0 }, { 0.5 * length, 0, 0 }, { length, 0, 0 } };
    v.Values["Radius"] = radius;
    return v;
  };
  std::vector<hemo::GraphVessel> vessels = { vessel(10, 11, 0.1, 0.01), vessel(11, 12, 0.05, 0.005),
    vessel(11, 13, 0.04, 0.005) };
  vessels[1].Values["YoungModulus"] = 4e5;
  vessels[1].Values["WallThickness"] = 5e-4;
  vessels[2].Values["StenosisDiameterFactor"] = 0.5;
  vessels[2].Values["Length"] = 0.08; // the given length wins over the polyline's
  hemo::GraphNetworkOptions o;
  o.CellSize = 0.01;
  o.DefaultWaveSpeed = 6.0;
  o.InletTable.Times = { 0.0 };
  o.InletTable.Values = { 1e-6 };
  o.Outlet = hemo::OutletModel::Windkessel;
  o.WindkesselR1 = 1e8;
  o.WindkesselR2 = 1e9;
  o.WindkesselC = 1e-10;
  o.OutletValue = [](long long p, const std::string& name, double fallback)
  { return p == 13 && name == "WindkesselR2" ? 2e9 : fallback; };
  const hemo::GraphNetwork g = hemo::BuildGraphNetwork(vessels, o);
  ASSERT_EQ(g.Net.Vessels.size(), 3u);
  ASSERT_EQ(g.Net.Nodes.size(), 4u);
  const auto& v0 = g.Net.Vessels[0];
  EXPECT_EQ(v0.Cells, 10);
  EXPECT_DOUBLE_EQ(v0.Wall.C0, 6.0);
  EXPECT_NEAR(v0.Wall.S0, M_PI * 1e-4, 1e-15);
  EXPECT_EQ(g.Net.Nodes[std::size_t(v0.StartNode)].Kind, hemo::NodeKind::InletFlow);
  EXPECT_EQ(g.Net.Nodes[std::size_t(v0.EndNode)].Kind, hemo::NodeKind::Junction);
  // Moens-Korteweg: c = sqrt(E h / (2 rho r)).
  EXPECT_NEAR(
    g.Net.Vessels[1].Wall.C0, std::sqrt(4e5 * 5e-4 / (2 * pamtk::BloodDensity * 0.005)), 1e-12);
  // The stenosis: S0 a quarter, the Young-Tsai loss Kt rho / 2 (1/S_s - 1/S_0)^2.
  const auto& v2 = g.Net.Vessels[2];
  const double s0 = M_PI * 0.005 * 0.005;
  EXPECT_NEAR(v2.Wall.S0, 0.25 * s0, 1e-15);
  EXPECT_NEAR(
    v2.EndLoss, 0.5 * 1.52 * pamtk::BloodDensity * std::pow(4.0 / s0 - 1.0 / s0, 2), 1e-3);
  EXPECT_DOUBLE_EQ(v2.Length, 0.08);
  EXPECT_DOUBLE_EQ(g.Abscissa[2].back(), 0.08);
  const auto& outlet = g.Net.Nodes[std::size_t(v2.EndNode)];
  EXPECT_EQ(outlet.Kind, hemo::NodeKind::OutletWindkessel);
  EXPECT_EQ(outlet.R2, 2e9);
  EXPECT_EQ(g.Net.Nodes[std::size_t(g.Net.Vessels[1].EndNode)].R2, 1e9);
  EXPECT_NO_THROW(g.Net.Validate());

  vessels[0].Values["Radius"] = 0.0;
  EXPECT_NE(ErrorOf([&] { hemo::BuildGraphNetwork(vessels, o); }).find("Vessel 0 has radius 0"),
    std::string::npos);
  vessels[0].Points.resize(1);
  EXPECT_NE(ErrorOf([&] { hemo::BuildGraphNetwork(vessels, o); }).find("fewer than 2 points"),
    std::string::npos);
}

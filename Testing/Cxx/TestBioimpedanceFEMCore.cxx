// P1 bioimpedance FEM against analytic answers: a bar with full end electrodes (the exact
// potential is linear, which P1 reproduces), a series bar of two materials, reciprocity of a
// four-electrode measurement, errors.
#include "BioimpedanceFEM.h"
#include "TissueProperties.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>

using namespace pamtk::bioimpedance;

namespace
{
/// A box [0, L] x [0, W] x [0, H] of n[0] x n[1] x n[2] cubes, each split into 6 tets around
/// its main diagonal (conforming), positively oriented; conductivity by the cell centre's x.
ConductorMesh Box(double L, double W, double H, std::array<int, 3> n,
  const std::function<Complex(double)>& conductivity)
{
  ConductorMesh m;
  auto id = [&](int i, int j, int k) { return (k * (n[1] + 1) + j) * (n[0] + 1) + i; };
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i)
        m.Points.push_back({ L * i / n[0], W * j / n[1], H * k / n[2] });
  // The 6 paths from corner 0 to corner 7 of a cube (bits x = 1, y = 2, z = 4).
  const int paths[6][2] = { { 1, 3 }, { 1, 5 }, { 2, 3 }, { 2, 6 }, { 4, 5 }, { 4, 6 } };
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        auto corner = [&](int bits)
        { return id(i + (bits & 1), j + ((bits >> 1) & 1), k + ((bits >> 2) & 1)); };
        for (const auto& p : paths)
        {
          std::array<int, 4> t = { corner(0), corner(p[0]), corner(p[1]), corner(7) };
          const auto& a = m.Points[t[0]];
          double e[3][3];
          for (int r = 0; r < 3; ++r)
            for (int d = 0; d < 3; ++d)
              e[r][d] = m.Points[t[r + 1]][d] - a[d];
          const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
            e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
            e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
          if (det < 0.0)
            std::swap(t[2], t[3]);
          m.Tets.push_back(t);
          m.Conductivity.push_back(conductivity(L * (i + 0.5) / n[0]));
        }
      }
  return m;
}

/// The tet faces of the box mesh lying in the plane where coordinate `axis` is `value` (the
/// box's faces there), with their centroid's x in (x0, x1).
Electrode FacesOnPlane(
  const ConductorMesh& m, int axis, double value, double x0 = -1e300, double x1 = 1e300)
{
  Electrode faces;
  for (const auto& t : m.Tets)
    for (int skip = 0; skip < 4; ++skip)
    {
      std::array<int, 3> f;
      int c = 0;
      bool on = true;
      double cx = 0.0;
      for (int a = 0; a < 4; ++a)
        if (a != skip)
        {
          f[c++] = t[a];
          on = on && std::abs(m.Points[t[a]][axis] - value) < 1e-12;
          cx += m.Points[t[a]][0] / 3.0;
        }
      if (on && cx > x0 && cx < x1)
        faces.push_back(f);
    }
  return faces;
}

/// The box's end faces at x = x0.
Electrode FacesAtX(const ConductorMesh& m, double x0)
{
  return FacesOnPlane(m, 0, x0);
}
}

TEST(BioimpedanceFEM, BarWithEndElectrodesIsExact)
{
  // A 0.3 x 0.04 x 0.03 m bar of muscle at 50 kHz: Z = L / (sigma* A) to 1e-8, phase -4.56 deg.
  const auto tissues =
    ReadColeColeTable(PAMTK_SOURCE_DIR "/Filters/Bioimpedance/Data/gabriel1996_colecole.tsv");
  const Complex sigma = ComplexConductivity(tissues.at("Muscle"), 50e3);
  const double L = 0.3, W = 0.04, H = 0.03;
  const ConductorMesh m = Box(L, W, H, { 12, 3, 2 }, [&](double) { return sigma; });
  const std::vector<Electrode> electrodes = { FacesAtX(m, L), FacesAtX(m, 0.0) };
  Injection in;
  in.Current = 1e-3;
  const FieldSolution s = SolveInjection(m, electrodes, in);
  const Complex z = TransferImpedance(s, 0, 1, in);
  const Complex exact = L / (sigma * W * H);
  const double phase = std::arg(z) * 180.0 / M_PI;
  std::cout << "measured: bar Z = " << z.real() << " " << z.imag() << "j ohm (exact "
            << exact.real() << " " << exact.imag() << "j), phase " << phase << " deg, residual "
            << s.RelativeResidual << "\n";
  EXPECT_LT(std::abs(z / exact - 1.0), 1e-8);
  EXPECT_NEAR(phase, -4.56, 0.01);
  // The current density is uniform, I0 / A along -x... from the source (x = L) to the sink.
  for (const auto& J : s.Current)
    ASSERT_LT(std::abs(J[0] + in.Current / (W * H)) / (in.Current / (W * H)), 1e-8);
}

TEST(BioimpedanceFEM, SeriesBarOfTwoMaterials)
{
  const Complex fat(0.0245, 2 * M_PI * 50e3 * VacuumPermittivity * 180.0);
  const Complex blood(0.7, 2 * M_PI * 50e3 * VacuumPermittivity * 5000.0);
  const double L = 0.2, W = 0.05, H = 0.05;
  const ConductorMesh m =
    Box(L, W, H, { 10, 2, 2 }, [&](double x) { return x < 0.12 ? fat : blood; });
  const std::vector<Electrode> electrodes = { FacesAtX(m, 0.0), FacesAtX(m, L) };
  const Injection in;
  const Complex z = TransferImpedance(SolveInjection(m, electrodes, in), 0, 1, in);
  const Complex exact = 0.12 / (fat * W * H) + 0.08 / (blood * W * H);
  std::cout << "measured: series bar Z = " << z << " ohm, exact " << exact << "\n";
  EXPECT_LT(std::abs(z / exact - 1.0), 1e-8);
}

TEST(BioimpedanceFEM, ReciprocityOfFourElectrodes)
{
  // Four electrodes in a line on one side of a bar (one mesh cell apart): swapping the current
  // and the measuring pairs gives the same Z (the measured potential is weighted as the
  // current is spread).
  const double L = 0.2, W = 0.04, H = 0.04;
  const Complex sigma(0.35, 0.03);
  const ConductorMesh m = Box(L, W, H, { 10, 4, 4 }, [&](double) { return sigma; });
  // Electrodes on the y = 0 face: four patches of faces by x range.
  auto patch = [&](double x0, double x1) { return FacesOnPlane(m, 1, 0.0, x0, x1); };
  const std::vector<Electrode> e = { patch(0.0, 0.02), patch(0.06, 0.08), patch(0.12, 0.14),
    patch(0.18, 0.2) };
  Injection a;
  a.Source = 0;
  a.Sink = 3;
  a.Ground = 0;
  Injection b;
  b.Source = 1;
  b.Sink = 2;
  b.Ground = 0;
  const Complex zab = TransferImpedance(SolveInjection(m, e, a), 1, 2, a);
  const Complex zba = TransferImpedance(SolveInjection(m, e, b), 0, 3, b);
  std::cout << "measured: Z(current 0-3, voltage 1-2) = " << zab << ", swapped " << zba << "\n";
  EXPECT_LT(std::abs(zab / zba - 1.0), 1e-8);
  EXPECT_GT(zab.real(), 0.0);
}

TEST(BioimpedanceFEM, BadInputIsAnError)
{
  ConductorMesh m = Box(0.1, 0.01, 0.01, { 4, 1, 1 }, [](double) { return Complex(1.0, 0.0); });
  const std::vector<Electrode> e = { FacesAtX(m, 0.0), FacesAtX(m, 0.1) };
  Injection in;
  EXPECT_THROW(SolveInjection(ConductorMesh{}, e, in), std::invalid_argument);
  EXPECT_THROW(SolveInjection(m, { e[0] }, in), std::invalid_argument);       // one electrode
  EXPECT_THROW(SolveInjection(m, { e[0], e[0] }, in), std::invalid_argument); // coincident
  in.Sink = 0;
  EXPECT_THROW(SolveInjection(m, e, in), std::invalid_argument); // same source and sink
  in.Sink = 1;
  ConductorMesh zero = m;
  zero.Conductivity[3] = 0.0; // a material without properties
  EXPECT_THROW(SolveInjection(zero, e, in), std::invalid_argument);
  ConductorMesh inverted = m;
  std::swap(inverted.Tets[0][0], inverted.Tets[0][1]);
  EXPECT_THROW(SolveInjection(inverted, e, in), std::invalid_argument);
  // Two disjoint bars: singular.
  ConductorMesh two = m;
  const int offset = int(m.Points.size());
  for (auto p : m.Points)
    two.Points.push_back({ p[0], p[1] + 1.0, p[2] });
  for (auto t : m.Tets)
    two.Tets.push_back({ t[0] + offset, t[1] + offset, t[2] + offset, t[3] + offset });
  two.Conductivity.insert(two.Conductivity.end(), m.Conductivity.begin(), m.Conductivity.end());
  EXPECT_THROW(SolveInjection(two, e, in), std::invalid_argument);
}

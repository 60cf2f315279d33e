// P1 bioimpedance FEM against analytic answers: a bar with full end electrodes (the exact
// potential is linear, which P1 reproduces), a series bar of two materials, concentric spheres
// under refinement, a Wenner array on a block approximating a half-space, current
// conservation, reciprocity of a four-electrode measurement, a frequency sweep reusing the
// multigrid, errors; the distributed solve against the serial one.
#include "BioimpedanceFEM.h"
#include "MeshPartition.h"
#include "ProcessGroup.h"
#include "TissueProperties.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <numeric>
#include <optional>
#include <random>

using namespace pamtk::bioimpedance;

namespace
{
double Det(const std::array<double, 3>& a, const std::array<double, 3>& b,
  const std::array<double, 3>& c, const std::array<double, 3>& d)
{
  double e[3][3];
  for (int dd = 0; dd < 3; ++dd)
  {
    e[0][dd] = b[dd] - a[dd];
    e[1][dd] = c[dd] - a[dd];
    e[2][dd] = d[dd] - a[dd];
  }
  return e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
    e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
    e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
}

/// A tensor grid of the coordinates xs x ys x zs, each cell split into 6 tets around its main
/// diagonal (conforming), positively oriented; conductivity by the cell centre's x.
ConductorMesh Grid(const std::vector<double>& xs, const std::vector<double>& ys,
  const std::vector<double>& zs, const std::function<Complex(double)>& conductivity)
{
  ConductorMesh m;
  const std::array<int, 3> n = { int(xs.size()) - 1, int(ys.size()) - 1, int(zs.size()) - 1 };
  auto id = [&](int i, int j, int k) { return (k * (n[1] + 1) + j) * (n[0] + 1) + i; };
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i)
        m.Points.push_back({ xs[i], ys[j], zs[k] });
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
          if (Det(m.Points[t[0]], m.Points[t[1]], m.Points[t[2]], m.Points[t[3]]) < 0.0)
            std::swap(t[2], t[3]);
          m.Tets.push_back(t);
          m.Conductivity.push_back(conductivity(0.5 * (xs[i] + xs[i + 1])));
        }
      }
  return m;
}

std::vector<double> Uniform(double length, int cells)
{
  std::vector<double> x;
  for (int i = 0; i <= cells; ++i)
    x.push_back(length * i / cells);
  return x;
}

/// A box [0, L] x [0, W] x [0, H] of n[0] x n[1] x n[2] equal cells.
ConductorMesh Box(double L, double W, double H, std::array<int, 3> n,
  const std::function<Complex(double)>& conductivity)
{
  return Grid(Uniform(L, n[0]), Uniform(W, n[1]), Uniform(H, n[2]), conductivity);
}

/// Coordinates over [-outer, outer]: spacing h within [-inner, inner], growing by `ratio` per
/// cell beyond it (the last cell ends exactly at +-outer).
std::vector<double> Graded(double inner, double outer, double h, double ratio)
{
  std::vector<double> half;
  for (double x = 0.0; x < inner - 1e-9 * h; x += h)
    half.push_back(x);
  half.push_back(inner);
  for (double step = h * ratio, x = inner; x < outer;)
  {
    x = (outer - x < 1.5 * step) ? outer : x + step;
    half.push_back(x);
    step *= ratio;
  }
  std::vector<double> xs;
  for (auto it = half.rbegin(); it != half.rend(); ++it)
    if (*it > 0.0)
      xs.push_back(-*it);
  xs.insert(xs.end(), half.begin(), half.end());
  return xs;
}

/// Concentric spherical shells a < c < b of conductivities s1 (r < c) and s2: an icosahedron
/// subdivided `subdivisions` times on the sphere, layers of prisms at geometric radii (`layers`
/// on each side of c), each prism split into 3 tets by the global-id rule (conforming).
/// Electrodes: the inner sphere (0) and the outer (1).
ConductorMesh Spheres(double a, double c, double b, int subdivisions, int layers, Complex s1,
  Complex s2, std::vector<Electrode>& electrodes)
{
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> v = { { -1, g, 0 }, { 1, g, 0 }, { -1, -g, 0 }, { 1, -g, 0 },
    { 0, -1, g }, { 0, 1, g }, { 0, -1, -g }, { 0, 1, -g }, { g, 0, -1 }, { g, 0, 1 },
    { -g, 0, -1 }, { -g, 0, 1 } };
  std::vector<std::array<int, 3>> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 },
    { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 },
    { 8, 6, 7 }, { 9, 8, 1 } };
  auto unit = [](std::array<double, 3> p)
  {
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return std::array<double, 3>{ p[0] / r, p[1] / r, p[2] / r };
  };
  for (auto& p : v)
    p = unit(p);
  for (int s = 0; s < subdivisions; ++s)
  {
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int i, int j)
    {
      const auto key = std::minmax(i, j);
      auto it = middle.find(key);
      if (it != middle.end())
        return it->second;
      v.push_back(unit({ v[i][0] + v[j][0], v[i][1] + v[j][1], v[i][2] + v[j][2] }));
      return middle[key] = int(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& t : f)
    {
      const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
      finer.push_back({ t[0], ab, ca });
      finer.push_back({ t[1], bc, ab });
      finer.push_back({ t[2], ca, bc });
      finer.push_back({ ab, bc, ca });
    }
    f = finer;
  }
  std::vector<double> radii;
  for (int l = 0; l <= layers; ++l)
    radii.push_back(a * std::pow(c / a, double(l) / layers));
  for (int l = 1; l <= layers; ++l)
    radii.push_back(c * std::pow(b / c, double(l) / layers));
  ConductorMesh m;
  const int nv = int(v.size());
  for (double r : radii)
    for (const auto& p : v)
      m.Points.push_back({ r * p[0], r * p[1], r * p[2] });
  for (std::size_t l = 0; l + 1 < radii.size(); ++l)
    for (auto t : f)
    {
      std::sort(t.begin(), t.end());
      const int o = int(l) * nv, i0 = o + t[0], i1 = o + t[1], i2 = o + t[2];
      for (std::array<int, 4> tet :
        { std::array<int, 4>{ i0, i1, i2, i2 + nv }, std::array<int, 4>{ i0, i1 + nv, i1, i2 + nv },
          std::array<int, 4>{ i0, i0 + nv, i1 + nv, i2 + nv } })
      {
        if (Det(m.Points[tet[0]], m.Points[tet[1]], m.Points[tet[2]], m.Points[tet[3]]) < 0.0)
          std::swap(tet[2], tet[3]);
        m.Tets.push_back(tet);
        m.Conductivity.push_back(radii[l] < c * (1.0 - 1e-12) ? s1 : s2);
      }
    }
  electrodes.assign(2, {});
  const int top = int(radii.size() - 1) * nv;
  for (const auto& t : f)
  {
    electrodes[0].push_back(t);
    electrodes[1].push_back({ top + t[0], top + t[1], top + t[2] });
  }
  return m;
}

Complex SpheresImpedance(double a, double c, double b, Complex s1, Complex s2)
{
  return (1.0 / a - 1.0 / c) / (4.0 * M_PI * s1) + (1.0 / c - 1.0 / b) / (4.0 * M_PI * s2);
}

/// The tet faces lying in the plane where coordinate `axis` is `value` (the grid's faces
/// there), those whose centroid `keep` accepts.
Electrode FacesOnPlane(const ConductorMesh& m, int axis, double value,
  const std::function<bool(const std::array<double, 3>&)>& keep = nullptr)
{
  Electrode faces;
  for (const auto& t : m.Tets)
    for (int skip = 0; skip < 4; ++skip)
    {
      std::array<int, 3> f;
      int c = 0;
      bool on = true;
      std::array<double, 3> centroid{};
      for (int a = 0; a < 4; ++a)
        if (a != skip)
        {
          f[c++] = t[a];
          on = on && std::abs(m.Points[t[a]][axis] - value) < 1e-12;
          for (int d = 0; d < 3; ++d)
            centroid[d] += m.Points[t[a]][d] / 3.0;
        }
      if (on && (!keep || keep(centroid)))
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

TEST(BioimpedanceFEM, CompleteElectrodeModelAddsTheContactImpedances)
{
  // The bar with contact impedances z0, z1 [ohm m^2] on its end electrodes: the two-electrode
  // Z = L / (sigma* A) + (z0 + z1) / A (the current is uniform, so P1 is exact again); with
  // four electrodes the complete electrode model is still reciprocal.
  const Complex sigma(0.35, 0.028);
  const double L = 0.3, W = 0.04, H = 0.03, z0 = 2e-3, z1 = 5e-3;
  const ConductorMesh m = Box(L, W, H, { 12, 3, 2 }, [&](double) { return sigma; });
  ConductorSystem system(m.Points, m.Tets, { FacesAtX(m, L), FacesAtX(m, 0.0) }, -1, { z0, z1 });
  Injection in;
  in.Current = 1e-3;
  const Complex z = TransferImpedance(system.Solve(m.Conductivity, in), 0, 1, in);
  const Complex exact = L / (sigma * W * H) + (z0 + z1) / (W * H);
  std::cout << "measured: bar with contact impedances Z = " << z << " ohm, exact " << exact << "\n";
  EXPECT_LT(std::abs(z / exact - 1.0), 1e-8);

  const ConductorMesh bar = Box(0.2, 0.04, 0.04, { 10, 4, 4 }, [&](double) { return sigma; });
  auto patch = [&](double x0, double x1)
  { return FacesOnPlane(bar, 1, 0.0, [&](const auto& c) { return c[0] > x0 && c[0] < x1; }); };
  ConductorSystem four(bar.Points, bar.Tets,
    { patch(0.0, 0.02), patch(0.06, 0.08), patch(0.12, 0.14), patch(0.18, 0.2) }, 0,
    { 1e-3, 2e-3, 3e-3, 4e-3 });
  Injection a, b;
  a.Sink = 3;
  b.Source = 1;
  b.Sink = 2;
  const Complex zab = TransferImpedance(four.Solve(bar.Conductivity, a), 1, 2, a);
  const Complex zba = TransferImpedance(four.Solve(bar.Conductivity, b), 0, 3, b);
  std::cout << "measured: complete electrode model, four electrodes: " << zab << ", swapped " << zba
            << "\n";
  EXPECT_LT(std::abs(zab / zba - 1.0), 1e-8);
  EXPECT_THROW(
    ConductorSystem(m.Points, m.Tets, { FacesAtX(m, L), FacesAtX(m, 0.0) }, -1, { z0, -1.0 }),
    std::invalid_argument);
}

TEST(BioimpedanceFEM, AnisotropicMuscleAlongAndAcrossItsFibres)
{
  // Muscle conducting 3x better along its fibres: a bar with fibres along its axis has
  // Z = L / (3 sigma* A); with fibres across it (y) Z = L / (sigma* A); both exact for P1.
  // Tilted fibres (30 deg in xy) keep the four-electrode measurement reciprocal.
  const Complex sigma(0.35, 0.028);
  const double L = 0.3, W = 0.04, H = 0.03;
  const ConductorMesh m = Box(L, W, H, { 12, 3, 2 }, [&](double) { return sigma; });
  ConductorSystem system(m.Points, m.Tets, { FacesAtX(m, L), FacesAtX(m, 0.0) });
  const Injection in;
  for (const auto& [direction, factor] : { std::pair{ std::array<double, 3>{ 1, 0, 0 }, 3.0 },
         std::pair{ std::array<double, 3>{ 0, 1, 0 }, 1.0 } })
  {
    Fibres fibres{ std::vector<std::array<double, 3>>(m.Tets.size(), direction),
      std::vector<Complex>(m.Tets.size(), 3.0 * sigma) };
    const FieldSolution s = system.Solve(m.Conductivity, in, {}, nullptr, &fibres);
    const Complex z = TransferImpedance(s, 0, 1, in);
    const Complex exact = L / (factor * sigma * W * H);
    std::cout << "measured: fibres (" << direction[0] << ", " << direction[1] << ", "
              << direction[2] << "): Z " << z << " ohm, exact " << exact << "\n";
    EXPECT_LT(std::abs(z / exact - 1.0), 1e-8);
    EXPECT_LT(s.GroundCurrent, 1e-9);
  }
  const ConductorMesh bar = Box(0.2, 0.04, 0.04, { 10, 4, 4 }, [&](double) { return sigma; });
  auto patch = [&](double x0, double x1)
  { return FacesOnPlane(bar, 1, 0.0, [&](const auto& c) { return c[0] > x0 && c[0] < x1; }); };
  ConductorSystem four(bar.Points, bar.Tets,
    { patch(0.0, 0.02), patch(0.06, 0.08), patch(0.12, 0.14), patch(0.18, 0.2) }, 0);
  Fibres tilted{ std::vector<std::array<double, 3>>(
                   bar.Tets.size(), { std::cos(M_PI / 6), std::sin(M_PI / 6), 0.0 }),
    std::vector<Complex>(bar.Tets.size(), 4.0 * sigma) };
  Injection a, b;
  a.Sink = 3;
  b.Source = 1;
  b.Sink = 2;
  const Complex zab =
    TransferImpedance(four.Solve(bar.Conductivity, a, {}, nullptr, &tilted), 1, 2, a);
  const Complex zba =
    TransferImpedance(four.Solve(bar.Conductivity, b, {}, nullptr, &tilted), 0, 3, b);
  std::cout << "measured: tilted fibres, four electrodes: " << zab << ", swapped " << zba << "\n";
  EXPECT_LT(std::abs(zab / zba - 1.0), 1e-8);
  Fibres wrong = tilted;
  wrong.Direction[5] = { 2.0, 0.0, 0.0 };
  EXPECT_THROW(four.Solve(bar.Conductivity, a, {}, nullptr, &wrong), std::invalid_argument);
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

TEST(BioimpedanceFEM, ConcentricSpheresConvergeToTheAnalyticImpedance)
{
  // Radial current between spheres a = 1 cm and b = 4 cm, muscle inside c = 2 cm and a fat-like
  // shell outside: Z = (1/a - 1/c) / (4 pi s1) + (1/c - 1/b) / (4 pi s2). The electrodes are
  // inscribed polyhedra, so the error (from them and from P1) falls as the mesh is refined.
  const auto tissues =
    ReadColeColeTable(PAMTK_SOURCE_DIR "/Filters/Bioimpedance/Data/gabriel1996_colecole.tsv");
  const Complex s1 = ComplexConductivity(tissues.at("Muscle"), 50e3);
  const Complex s2 = ComplexConductivity(tissues.at("Fat (Not Infiltrated)"), 50e3);
  const double a = 0.01, c = 0.02, b = 0.04;
  const Complex exact = SpheresImpedance(a, c, b, s1, s2);
  double previous = 1e300;
  for (const auto& [subdivisions, layers] :
    { std::pair{ 1, 2 }, std::pair{ 2, 4 }, std::pair{ 3, 8 } })
  {
    std::vector<Electrode> e;
    const ConductorMesh m = Spheres(a, c, b, subdivisions, layers, s1, s2, e);
    Injection in;
    const FieldSolution s = SolveInjection(m, e, in);
    const double error = std::abs(TransferImpedance(s, 0, 1, in) / exact - 1.0);
    std::cout << "measured: spheres, " << m.Tets.size() << " tets: Z "
              << TransferImpedance(s, 0, 1, in) << " ohm for " << exact << ", error " << error
              << ", " << s.Iterations << " COCG iterations\n";
    EXPECT_LT(error, 0.6 * previous);
    previous = error;
  }
  EXPECT_LT(previous, 0.01);
}

TEST(BioimpedanceFEM, WennerArrayOnAHalfSpace)
{
  // Four electrodes a = 2 cm apart in a line on top of a block 24a x 20a x 10a (a half-space
  // for them): current in and out by the outer two, Delta V = I / (2 pi sigma a) between the
  // inner two. Electrodes are the 8 faces around a grid node (a/4 wide); the grid is a/8 fine
  // around the line and grows by 1.25 per cell outwards.
  const Complex sigma(0.2, 0.02);
  const double a = 0.02, h = a / 8.0;
  std::vector<double> zs;
  for (double z : Graded(0.5 * a, 10.0 * a, h, 1.25))
    if (z <= 0.0)
      zs.push_back(z);
  const ConductorMesh m = Grid(Graded(2.0 * a, 12.0 * a, h, 1.25),
    Graded(0.5 * a, 10.0 * a, h, 1.25), zs, [&](double) { return sigma; });
  std::vector<Electrode> e;
  for (double x : { -1.5 * a, -0.5 * a, 0.5 * a, 1.5 * a })
    e.push_back(FacesOnPlane(
      m, 2, 0.0, [&](const auto& p) { return std::abs(p[0] - x) < h && std::abs(p[1]) < h; }));
  for (const auto& electrode : e)
    ASSERT_EQ(electrode.size(), 8u);
  Injection in;
  in.Source = 0;
  in.Sink = 3;
  in.Current = 1e-3;
  const FieldSolution s = SolveInjection(m, e, in);
  const Complex dv = TransferImpedance(s, 1, 2, in) * in.Current;
  const Complex exact = in.Current / (2.0 * M_PI * sigma * a);
  std::cout << "measured: Wenner on " << m.Tets.size() << " tets: Delta V " << dv << " V for "
            << exact << ", error " << std::abs(dv / exact - 1.0) << ", " << s.Iterations
            << " COCG iterations\n";
  EXPECT_LT(std::abs(dv / exact - 1.0), 0.03);
}

TEST(BioimpedanceFEM, CurrentIsConserved)
{
  // What enters by the source leaves by the sink: the current through the ground vertex (the
  // only other way out) is below 1e-10 I0 once COCG has converged to 1e-12.
  std::vector<Electrode> e;
  const ConductorMesh m =
    Spheres(0.01, 0.02, 0.04, 2, 4, Complex(0.35, 0.03), Complex(0.04, 1e-3), e);
  ConductorSystem system(m.Points, m.Tets, e);
  SolverOptions tight;
  tight.Tolerance = 1e-12;
  Injection in;
  in.Current = 2e-3;
  const FieldSolution s = system.Solve(m.Conductivity, in, tight);
  std::cout << "measured: current through the ground " << s.GroundCurrent << " I0, residual "
            << s.RelativeResidual << ", " << s.Iterations << " iterations\n";
  EXPECT_LT(s.GroundCurrent, 1e-10);
  EXPECT_LE(s.RelativeResidual, 1e-12);
}

TEST(BioimpedanceFEM, SweepReusesTheMultigridWithWarmStarts)
{
  // Muscle inside, dry skin outside (almost purely capacitive at tens of kHz) from 1 kHz to
  // 1 MHz: every frequency within 1.5% of the analytic Z on the same mesh, with the multigrid
  // of K(Re C + |Im C|) kept while the coefficients stay within a factor 10 and the earlier
  // solutions recycled.
  const auto tissues =
    ReadColeColeTable(PAMTK_SOURCE_DIR "/Filters/Bioimpedance/Data/gabriel1996_colecole.tsv");
  const double a = 0.01, c = 0.02, b = 0.04;
  std::vector<Electrode> e;
  ConductorMesh m = Spheres(a, c, b, 3, 8, 1.0, 1.0, e);
  ConductorSystem system(m.Points, m.Tets, e);
  std::vector<Complex> previous;
  int iterations = 0;
  for (int k = 0; k < 10; ++k)
  {
    const double f = 1e3 * std::pow(1e3, k / 9.0);
    const Complex s1 = ComplexConductivity(tissues.at("Muscle"), f);
    const Complex s2 = ComplexConductivity(tissues.at("Skin (Dry)"), f);
    std::vector<Complex> sigma(m.Tets.size());
    for (std::size_t t = 0; t < m.Tets.size(); ++t)
    {
      double r = 0.0;
      for (int v : m.Tets[t])
        r += std::sqrt(m.Points[v][0] * m.Points[v][0] + m.Points[v][1] * m.Points[v][1] +
               m.Points[v][2] * m.Points[v][2]) /
          4.0;
      sigma[t] = r < c ? s1 : s2;
    }
    const Injection in;
    const FieldSolution s = system.Solve(sigma, in, {}, previous.empty() ? nullptr : &previous);
    const Complex z = TransferImpedance(s, 0, 1, in);
    const Complex exact = SpheresImpedance(a, c, b, s1, s2);
    std::cout << "measured: " << f << " Hz: Z " << z << " ohm for " << exact << ", " << s.Iterations
              << " iterations\n";
    EXPECT_LT(std::abs(z / exact - 1.0), 0.015) << f << " Hz";
    iterations += s.Iterations;
    previous = s.Potential;
  }
  std::cout << "measured: sweep of 10 frequencies, " << iterations << " iterations, "
            << system.PreconditionerBuilds() << " multigrid builds\n";
  EXPECT_LT(system.PreconditionerBuilds(), 10);
  // Two materials: the solutions span few directions, so starting each frequency from the
  // projection on the earlier ones pays (measured: 68 iterations in all, GMRES-PRESB on the 3
  // fresh multigrids and COCG on the reused ones; 70 with COCG alone, 172 without recycling).
  EXPECT_LT(iterations, 120);
}

namespace
{
/// Muscle (r < 2 cm) in dry skin (to 4 cm) at frequency f, Gabriel's tissues: the spheres' mesh
/// and their analytic impedance.
struct MuscleSpheres
{
  ConductorMesh Mesh;
  Complex Exact;
};

MuscleSpheres MuscleInDrySkin(double f, std::vector<Electrode>& electrodes)
{
  const auto tissues =
    ReadColeColeTable(PAMTK_SOURCE_DIR "/Filters/Bioimpedance/Data/gabriel1996_colecole.tsv");
  const double a = 0.01, c = 0.02, b = 0.04;
  const Complex s1 = ComplexConductivity(tissues.at("Muscle"), f);
  const Complex s2 = ComplexConductivity(tissues.at("Skin (Dry)"), f);
  return { Spheres(a, c, b, 3, 8, s1, s2, electrodes), SpheresImpedance(a, c, b, s1, s2) };
}
}

TEST(BioimpedanceFEM, PresbGmresAgreesWithCocgAndFallsBackForNegativeImaginaryParts)
{
  // Muscle in dry skin at 50 kHz (the skin almost purely capacitive): GMRES with the PRESB
  // preconditioner and COCG reach the same Z, both within 1.5% of the analytic one, with the
  // multigrid as built for this size (measured here: 18 and 16 iterations) and with its first
  // level coarsened aggressively, as for large meshes (measured: 54 and 39; on the reference
  // body 37 and 48). With Im C < 0 somewhere (T = Im K not semidefinite) the solve uses
  // COCG.
  std::vector<Electrode> e;
  const MuscleSpheres spheres = MuscleInDrySkin(5e4, e);
  const ConductorMesh& m = spheres.Mesh;
  const Injection in;
  const Complex exact = spheres.Exact;
  std::optional<Complex> first;
  std::map<std::pair<int, KrylovMethod>, int> iterations;
  for (int aggressiveRows : { SolverOptions{}.AggressiveCoarseningRows, 0 })
    for (KrylovMethod method : { KrylovMethod::PresbGmres, KrylovMethod::Cocg })
    {
      ConductorSystem system(m.Points, m.Tets, e);
      SolverOptions options;
      options.Method = method;
      options.AggressiveCoarseningRows = aggressiveRows;
      const FieldSolution s = system.Solve(m.Conductivity, in, options);
      EXPECT_EQ(s.Method, method);
      EXPECT_LT(s.RelativeResidual, 100 * options.Tolerance);
      const Complex z = TransferImpedance(s, 0, 1, in);
      std::cout << "measured: Z " << z << " ("
                << (method == KrylovMethod::Cocg ? "COCG" : "GMRES-PRESB")
                << (aggressiveRows == 0 ? ", aggressive coarsening" : "") << ", " << s.Iterations
                << " iterations), analytic " << exact << "\n";
      if (!first)
        first = z;
      EXPECT_LT(std::abs(z / *first - 1.0), 1e-8);
      EXPECT_LT(std::abs(z / exact - 1.0), 0.015);
      iterations[{ aggressiveRows, method }] = s.Iterations;
    }
  // The option reaches hypre: the aggressive hierarchy needs more iterations here.
  const int usual = SolverOptions{}.AggressiveCoarseningRows;
  for (KrylovMethod method : { KrylovMethod::PresbGmres, KrylovMethod::Cocg })
  {
    const int aggressive = iterations[std::make_pair(0, method)];
    const int standard = iterations[std::make_pair(usual, method)];
    EXPECT_GT(aggressive, standard);
  }

  std::vector<Complex> inductive = m.Conductivity;
  inductive[0] = std::conj(inductive[0]);
  ConductorSystem system(m.Points, m.Tets, e);
  EXPECT_EQ(system.Solve(inductive, in).Method, KrylovMethod::Cocg);
}

TEST(BioimpedanceFEM, GmresAcceptsTheRoundingFloorOfTheResidual)
{
  // Muscle in dry skin at 1 kHz, asked for 1e-14: below what f - K u can be computed to (eps
  // | |K| |u| | / |f|, the skin's tiny conductivity making |u| large), so GMRES-PRESB's estimate
  // reaches the tolerance and the recomputed residual cannot. It is accepted there, at the
  // rounding floor, instead of restarting until MaxIterations; Z is the usual tolerance's.
  std::vector<Electrode> e;
  const ConductorMesh m = MuscleInDrySkin(1e3, e).Mesh;
  const Injection in;
  ConductorSystem usual(m.Points, m.Tets, e);
  const FieldSolution reference = usual.Solve(m.Conductivity, in);
  ConductorSystem system(m.Points, m.Tets, e);
  SolverOptions tight;
  tight.Tolerance = 1e-14;
  tight.MaxIterations = 200;
  const FieldSolution s = system.Solve(m.Conductivity, in, tight);
  std::cout << "measured: residual " << s.RelativeResidual << " after " << s.Iterations
            << " iterations (at the usual tolerance " << reference.RelativeResidual << ", "
            << reference.Iterations << ")\n";
  EXPECT_EQ(s.Method, KrylovMethod::PresbGmres);
  EXPECT_GT(s.RelativeResidual, 100 * tight.Tolerance); // accepted at the floor
  EXPECT_LT(s.RelativeResidual, 1e-9);
  EXPECT_LT(s.Iterations, tight.MaxIterations);
  EXPECT_LT(
    std::abs(TransferImpedance(s, 0, 1, in) / TransferImpedance(reference, 0, 1, in) - 1.0), 1e-8);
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
  auto patch = [&](double x0, double x1)
  { return FacesOnPlane(m, 1, 0.0, [&](const auto& c) { return c[0] > x0 && c[0] < x1; }); };
  const std::vector<Electrode> e = { patch(0.0, 0.02), patch(0.06, 0.08), patch(0.12, 0.14),
    patch(0.18, 0.2) };
  Injection a;
  a.Source = 0;
  a.Sink = 3;
  Injection b;
  b.Source = 1;
  b.Sink = 2;
  ConductorSystem system(m.Points, m.Tets, e, 0); // one ground and multigrid for both
  const Complex zab = TransferImpedance(system.Solve(m.Conductivity, a), 1, 2, a);
  const Complex zba = TransferImpedance(system.Solve(m.Conductivity, b), 0, 3, b);
  EXPECT_EQ(system.PreconditionerBuilds(), 1);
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
  // Not converged within the iteration limit.
  ConductorSystem system(m.Points, m.Tets, e);
  SolverOptions few;
  few.Tolerance = 1e-15;
  few.MaxIterations = 1;
  try
  {
    system.Solve(m.Conductivity, in, few);
    ADD_FAILURE() << "one iteration to 1e-15 did not throw";
  }
  catch (const std::runtime_error& error) // the message names the tolerance as set
  {
    EXPECT_NE(std::string(error.what()).find("(tolerance 1e-15)"), std::string::npos)
      << error.what();
  }
  // NaN conductivity, zero current.
  ConductorMesh nan = m;
  nan.Conductivity[0] = Complex(std::nan(""), 0.0);
  EXPECT_THROW(system.Solve(nan.Conductivity, in), std::invalid_argument);
  in.Current = 0.0;
  EXPECT_THROW(system.Solve(m.Conductivity, in), std::invalid_argument);
}

// The distributed solve (a ConductorSystem on every rank of MPI_COMM_WORLD): run on one rank in the
// core suite and, as DistributedSolve.TwoRanks and .ThreeRanks, under mpirun -np 2 and 3, where
// every rank's Z, potential and current density must equal the serial solve's within 1e-8.
namespace
{
struct Difference
{
  double Impedance = 0.0, Potential = 0.0,
         Current = 0.0; ///< relative to the serial solve's largest
};

Difference Compare(const FieldSolution& serial, const FieldSolution& distributed, int plus,
  int minus, const Injection& in)
{
  Difference d;
  const Complex z = TransferImpedance(serial, plus, minus, in);
  d.Impedance = std::abs(TransferImpedance(distributed, plus, minus, in) - z) / std::abs(z);
  double scale = 0.0;
  EXPECT_EQ(distributed.Potential.size(), serial.Potential.size());
  for (std::size_t i = 0; i < serial.Potential.size(); ++i)
  {
    scale = std::max(scale, std::abs(serial.Potential[i]));
    d.Potential = std::max(d.Potential, std::abs(distributed.Potential[i] - serial.Potential[i]));
  }
  d.Potential /= scale;
  scale = 0.0;
  EXPECT_EQ(distributed.Current.size(), serial.Current.size());
  for (std::size_t t = 0; t < serial.Current.size(); ++t)
    for (int k = 0; k < 3; ++k)
    {
      scale = std::max(scale, std::abs(serial.Current[t][k]));
      d.Current = std::max(d.Current, std::abs(distributed.Current[t][k] - serial.Current[t][k]));
    }
  d.Current /= scale;
  return d;
}

int WorldSize()
{
  return ProcessGroup::World()->Size();
}

void Report(const char* what, const Difference& d)
{
  if (ProcessGroup::World()->Rank() == 0)
    std::cout << "measured: " << WorldSize() << " ranks, " << what << ": |Z - Z serial| / |Z| "
              << d.Impedance << ", potential " << d.Potential << ", current density " << d.Current
              << " of their largest\n";
}
}

TEST(BioimpedanceFEM, GmresRestartsReachTheSameSolution)
{
  // GMRES-PRESB restarted every 2, 5 and 12 steps (the Arnoldi basis rebuilt from the residual,
  // each step's delayed reorthogonalization cut short at the restart) reaches the unrestarted
  // solve's Z and potential; short restarts need more iterations (measured: 35, 28 and 27
  // against 23; GMRES(1) stagnates here, at 0.12 after 2000). MaxIterations reached is an
  // error naming the residual, not a wrong answer.
  std::vector<Electrode> e;
  const ConductorMesh m = MuscleInDrySkin(5e4, e).Mesh;
  const Injection in;
  ConductorSystem reference(m.Points, m.Tets, e);
  const FieldSolution whole = reference.Solve(m.Conductivity, in);
  int previous = 1 << 30;
  for (int restart : { 2, 5, 12 })
  {
    ConductorSystem system(m.Points, m.Tets, e);
    SolverOptions options;
    options.Restart = restart;
    options.MaxIterations = 2000;
    const FieldSolution s = system.Solve(m.Conductivity, in, options);
    const Difference d = Compare(whole, s, 0, 1, in);
    std::cout << "measured: restart " << restart << ": " << s.Iterations << " iterations (without "
              << whole.Iterations << "), Z " << d.Impedance << " and potential " << d.Potential
              << " of the unrestarted solve's\n";
    EXPECT_EQ(s.Method, KrylovMethod::PresbGmres);
    EXPECT_LT(d.Impedance, 1e-8);
    EXPECT_LT(d.Potential, 1e-8);
    EXPECT_GE(s.Iterations, whole.Iterations);
    EXPECT_LE(s.Iterations, previous);
    previous = s.Iterations;
  }
  ConductorSystem system(m.Points, m.Tets, e);
  SolverOptions few;
  few.MaxIterations = 3;
  try
  {
    system.Solve(m.Conductivity, in, few);
    ADD_FAILURE() << "3 iterations should not reach the tolerance";
  }
  catch (const std::runtime_error& error)
  {
    EXPECT_NE(std::string(error.what()).find("did not converge"), std::string::npos)
      << error.what();
  }
}

TEST(DistributedSolve, ConcentricSpheresEqualTheSerialSolveByBothMethods)
{
  // Muscle in dry skin at 50 kHz, then at 100 kHz on the same systems (the multigrid kept: COCG,
  // the recycled solutions' projection).
  const auto tissues =
    ReadColeColeTable(PAMTK_SOURCE_DIR "/Filters/Bioimpedance/Data/gabriel1996_colecole.tsv");
  const double a = 0.01, c = 0.02, b = 0.04;
  std::vector<Electrode> e;
  const ConductorMesh m = Spheres(a, c, b, 3, 8, 1.0, 2.0, e); // 1: the inner sphere
  std::vector<int> inner(m.Tets.size());
  for (std::size_t t = 0; t < m.Tets.size(); ++t)
    inner[t] = m.Conductivity[t] == Complex(1.0);
  auto at = [&](double f)
  {
    std::vector<Complex> s(m.Tets.size());
    for (std::size_t t = 0; t < s.size(); ++t)
      s[t] = ComplexConductivity(tissues.at(inner[t] ? "Muscle" : "Skin (Dry)"), f);
    return s;
  };
  const Injection in;
  for (KrylovMethod method : { KrylovMethod::PresbGmres, KrylovMethod::Cocg })
  {
    ConductorSystem serial(m.Points, m.Tets, e);
    ConductorSystem distributed(m.Points, m.Tets, e, -1, {}, ProcessGroup::World());
    EXPECT_EQ(distributed.Ground(), serial.Ground());
    SolverOptions options;
    options.Method = method;
    for (double f : { 5e4, 1e5 })
    {
      const FieldSolution s = serial.Solve(at(f), in, options);
      const FieldSolution d = distributed.Solve(at(f), in, options);
      EXPECT_EQ(d.Method, s.Method);
      EXPECT_LT(d.RelativeResidual, 100 * options.Tolerance);
      const Difference diff = Compare(s, d, 0, 1, in);
      Report(method == KrylovMethod::Cocg ? "spheres, COCG" : "spheres, GMRES-PRESB", diff);
      EXPECT_LT(diff.Impedance, 1e-8) << f;
      EXPECT_LT(diff.Potential, 1e-8) << f;
      EXPECT_LT(diff.Current, 1e-8) << f;
      EXPECT_NEAR(d.Iterations, s.Iterations, 0.5 * s.Iterations + 2) << f;
    }
    EXPECT_EQ(distributed.PreconditionerBuilds(), serial.PreconditionerBuilds());
  }
}

TEST(DistributedSolve, ElectrodesSplitBetweenRanksAndTheCompleteElectrodeModel)
{
  // A bar with four electrodes on its top face along x, the middle ones across the planes where
  // the bisection splits the bar among 2 or 3 ranks (x = 0.15; 0.1 and 0.2); with and without
  // contact impedances (the electrodes' own unknowns on the last rank).
  const double L = 0.3, W = 0.04, H = 0.03;
  const ConductorMesh m = Box(L, W, H, { 24, 3, 3 }, [](double) { return Complex(0.35, 0.03); });
  std::vector<Electrode> e;
  for (auto [x0, x1] : { std::pair{ 0.0, 0.025 }, std::pair{ 0.05, 0.17 }, std::pair{ 0.19, 0.25 },
         std::pair{ 0.275, 0.3 } })
    e.push_back(FacesOnPlane(m, 2, H,
      [x0 = x0, x1 = x1](const std::array<double, 3>& c) { return c[0] > x0 && c[0] < x1; }));
  const int ranks = WorldSize();
  if (ranks > 1)
  {
    const std::vector<int> part = PartitionPoints(m.Points, m.Tets, ranks); // the bisection
    int split = 0;
    for (const auto& faces : e)
    {
      std::vector<int> seen;
      for (const auto& f : faces)
        for (int v : f)
          seen.push_back(part[std::size_t(v)]);
      split +=
        *std::min_element(seen.begin(), seen.end()) != *std::max_element(seen.begin(), seen.end());
    }
    EXPECT_GE(split, 1); // the test's point: some electrode is on two ranks
  }
  Injection in;
  in.Source = 0;
  in.Sink = 3;
  in.Current = 1e-3;
  for (PartitionMethod method : { PartitionMethod::CoordinateBisection, PartitionMethod::Metis })
    for (const std::vector<double>& contact :
      { std::vector<double>{}, std::vector<double>{ 2e-3, 3e-3, 4e-3, 5e-3 } })
    {
      ConductorSystem serial(m.Points, m.Tets, e, -1, contact);
      ConductorSystem distributed(m.Points, m.Tets, e, -1, contact, ProcessGroup::World(), method);
      const FieldSolution s = serial.Solve(m.Conductivity, in);
      const FieldSolution d = distributed.Solve(m.Conductivity, in);
      const Difference diff = Compare(s, d, 1, 2, in);
      Report(contact.empty() ? "four electrodes" : "four electrodes, contact impedances", diff);
      EXPECT_LT(diff.Impedance, 1e-8);
      EXPECT_LT(diff.Potential, 1e-8);
      EXPECT_LT(diff.Current, 1e-8);
      for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(
          std::abs(d.ElectrodePotential[std::size_t(k)] - s.ElectrodePotential[std::size_t(k)]),
          0.0, 1e-8 * std::abs(s.ElectrodePotential[0]));
      EXPECT_NEAR(d.GroundCurrent, s.GroundCurrent, 1e-8);
    }
}

TEST(DistributedSolve, PartitionsAreEqualWithFewTetsAcross)
{
  // A 24 x 3 x 3 bar of cubes (6 tets each) in 3 parts: the bisection cuts across x twice at
  // 8-cube intervals (sizes within one point), so only the tets of the cubes touching the two
  // cut planes can be across parts; METIS's parts are within its 3% imbalance.
  const ConductorMesh m = Box(0.24, 0.03, 0.03, { 24, 3, 3 }, [](double) { return Complex(1.0); });
  for (PartitionMethod method : { PartitionMethod::CoordinateBisection, PartitionMethod::Metis })
  {
    const std::vector<int> part = PartitionPoints(m.Points, m.Tets, 3, method);
    std::vector<int> size(3, 0);
    for (int p : part)
      ++size[std::size_t(p)];
    int across = 0;
    for (const auto& t : m.Tets)
      across += part[std::size_t(t[0])] != part[std::size_t(t[1])] ||
        part[std::size_t(t[0])] != part[std::size_t(t[2])] ||
        part[std::size_t(t[0])] != part[std::size_t(t[3])];
    const auto [low, high] = std::minmax_element(size.begin(), size.end());
    if (method == PartitionMethod::CoordinateBisection)
    {
      EXPECT_LE(*high - *low, 1);
      EXPECT_LE(across, 2 * 2 * 9 * 6);
    }
    else
      EXPECT_LE(*high, 1.04 * int(m.Points.size()) / 3.0);
    EXPECT_GT(*low, 0);
    EXPECT_GT(across, 0);
  }
}

TEST(DistributedSolve, HilbertOrderKeepsNeighboursClose)
{
  // A 16 x 16 x 16 grid of points numbered at random: along the Hilbert curve consecutive
  // points are grid neighbours (16 is a power of two and the median policy halves it exactly),
  // where the random numbering puts them about 8 spacings apart.
  const int side = 16;
  std::vector<std::array<double, 3>> points;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      for (int k = 0; k < side; ++k)
        points.push_back({ 0.001 * i, 0.001 * j, 0.001 * k });
  std::vector<int> shuffled(points.size());
  std::iota(shuffled.begin(), shuffled.end(), 0);
  std::mt19937 random(7);
  std::shuffle(shuffled.begin(), shuffled.end(), random);
  std::vector<std::array<double, 3>> numbered(points.size());
  for (std::size_t p = 0; p < points.size(); ++p)
    numbered[std::size_t(shuffled[p])] = points[p];
  auto meanStep = [&](const std::vector<int>& order)
  {
    double sum = 0.0;
    for (std::size_t k = 1; k < order.size(); ++k)
    {
      const auto& a = numbered[std::size_t(order[k - 1])];
      const auto& b = numbered[std::size_t(order[k])];
      sum +=
        std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
    }
    return sum / double(order.size() - 1) / 0.001;
  };
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  const double before = meanStep(order);
  SortAlongHilbertCurve(numbered, order.data(), order.data() + order.size());
  const double after = meanStep(order);
  std::cout << "mean step between consecutive points: " << before << " spacings by id, " << after
            << " along the Hilbert curve" << std::endl;
  EXPECT_GT(before, 5.0);
  EXPECT_NEAR(after, 1.0, 1e-9);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k)
    ASSERT_EQ(sorted[k], int(k)); // a permutation of the ids
}

TEST(DistributedSolve, BlocksSplitEvenlyAndGatherOnEveryRank)
{
  const auto world = ProcessGroup::World();
  for (std::size_t n : { std::size_t(0), std::size_t(2), std::size_t(10), std::size_t(100003) })
  {
    EXPECT_EQ(world->BlockBegin(n, 0), 0u);
    EXPECT_EQ(world->BlockBegin(n, world->Size()), n);
    for (int r = 0; r < world->Size(); ++r)
    {
      const std::size_t size = world->BlockBegin(n, r + 1) - world->BlockBegin(n, r);
      EXPECT_LE(size, n / std::size_t(world->Size()) + 1);
      EXPECT_GE(size, n / std::size_t(world->Size()));
    }
    // Each rank fills its block; after the gather every rank holds every block.
    std::vector<std::array<double, 3>> values(n, { -1.0, -1.0, -1.0 });
    for (std::size_t i = world->BlockBegin(n, world->Rank());
         i < world->BlockBegin(n, world->Rank() + 1); ++i)
      values[i] = { double(i), 2.0 * double(i), double(world->Rank()) };
    world->GatherBlocks(values);
    int rank = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      while (i >= world->BlockBegin(n, rank + 1))
        ++rank;
      ASSERT_EQ(values[i][0], double(i));
      ASSERT_EQ(values[i][1], 2.0 * double(i));
      ASSERT_EQ(values[i][2], double(rank));
    }
  }
}

TEST(DistributedSolve, BadInputIsTheSameErrorOnEveryRank)
{
  auto errorOf = [](const std::function<void()>& f) -> std::string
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
  };
  const auto world = ProcessGroup::World();
  const double L = 0.3, W = 0.04, H = 0.03;
  ConductorMesh m = Box(L, W, H, { 12, 3, 2 }, [](double) { return Complex(0.35, 0.03); });
  const std::vector<Electrode> e = { FacesAtX(m, L), FacesAtX(m, 0.0) };
  // A flat tet (its fourth point moved into its first face's plane): the first bad tet by index,
  // whichever rank's rows it touches.
  ConductorMesh flat = m;
  const auto& t = flat.Tets[40];
  for (int k = 0; k < 3; ++k)
    flat.Points[std::size_t(t[3])][std::size_t(k)] =
      (flat.Points[std::size_t(t[0])][std::size_t(k)] +
        flat.Points[std::size_t(t[1])][std::size_t(k)] +
        flat.Points[std::size_t(t[2])][std::size_t(k)]) /
      3.0;
  const std::string serialFlat = errorOf([&] { ConductorSystem(flat.Points, flat.Tets, e); });
  const std::string flatError =
    errorOf([&] { ConductorSystem(flat.Points, flat.Tets, e, -1, {}, world); });
  EXPECT_NE(flatError.find("is flat"), std::string::npos) << flatError;
  EXPECT_EQ(flatError, serialFlat);
  // Too small a mesh for the ranks (METIS would leave a rank without points).
  const ConductorMesh tiny = Box(1.0, 1.0, 1.0, { 1, 1, 1 }, [](double) { return Complex(1.0); });
  for (PartitionMethod method : { PartitionMethod::CoordinateBisection, PartitionMethod::Metis })
    EXPECT_NE(
      errorOf([&] { PartitionPoints(tiny.Points, tiny.Tets, 9, method); }).find("run fewer ranks"),
      std::string::npos);
  ConductorSystem system(m.Points, m.Tets, e, -1, {}, world);
  // A bad conductivity, and a solve that cannot converge: every rank throws, and the next solve
  // works (no rank left inside a collective call).
  std::vector<Complex> zero = m.Conductivity;
  zero[7] = 0.0;
  EXPECT_THROW(system.Solve(zero, Injection{}), std::invalid_argument);
  SolverOptions one;
  one.MaxIterations = 1;
  one.Tolerance = 1e-14;
  const std::string stuck = errorOf([&] { system.Solve(m.Conductivity, Injection{}, one); });
  EXPECT_NE(stuck.find("did not converge"), std::string::npos) << stuck;
  const int length = int(stuck.size());
  EXPECT_EQ(world->Min(length), world->Max(length)); // the same message everywhere
  const FieldSolution s = system.Solve(m.Conductivity, Injection{});
  const Complex exact = L / (m.Conductivity[0] * W * H);
  EXPECT_LT(std::abs(TransferImpedance(s, 0, 1, Injection{}) / exact - 1.0), 1e-8);
}

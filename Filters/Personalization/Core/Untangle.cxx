#include "Untangle.h"

#include <Eigen/Core>
#include <LBFGS.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

namespace pamtk
{
namespace personalization
{
namespace
{
/// The energy of UntangleFreeVertices over the free vertices' reference positions x.
class UntangleEnergy
{
public:
  UntangleEnergy(const std::vector<Point2>& patient, const std::vector<Point2>& reference,
    const std::vector<std::array<int, 3>>& triangles, const std::vector<int>& freeIndex,
    const std::vector<std::array<double, 4>>* targets)
    : Reference(reference)
    , FreeIndex(freeIndex)
  {
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
      const auto& tri = triangles[t];
      if (freeIndex[tri[0]] < 0 && freeIndex[tri[1]] < 0 && freeIndex[tri[2]] < 0)
        continue; // constant: no free vertex
      const Point2 &p0 = patient[tri[0]], &p1 = patient[tri[1]], &p2 = patient[tri[2]];
      if (IsFlat(p0, p1, p2))
        continue; // no area, and its J is rounding noise
      // The rest edge matrix P = T [p1 - p0, p2 - p0] (T the target, or I) and its inverse.
      double a = p1[0] - p0[0], b = p2[0] - p0[0], c = p1[1] - p0[1], d = p2[1] - p0[1];
      this->Area.push_back(0.5 * (a * d - b * c));
      if (targets)
      {
        const auto& T = (*targets)[t];
        const double ra = T[0] * a + T[1] * c, rb = T[0] * b + T[1] * d, rc = T[2] * a + T[3] * c,
                     rd = T[2] * b + T[3] * d;
        a = ra, b = rb, c = rc, d = rd;
      }
      const double det = a * d - b * c;
      this->Triangles.push_back(tri);
      this->Inverse.push_back({ d / det, -b / det, -c / det, a / det });
    }
    double total = 0.0;
    for (double a : this->Area)
      total += a;
    for (double& a : this->Area)
      a /= total; // the energy of the identity is 1
  }

  double Eps = 1.0;
  /// The unknowns are positions / Scale (the patient plane's extent), so that the gradient and
  /// L-BFGS's tolerances do not depend on the units or the distance from the origin.
  double Scale = 1.0;
  static constexpr double Theta = 1.0 / 128.0;

  Point2 Position(const Eigen::VectorXd& x, int v) const
  {
    const int f = this->FreeIndex[v];
    return f < 0 ? this->Reference[v]
                 : Point2{ this->Scale * x[2 * f], this->Scale * x[2 * f + 1] };
  }

  /// J (against the rest shape) of active triangle t at the free positions x.
  std::array<double, 4> Jacobian(const Eigen::VectorXd& x, std::size_t t) const
  {
    const auto& tri = this->Triangles[t];
    const Point2 r0 = this->Position(x, tri[0]), r1 = this->Position(x, tri[1]),
                 r2 = this->Position(x, tri[2]);
    const double e[4] = { r1[0] - r0[0], r2[0] - r0[0], r1[1] - r0[1], r2[1] - r0[1] };
    const auto& q = this->Inverse[t];
    return { e[0] * q[0] + e[1] * q[2], e[0] * q[1] + e[1] * q[3], e[2] * q[0] + e[3] * q[2],
      e[2] * q[1] + e[3] * q[3] };
  }

  double MinDet(const Eigen::VectorXd& x) const
  {
    double m = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < this->Area.size(); ++t)
    {
      const auto J = this->Jacobian(x, t);
      m = std::min(m, J[0] * J[3] - J[1] * J[2]);
    }
    return m;
  }

  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& grad) const
  {
    grad.setZero(x.size());
    double energy = 0.0;
    const double eps2 = this->Eps * this->Eps;
    for (std::size_t t = 0; t < this->Area.size(); ++t)
    {
      const auto J = this->Jacobian(x, t);
      const double det = J[0] * J[3] - J[1] * J[2];
      const double root = std::sqrt(eps2 + det * det);
      const double chi = 0.5 * (det + root), dchi = 0.5 * (1.0 + det / root);
      const double trace = J[0] * J[0] + J[1] * J[1] + J[2] * J[2] + J[3] * J[3];
      const double f = ((1.0 - Theta) * trace + Theta * (det * det + 1.0)) / chi;
      energy += this->Area[t] * f;
      // df/dJ = (1 - theta) 2 J / chi + [theta 2 det / chi - f dchi / chi] cof(J).
      const double s = (Theta * 2.0 * det - f * dchi) / chi, u = (1.0 - Theta) * 2.0 / chi;
      const double cof[4] = { J[3], -J[2], -J[1], J[0] };
      double G[4];
      for (int i = 0; i < 4; ++i)
        G[i] = this->Area[t] * (u * J[i] + s * cof[i]);
      // J = E P^-1, so dE = G P^-T; E's columns are r1 - r0 and r2 - r0.
      const auto& q = this->Inverse[t];
      const double dE[4] = { G[0] * q[0] + G[1] * q[1], G[0] * q[2] + G[1] * q[3],
        G[2] * q[0] + G[3] * q[1], G[2] * q[2] + G[3] * q[3] };
      const auto& tri = this->Triangles[t];
      const double g[3][2] = { { -dE[0] - dE[1], -dE[2] - dE[3] }, { dE[0], dE[2] },
        { dE[1], dE[3] } };
      for (int k = 0; k < 3; ++k)
      {
        const int f2 = this->FreeIndex[tri[k]];
        if (f2 >= 0)
        {
          grad[2 * f2] += this->Scale * g[k][0];
          grad[2 * f2 + 1] += this->Scale * g[k][1];
        }
      }
    }
    return energy;
  }

private:
  const std::vector<Point2>& Reference;
  const std::vector<int>& FreeIndex;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<std::array<double, 4>> Inverse;
  std::vector<double> Area;
};
}

double UntangleFreeVertices(const std::vector<Point2>& patient, std::vector<Point2>& reference,
  const std::vector<std::array<int, 3>>& triangles, const std::vector<char>& free, int maxRounds,
  const std::vector<std::array<double, 4>>* targets, double tolerance)
{
  std::vector<int> freeIndex(patient.size(), -1);
  int nFree = 0;
  for (std::size_t v = 0; v < patient.size(); ++v)
    if (free[v])
      freeIndex[v] = nFree++;
  double lo[2] = { std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::infinity() };
  double hi[2] = { -lo[0], -lo[1] };
  for (const Point2& p : patient)
    for (int d = 0; d < 2; ++d)
      lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
  UntangleEnergy energy(patient, reference, triangles, freeIndex, targets);
  energy.Scale = std::max({ hi[0] - lo[0], hi[1] - lo[1], std::numeric_limits<double>::min() });
  Eigen::VectorXd x(2 * nFree);
  for (std::size_t v = 0; v < patient.size(); ++v)
    if (freeIndex[v] >= 0)
    {
      x[2 * freeIndex[v]] = reference[v][0] / energy.Scale;
      x[2 * freeIndex[v] + 1] = reference[v][1] / energy.Scale;
    }

  LBFGSpp::LBFGSParam<double> param;
  param.epsilon = 1e-8;
  param.epsilon_rel = 1e-8;
  param.past = 1;
  param.delta = 1e-2 * tolerance;
  param.max_iterations = 2000;
  param.max_linesearch = 40;
  // Wolfe steps keep the L-BFGS curvature pairs positive (Armijo alone let ascent directions in).
  param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_WOLFE;
  LBFGSpp::LBFGSSolver<double> solver(param);
  Eigen::VectorXd grad(x.size());
  // The eps schedule of Garanzha et al. (their Listing 1).
  double minDet = energy.MinDet(x);
  if (nFree == 0)
    return minDet;
  // (1e-6 for a fold-free start: the barrier keeps it fold-free.)
  energy.Eps = std::sqrt(1e-12 + 0.04 * std::min(minDet, 0.0) * std::min(minDet, 0.0));
  for (int round = 0; round < maxRounds; ++round)
  {
    const double previous = energy(x, grad);
    double fx = previous;
    const Eigen::VectorXd before = x;
    try
    {
      solver.minimize(energy, x, fx);
    }
    catch (const std::exception&)
    {
      // A line search that stalls leaves x at its last trial: keep the better of it and the
      // round's start.
      fx = energy(x, grad);
      if (!(fx <= previous))
      {
        x = before;
        fx = previous;
      }
    }
    const double E = fx;
    minDet = energy.MinDet(x);
    const double sigma = std::max(1.0 - E / previous, 0.1);
    const double det = minDet;
    const double chi = 0.5 * (det + std::sqrt(energy.Eps * energy.Eps + det * det));
    const double mu = (1.0 - sigma) * chi;
    if (det < mu)
      energy.Eps = 2.0 * std::sqrt(mu * (mu - det));
    else
      energy.Eps = 1e-10;
    if (minDet > 0.0 && std::abs(previous - E) / E < tolerance)
      break;
  }
  for (std::size_t v = 0; v < patient.size(); ++v)
    if (freeIndex[v] >= 0)
      reference[v] = { energy.Scale * x[2 * freeIndex[v]], energy.Scale * x[2 * freeIndex[v] + 1] };
  return minDet;
}

std::vector<char> Neighbourhood(std::size_t vertices,
  const std::vector<std::array<int, 3>>& triangles, const std::vector<char>& seeds, int rings)
{
  std::vector<char> region(vertices, 0);
  for (std::size_t f = 0; f < triangles.size(); ++f)
    if (seeds[f])
      for (int v : triangles[f])
        region[std::size_t(v)] = 1;
  for (int r = 0; r < rings; ++r)
  {
    std::vector<char> grown = region;
    for (const auto& tri : triangles)
      if (region[std::size_t(tri[0])] || region[std::size_t(tri[1])] || region[std::size_t(tri[2])])
        for (int v : tri)
          grown[std::size_t(v)] = 1;
    region.swap(grown);
  }
  return region;
}
}
}

#include "BioimpedanceFEM.h"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace pamtk::bioimpedance
{
namespace
{
using Vec = Eigen::Vector3d;

Vec At(const ConductorMesh& m, int p)
{
  return Vec(m.Points[std::size_t(p)][0], m.Points[std::size_t(p)][1], m.Points[std::size_t(p)][2]);
}

/// The gradients of the 4 barycentric (P1) functions of tet t and its volume.
double Gradients(const ConductorMesh& m, std::size_t t, Eigen::Matrix<double, 4, 3>& grad)
{
  const auto& T = m.Tets[t];
  Eigen::Matrix3d J;
  for (int k = 0; k < 3; ++k)
    J.col(k) = At(m, T[k + 1]) - At(m, T[0]);
  const double det = J.determinant();
  if (!(det > 0.0))
    throw std::invalid_argument(
      "tet " + std::to_string(t) + " is degenerate or inverted (orient every tet positively)");
  const Eigen::Matrix3d inverseT = J.inverse().transpose(); // rows of J^-1: grads of lambda 1..3
  for (int k = 0; k < 3; ++k)
    grad.row(k + 1) = inverseT.col(k).transpose();
  grad.row(0) = -(grad.row(1) + grad.row(2) + grad.row(3));
  return det / 6.0;
}

double FaceArea(const ConductorMesh& m, const std::array<int, 3>& f)
{
  return 0.5 * (At(m, f[1]) - At(m, f[0])).cross(At(m, f[2]) - At(m, f[0])).norm();
}
}

FieldSolution SolveInjection(
  const ConductorMesh& mesh, const std::vector<Electrode>& electrodes, const Injection& injection)
{
  const int n = int(mesh.Points.size());
  if (mesh.Tets.empty() || n == 0)
    throw std::invalid_argument("the mesh is empty: give a tetrahedral mesh");
  if (mesh.Conductivity.size() != mesh.Tets.size())
    throw std::invalid_argument("give one conductivity per tet");
  for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
    if (!std::isfinite(mesh.Conductivity[t].real()) ||
      !std::isfinite(mesh.Conductivity[t].imag()) || std::abs(mesh.Conductivity[t]) == 0.0)
      throw std::invalid_argument("tet " + std::to_string(t) +
        " has a zero or non-finite conductivity: give every material its properties");
  const int ne = int(electrodes.size());
  if (ne < 2)
    throw std::invalid_argument("at least two electrodes are needed (a current pair)");
  if (injection.Source == injection.Sink || injection.Source < 0 || injection.Sink < 0 ||
    injection.Source >= ne || injection.Sink >= ne)
    throw std::invalid_argument("the current must enter and leave by two different electrodes");
  std::vector<int> owner(std::size_t(n), -1);
  std::vector<double> area(std::size_t(ne), 0.0);
  for (int e = 0; e < ne; ++e)
  {
    if (electrodes[std::size_t(e)].empty())
      throw std::invalid_argument("electrode " + std::to_string(e) + " covers no face");
    for (const auto& f : electrodes[std::size_t(e)])
    {
      area[std::size_t(e)] += FaceArea(mesh, f);
      for (int v : f)
      {
        if (v < 0 || v >= n)
          throw std::invalid_argument(
            "electrode " + std::to_string(e) + " has a vertex outside the mesh");
        if (owner[std::size_t(v)] >= 0 && owner[std::size_t(v)] != e)
          throw std::invalid_argument("electrodes " + std::to_string(owner[std::size_t(v)]) +
            " and " + std::to_string(e) + " share a vertex: separate them");
        owner[std::size_t(v)] = e;
      }
    }
  }

  // One piece: a piece without the ground would float (a singular system).
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i)
  {
    while (parent[std::size_t(i)] != i)
      i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
    return i;
  };
  for (const auto& t : mesh.Tets)
    for (int a = 1; a < 4; ++a)
      parent[std::size_t(find(t[a]))] = find(t[0]);
  std::vector<bool> used(static_cast<std::size_t>(n), false);
  for (const auto& t : mesh.Tets)
    for (int v : t)
      used[std::size_t(v)] = true;
  int pieces = 0;
  for (int p = 0; p < n; ++p)
    pieces += used[std::size_t(p)] && find(p) == p;
  if (pieces != 1)
    throw std::invalid_argument("the mesh is in " + std::to_string(pieces) +
      " pieces: the current cannot reach all of it; mesh one connected body");

  // Stiffness: K_ij = sum_t C_t V_t grad(phi_i) . grad(phi_j).
  std::vector<Eigen::Triplet<Complex>> entries;
  entries.reserve(16 * mesh.Tets.size());
  Eigen::Matrix<double, 4, 3> grad;
  for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
  {
    const double volume = Gradients(mesh, t, grad);
    const Eigen::Matrix4d local = volume * grad * grad.transpose();
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        entries.emplace_back(mesh.Tets[t][a], mesh.Tets[t][b], mesh.Conductivity[t] * local(a, b));
  }
  // Load: +-I0 / S spread over the electrode faces (each vertex a third of each face's area).
  Eigen::VectorXcd f = Eigen::VectorXcd::Zero(n);
  for (const auto& [e, sign] :
    { std::pair{ injection.Source, 1.0 }, std::pair{ injection.Sink, -1.0 } })
    for (const auto& face : electrodes[std::size_t(e)])
      for (int v : face)
        f[v] += sign * injection.Current * FaceArea(mesh, face) / (3.0 * area[std::size_t(e)]);

  // Ground: the vertex farthest from both current electrodes unless given.
  int ground = injection.Ground;
  if (ground >= n)
    throw std::invalid_argument("the ground vertex is outside the mesh");
  if (ground < 0)
  {
    double best = -1.0;
    for (int p = 0; p < n; ++p)
    {
      if (owner[std::size_t(p)] >= 0)
        continue;
      double nearest = 1e300;
      for (int e : { injection.Source, injection.Sink })
        for (const auto& face : electrodes[std::size_t(e)])
          nearest = std::min(nearest, (At(mesh, p) - At(mesh, face[0])).norm());
      if (nearest > best)
      {
        best = nearest;
        ground = p;
      }
    }
    if (ground < 0)
      ground = 0;
  }
  // U(ground) = 0: its row and column replaced by the identity.
  Eigen::SparseMatrix<Complex> K(n, n);
  std::vector<Eigen::Triplet<Complex>> kept;
  kept.reserve(entries.size());
  for (const auto& e : entries)
    if (e.row() != ground && e.col() != ground)
      kept.push_back(e);
  kept.emplace_back(ground, ground, Complex(1.0, 0.0));
  K.setFromTriplets(kept.begin(), kept.end());
  Eigen::VectorXcd rhs = f;
  rhs[ground] = 0.0;

  Eigen::SparseLU<Eigen::SparseMatrix<Complex>> lu;
  lu.compute(K);
  if (lu.info() != Eigen::Success)
    throw std::runtime_error(
      "the system is singular: is the mesh in several pieces? (" + lu.lastErrorMessage() + ")");
  const Eigen::VectorXcd u = lu.solve(rhs);

  FieldSolution s;
  s.Potential.assign(u.data(), u.data() + n);
  s.RelativeResidual = (K * u - rhs).norm() / std::max(rhs.norm(), 1e-300);
  s.ElectrodePotential.assign(std::size_t(ne), 0.0);
  for (int e = 0; e < ne; ++e)
    for (const auto& face : electrodes[std::size_t(e)])
      for (int v : face)
        s.ElectrodePotential[std::size_t(e)] +=
          u[v] * FaceArea(mesh, face) / (3.0 * area[std::size_t(e)]);
  s.Current.resize(mesh.Tets.size());
  for (std::size_t t = 0; t < mesh.Tets.size(); ++t)
  {
    Gradients(mesh, t, grad);
    for (int d = 0; d < 3; ++d)
    {
      Complex g = 0.0;
      for (int a = 0; a < 4; ++a)
        g += u[mesh.Tets[t][a]] * grad(a, d);
      s.Current[t][std::size_t(d)] = -mesh.Conductivity[t] * g;
    }
  }
  return s;
}

Complex TransferImpedance(
  const FieldSolution& solution, int plus, int minus, const Injection& injection)
{
  const int ne = int(solution.ElectrodePotential.size());
  if (plus < 0 || minus < 0 || plus >= ne || minus >= ne || plus == minus)
    throw std::invalid_argument("a measuring pair needs two different electrodes");
  return (solution.ElectrodePotential[std::size_t(plus)] -
           solution.ElectrodePotential[std::size_t(minus)]) /
    injection.Current;
}
}

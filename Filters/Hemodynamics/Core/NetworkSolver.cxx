#include "NetworkSolver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace pamtk::hemo
{
NetworkSolver::NetworkSolver(Network network, SolverOptions options, double initialPressure)
  : Net(std::move(network))
  , Options(options)
{
  this->Net.Validate();
  this->NodeConnections.resize(this->Net.Nodes.size());
  this->States.resize(this->Net.Vessels.size());
  for (std::size_t k = 0; k < this->Net.Vessels.size(); ++k)
  {
    Vessel& v = this->Net.Vessels[k];
    v.Wall.Rho = this->Net.Rho;
    this->NodeConnections[v.StartNode].push_back({ int(k), true });
    this->NodeConnections[v.EndNode].push_back({ int(k), false });
    this->Walls.push_back(ExpandNodeWalls(v, this->Net.Rho));
    std::vector<WallLaw> half;
    for (int j = 0; j < v.Cells; ++j)
    {
      WallLaw w = this->Walls[k][j];
      const WallLaw& b = this->Walls[k][j + 1];
      w.S0 = 0.5 * (w.S0 + b.S0);
      w.P0 = 0.5 * (w.P0 + b.P0);
      w.C0 = 0.5 * (w.C0 + b.C0);
      w.BetaPa = 0.5 * (w.BetaPa + b.BetaPa);
      half.push_back(w);
    }
    for (const WallLaw& w : this->Walls[k])
      if (w.Type != this->Walls[k][0].Type)
        throw std::invalid_argument(this->Where(int(k)) + ": its nodes mix wall law types");
    this->NodeLaws.emplace_back(this->Walls[k], this->Net.FrictionLaw, v.FrictionFactor);
    this->HalfLaws.emplace_back(half, this->Net.FrictionLaw, v.FrictionFactor);
    for (const WallLaw& w : this->Walls[k])
      this->States[k].S.push_back(w.Area(initialPressure));
    this->States[k].U.assign(v.Cells + 1, 0.0);
    for (std::size_t i = 0; i < this->States[k].S.size(); ++i)
    {
      if (!(this->States[k].S[i] > 0.0))
        throw std::invalid_argument("the initial pressure " + std::to_string(initialPressure) +
          " Pa gives no positive area in " + this->Where(int(k)) +
          ": start from the reference pressure");
    }
  }
  this->Pc.assign(this->Net.Nodes.size(), 0.0);
  this->Pc2.assign(this->Net.Nodes.size(), 0.0);
  for (std::size_t n = 0; n < this->Net.Nodes.size(); ++n)
  {
    const NodeKind kind = this->Net.Nodes[n].Kind;
    if (kind == NodeKind::OutletWindkessel || kind == NodeKind::OutletCoronary)
      this->Pc[n] = initialPressure;
    if (kind == NodeKind::OutletCoronary)
      this->Pc2[n] = initialPressure;
  }
  if (options.Scheme == TimeScheme::Implicit)
  {
    if (!(options.TimeStep > 0.0) || !std::isfinite(options.TimeStep))
      throw std::invalid_argument("the implicit scheme needs a positive time step (SolverOptions::"
                                  "TimeStep, e.g. the deck's dt)");
    this->Implicit = std::make_unique<ImplicitNetworkScheme>(this->Net, this->Walls, options.Theta);
  }
}

void NetworkSolver::SetState(std::vector<VesselState> state)
{
  if (state.size() != this->States.size())
    throw std::invalid_argument("SetState: " + std::to_string(state.size()) +
      " vessel states for " + std::to_string(this->States.size()) + " vessels");
  for (std::size_t k = 0; k < state.size(); ++k)
  {
    const std::size_t n = this->States[k].S.size();
    bool good = state[k].S.size() == n && state[k].U.size() == n;
    for (std::size_t i = 0; good && i < n; ++i)
      good = state[k].S[i] > 0.0 && std::isfinite(state[k].S[i]) && std::isfinite(state[k].U[i]);
    if (!good)
      throw std::invalid_argument("SetState: " + this->Where(int(k)) +
        " needs one positive, finite area and one finite velocity per node");
  }
  this->States = std::move(state);
}

NetworkSolver::PointLaws::PointLaws(
  const std::vector<WallLaw>& walls, const Friction& friction, double factor)
{
  this->Type = walls.empty() ? WallLawType::ExpLn : walls[0].Type;
  const bool root = this->Type != WallLawType::ExpLn; // beta or Olufsen: E, E / (2 rho)
  for (const WallLaw& w : walls)
  {
    this->S0.push_back(w.S0);
    this->InvS0.push_back(1.0 / w.S0);
    this->P0.push_back(w.P0);
    this->A.push_back(root ? w.BetaPa : w.Rho * w.C0 * w.C0);
    this->B.push_back(root ? w.BetaPa / (2.0 * w.Rho) : w.C0 * w.C0);
  }
  const bool paper = friction.Type == FrictionType::Paper;
  this->Paper = paper ? 1.0 : 0.0;
  this->Viscous = factor * M_PI * friction.Nu * (paper ? -4.0 : -2.0 * (friction.Gamma + 2.0));
}

// AVX2 where the processor has it (chosen at load time), SSE2 otherwise: 4 roots at a time.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void NetworkSolver::PointLaws::Evaluate(int n, const double* S, const double* u, double invRho,
  double* pRho, double* c, double* f) const
{
  const double *invS0 = this->InvS0.data(), *s0 = this->S0.data(), *p0 = this->P0.data(),
               *a = this->A.data(), *b = this->B.data();
  if (this->Type ==
    WallLawType::Beta) // p = p_ext + beta (sqrt(S~) - 1), c^2 = beta sqrt(S~) / (2 rho)
  {
    for (int i = 0; i < n; ++i)
      pRho[i] = (p0[i] + a[i] * (std::sqrt(S[i] * invS0[i]) - 1.0)) * invRho;
    if (c)
      for (int i = 0; i < n; ++i)
        c[i] = std::sqrt(b[i] * std::sqrt(S[i] * invS0[i]));
  }
  else if (this->Type ==
    WallLawType::Olufsen) // p = p_ref + E (1 - sqrt(S0 / S)), c^2 = E sqrt(S0 / S) / (2 rho)
  {
    for (int i = 0; i < n; ++i)
      pRho[i] = (p0[i] + a[i] * (1.0 - std::sqrt(s0[i] / S[i]))) * invRho;
    if (c)
      for (int i = 0; i < n; ++i)
        c[i] = std::sqrt(b[i] * std::sqrt(s0[i] / S[i]));
  }
  else // (9.11, 9.12); c^2 = c_k^2 S~ e^{S~ - 1} for S~ > 1, c_k^2 below
  {
    for (int i = 0; i < n; ++i)
    {
      const double s = S[i] * invS0[i];
      if (s > 1.0)
      {
        const double e = std::exp(s - 1.0);
        pRho[i] = (p0[i] + a[i] * (e - 1.0)) * invRho;
        if (c)
          c[i] = std::sqrt(b[i] * s * e);
      }
      else
      {
        pRho[i] = (p0[i] + a[i] * std::log(s)) * invRho;
        if (c)
          c[i] = std::sqrt(b[i]);
      }
    }
  }
  // (9.8): -(4 pi nu u / (S S~)) (S~ + 1 / S~) = -4 pi nu u / S (1 + 1 / S~^2); the profile law
  // -2 (gamma + 2) pi nu u / S.
  for (int i = 0; i < n; ++i)
  {
    const double invS = 1.0 / S[i], inv = s0[i] * invS; // 1 / S~
    f[i] = this->Viscous * u[i] * invS * (1.0 + this->Paper * inv * inv);
  }
}

void NetworkSolver::ThrowBadState(int vessel, int node) const
{
  std::ostringstream s;
  s << "non-positive or NaN area at node " << node << " of " << this->Where(vessel);
  throw SimulationError(s.str());
}

std::string NetworkSolver::Where(int vessel) const
{
  std::ostringstream s;
  s << "vessel " << vessel;
  if (!this->Net.Vessels[vessel].Name.empty())
    s << " (" << this->Net.Vessels[vessel].Name << ")";
  s << " at t = " << this->T << " s";
  return s.str();
}

double NetworkSolver::Pressure(int vessel, int node) const
{
  return this->Walls[vessel][node].Pressure(this->States[vessel].S[node]);
}

double NetworkSolver::Flow(int vessel, int node) const
{
  return this->States[vessel].S[node] * this->States[vessel].U[node];
}

double NetworkSolver::StableTimeStep() const
{
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < this->Net.Vessels.size(); ++k)
  {
    const Vessel& v = this->Net.Vessels[k];
    const double h = v.Length / v.Cells;
    const VesselState& s = this->States[k];
    for (std::size_t i = 0; i < s.S.size(); ++i)
      dt = std::min(dt, h / (std::abs(s.U[i]) + this->Walls[k][i].WaveSpeed(s.S[i])));
  }
  return this->Options.Courant * dt;
}

void NetworkSolver::UpdateInterior(int k, double dt, VesselState& next)
{
  const Vessel& v = this->Net.Vessels[k];
  const VesselState& s = this->States[k];
  const int n = v.Cells;
  const double h = v.Length / n, rho = this->Net.Rho;
  const std::vector<WallLaw>& wall = this->Walls[k];
  const double invRho = 1.0 / rho, alpha = this->Net.MomentumFluxCoefficient;

  // The node quantities of this step (EvaluateNodes), and scratch for the rest.
  Scratch& w = this->Work;
  const NodeValues& node = this->Nodes[k];
  // Lax-Wendroff (Richtmyer) half step at j + 1/2 with its fluxes and friction.
  std::vector<double>&hS = w.HS, &hU = w.HU;
  for (std::vector<double>* a : { &hS, &hU, &w.HFS, &w.HFU, &w.HF })
    a->resize(n);
  const double ratio = 0.5 * dt / h;
  bool positive = true;
  for (int j = 0; j < n; ++j)
  {
    const double S1 = s.S[j], S2 = s.S[j + 1], u1 = s.U[j], u2 = s.U[j + 1];
    hS[j] = 0.5 * (S1 + S2) - ratio * (S2 * u2 - S1 * u1);
    hU[j] = 0.5 * (u1 + u2) - ratio * (node.G[j + 1] - node.G[j]) +
      0.25 * dt * (node.F[j] + node.F[j + 1]);
    positive &= hS[j] > 0.0;
  }
  if (!positive)
    throw SimulationError("the area became non-positive in " + this->Where(k) +
      ": the time step is unstable or the inflow too large for the vessel");
  this->HalfLaws[k].Evaluate(n, hS.data(), hU.data(), invRho, w.HFU.data(), nullptr, w.HF.data());
  for (int j = 0; j < n; ++j)
  {
    w.HFS[j] = hS[j] * hU[j];
    w.HFU[j] += 0.5 * hU[j] * hU[j];
  }
  // Rusanov's interface flux, needed only next to the (few) nodes that take it.
  auto rusanov = [&](int j, double& fS, double& fU)
  {
    const double S1 = s.S[j], S2 = s.S[j + 1], u1 = s.U[j], u2 = s.U[j + 1];
    const double a = std::max(std::abs(u1) + node.C[j], std::abs(u2) + node.C[j + 1]);
    // Diffusing S - S0(x), not S, keeps a tapered vessel at rest (well-balanced).
    fS = 0.5 * (S1 * u1 + S2 * u2) - 0.5 * a * ((S2 - wall[j + 1].S0) - (S1 - wall[j].S0));
    fU = 0.5 * (node.G[j] + node.G[j + 1]) - 0.5 * a * (u2 - u1);
  };
  // The bounds of a monotone update at node i: the range of q_{i-1}, q_i, q_{i+1}. Where the
  // solution is smooth (second differences of one sign and within a factor 2 over i-1..i+1: a
  // resolved peak, not the ringing behind a front) the range is widened to the extremum of the
  // parabola through the three values when it lies between x_{i-1} and x_{i+1}, since a smooth
  // peak between nodes may move onto node i: smooth extrema keep second order.
  auto secondDifference = [n](const std::vector<double>& q, int i)
  {
    i = std::clamp(i, 1, n - 1);
    return q[i + 1] - 2.0 * q[i] + q[i - 1];
  };
  auto acceptable = [&](const std::vector<double>& q, int i, double x)
  {
    double lo = std::min({ q[i - 1], q[i], q[i + 1] }), hi = std::max({ q[i - 1], q[i], q[i + 1] });
    if (x >= lo && x <= hi)
      return true;
    const double a = secondDifference(q, i - 1), d2 = secondDifference(q, i),
                 b = secondDifference(q, i + 1);
    const double smallest = std::min({ std::abs(a), std::abs(d2), std::abs(b) });
    const double largest = std::max({ std::abs(a), std::abs(d2), std::abs(b) });
    const bool smooth = a * d2 > 0.0 && b * d2 > 0.0 && largest <= 2.0 * smallest;
    const double d1 = 0.5 * (q[i + 1] - q[i - 1]);
    if (!smooth || std::abs(d1) > std::abs(d2))
      return false;
    const double vertex = q[i] - 0.5 * d1 * d1 / d2;
    return x >= std::min(lo, vertex) && x <= std::max(hi, vertex);
  };
  for (int i = 1; i < n; ++i)
  {
    const double highS = s.S[i] - dt / h * (w.HFS[i] - w.HFS[i - 1]);
    double highU = s.U[i] - dt / h * (w.HFU[i] - w.HFU[i - 1]) + 0.5 * dt * (w.HF[i] + w.HF[i - 1]);
    if (alpha != 1.0) // the momentum-flux source at node i, time n + 1/2, from the half step
    {
      const double u = 0.5 * (hU[i - 1] + hU[i]), S = 0.5 * (hS[i - 1] + hS[i]);
      highU -=
        dt * (alpha - 1.0) * u * ((hU[i] - hU[i - 1]) / h + (w.HFS[i] - w.HFS[i - 1]) / (h * S));
    }
    // First order where the second-order update would create a new extremum.
    if (acceptable(s.S, i, highS) && acceptable(s.U, i, highU))
    {
      next.S[i] = highS;
      next.U[i] = highU;
    }
    else
    {
      double lS, lU, rS, rU;
      rusanov(i - 1, lS, lU);
      rusanov(i, rS, rU);
      next.S[i] = s.S[i] - dt / h * (rS - lS);
      next.U[i] = s.U[i] - dt / h * (rU - lU) + dt * node.F[i];
    }
    if (!(next.S[i] > 0.0) || !std::isfinite(next.S[i]) || !std::isfinite(next.U[i]))
      this->ThrowBadState(k, i);
  }
}

NetworkSolver::EndRelation NetworkSolver::Compatibility(int k, bool atStart, double dt) const
{
  const Vessel& v = this->Net.Vessels[k];
  const VesselState& s = this->States[k];
  const double h = v.Length / v.Cells;
  const int end = atStart ? 0 : v.Cells, inner = atStart ? 1 : v.Cells - 1;
  // The outgoing characteristic: u - c at x = 0, u + c at x = L; its foot at time t.
  const WallLaw& wall = this->Walls[k][end];
  const double c = wall.WaveSpeed(s.S[end]);
  const double speed = atStart ? s.U[end] - c : s.U[end] + c;
  const double w = std::clamp(std::abs(speed) * dt / h, 0.0, 1.0);
  const double S = s.S[end] + w * (s.S[inner] - s.S[end]);
  const double u = s.U[end] + w * (s.U[inner] - s.U[end]);
  const double cf = wall.WaveSpeed(S);
  // A tapered vessel's pressure also changes along x at fixed S: -(1/rho) dp/dx|_S joins f.
  const WallLaw& other = this->Walls[k][inner];
  const double dpdx =
    (atStart ? other.Pressure(S) - wall.Pressure(S) : wall.Pressure(S) - other.Pressure(S)) / h;
  double f = v.FrictionFactor * this->Net.FrictionLaw(S, u, wall.S0) - dpdx / this->Net.Rho;
  if (this->Net.MomentumFluxCoefficient != 1.0)
    f += this->MomentumFluxSource(k, end);
  // du -+ (c / S) dS = f dt along the characteristic.
  return { S, u + f * dt, atStart ? cf / S : -cf / S };
}

void NetworkSolver::SolveBoundary(
  int node, const EndRelation& rel, double dt, std::vector<VesselState>& next)
{
  const NodeCondition& bc = this->Net.Nodes[node];
  const Connection& end = this->NodeConnections[node][0];
  const Vessel& v = this->Net.Vessels[end.Vessel];
  const int i = end.AtStart ? 0 : v.Cells;
  const WallLaw& wall = this->Walls[end.Vessel][i];
  const double sigma = end.AtStart ? -1.0 : 1.0; // flow out of the vessel = sigma S u
  const double t = this->T + dt;
  double S = this->States[end.Vessel].S[i];

  auto newton = [&](auto residual)
  {
    for (int it = 0; it < this->Options.NewtonIterations; ++it)
    {
      double r, dr;
      residual(S, r, dr);
      if (!(dr != 0.0) || !std::isfinite(r))
        break;
      double step = r / dr;
      while (S - step <= 0.0)
        step *= 0.5;
      S -= step;
      if (std::abs(step) <= 1e-14 * S)
        return;
    }
    std::ostringstream m;
    m << "Newton failed at the boundary node " << node << " of " << this->Where(end.Vessel);
    throw SimulationError(m.str());
  };
  switch (bc.Kind)
  {
    case NodeKind::InletFlow:
    {
      const double Q = bc.Table(t); // into the vessel: -sigma S (A + B S) = Q
      newton(
        [&](double x, double& r, double& dr)
        {
          r = sigma * x * rel.Velocity(x) + Q;
          dr = sigma * rel.FlowSlope(x);
        });
      break;
    }
    case NodeKind::InletPressure:
      S = wall.Area(bc.Table(t));
      break;
    case NodeKind::InletVelocity: // u into the vessel: -sigma u = u(t), with u = U + B (S - Sf)
      S = rel.Sf + (-sigma * bc.Table(t) - rel.U) / rel.B;
      break;
    case NodeKind::OutletReflection:
    {
      // Linearised about the state at the reference pressure: the incoming characteristic
      // perturbation is -Rt times the outgoing one, u = m (S - Sr).
      const double Sr = wall.Area(bc.VenousPressure), k = wall.WaveSpeed(Sr) / Sr;
      if (bc.Reflection <= -1.0 + 1e-12)
      {
        S = Sr; // an open end: the reference pressure
        break;
      }
      const double m = sigma * k * (1.0 - bc.Reflection) / (1.0 + bc.Reflection);
      S = (rel.U - rel.B * rel.Sf + m * Sr) / (m - rel.B);
      break;
    }
    case NodeKind::OutletResistance:
    case NodeKind::OutletWindkessel:
    case NodeKind::OutletCoronary:
    {
      const double downstream =
        bc.Kind == NodeKind::OutletResistance ? bc.VenousPressure : this->Pc[node];
      const double K = end.AtStart ? v.StartLoss : v.EndLoss;
      newton(
        [&](double x, double& r, double& dr)
        {
          const double q = sigma * x * rel.Velocity(x), aq = std::abs(q);
          r = wall.Pressure(x) - downstream - (bc.R1 + K * aq) * q;
          dr = wall.Slope(x) - (bc.R1 + 2.0 * K * aq) * sigma * rel.FlowSlope(x);
        });
      break;
    }
    case NodeKind::Junction:
      break;
  }
  next[end.Vessel].S[i] = S;
  next[end.Vessel].U[i] = rel.Velocity(S);
  if (!(S > 0.0) || !std::isfinite(S) || !std::isfinite(next[end.Vessel].U[i]))
    this->ThrowBadState(end.Vessel, i);
}

void NetworkSolver::SolveJunction(
  int node, const std::vector<EndRelation>& rel, std::vector<VesselState>& next)
{
  const std::vector<Connection>& ends = this->NodeConnections[node];
  const std::size_t m = ends.size();
  JunctionScratch& w = this->JunctionWork;
  for (std::vector<double>* a : { &w.S, &w.Eps, &w.R, &w.K, &w.J, &w.G, &w.Res })
    a->resize(m);
  std::vector<double>&S = w.S, &eps = w.Eps, &R = w.R, &K = w.K, &J = w.J, &g = w.G, &r = w.Res;
  double p = 0.0;
  for (std::size_t k = 0; k < m; ++k)
  {
    const Vessel& v = this->Net.Vessels[ends[k].Vessel];
    const int i = ends[k].AtStart ? 0 : v.Cells;
    S[k] = this->States[ends[k].Vessel].S[i];
    eps[k] = ends[k].AtStart ? -1.0 : 1.0; // (9.9, 9.10): +1 incoming (x = L), -1 outgoing
    R[k] = ends[k].AtStart ? v.StartResistance : v.EndResistance;
    K[k] = ends[k].AtStart ? v.StartLoss : v.EndLoss;
    p += this->Walls[ends[k].Vessel][i].Pressure(S[k]) / double(m);
  }
  // rho / 2 for the total pressure p + rho u^2 / 2, 0 for the static one.
  const double dynamic = this->Net.Nodes[node].TotalPressure ? 0.5 * this->Net.Rho : 0.0;
  bool converged = false;
  int polish = 1; // one more Newton step after convergence: (9.10) then holds to round-off
  for (int it = 0; it < this->Options.NewtonIterations && polish >= 0; ++it)
  {
    // r_k = p_k(S_k) [+ rho u_k^2 / 2] - p - eps_k (R_k + K_k |q_k|) q_k, q_k = S_k u_k (9.9,
    // with a stenosis's quadratic loss, static or total pressure); r_m = sum eps_k q_k (9.10)
    double rm = 0.0, qmax = 0.0, sumGJ = 0.0, sumGRJ = 0.0;
    for (std::size_t k = 0; k < m; ++k)
    {
      const Vessel& v = this->Net.Vessels[ends[k].Vessel];
      const WallLaw& wall = this->Walls[ends[k].Vessel][ends[k].AtStart ? 0 : v.Cells];
      const double u = rel[k].Velocity(S[k]);
      const double q = S[k] * u, aq = std::abs(q);
      const double dq = rel[k].FlowSlope(S[k]);
      r[k] = wall.Pressure(S[k]) + dynamic * u * u - p - eps[k] * (R[k] + K[k] * aq) * q;
      J[k] =
        wall.Slope(S[k]) + 2.0 * dynamic * u * rel[k].B - eps[k] * (R[k] + 2.0 * K[k] * aq) * dq;
      g[k] = eps[k] * dq;
      rm += eps[k] * S[k] * u;
      qmax = std::max(qmax, std::abs(S[k] * u));
      sumGJ += g[k] / J[k];
      sumGRJ += g[k] * r[k] / J[k];
    }
    if (!(sumGJ != 0.0) || !std::isfinite(sumGJ))
      break;
    // The arrow-shaped Newton system J_k dS_k - dp = -r_k, sum g_k dS_k = -r_m, by elimination.
    const double dp = (-rm + sumGRJ) / sumGJ;
    double worst = 0.0;
    for (std::size_t k = 0; k < m; ++k)
    {
      double dS = (dp - r[k]) / J[k];
      while (S[k] + dS <= 0.0)
        dS *= 0.5;
      S[k] += dS;
      worst = std::max(worst, std::abs(dS) / S[k]);
    }
    p += dp;
    converged = worst <= this->Options.NewtonTolerance;
    polish -= converged ? 1 : 0;
  }
  if (!converged)
  {
    std::ostringstream s;
    s << "Newton failed at junction node " << node << " at t = " << this->T
      << " s: check the vessels' parameters and the time step";
    throw SimulationError(s.str());
  }
  for (std::size_t k = 0; k < m; ++k)
  {
    const Vessel& v = this->Net.Vessels[ends[k].Vessel];
    const int i = ends[k].AtStart ? 0 : v.Cells;
    next[ends[k].Vessel].S[i] = S[k];
    next[ends[k].Vessel].U[i] = rel[k].Velocity(S[k]);
    if (!std::isfinite(S[k]) || !std::isfinite(next[ends[k].Vessel].U[i]))
      this->ThrowBadState(ends[k].Vessel, i);
  }
  this->JunctionImbalance = std::max(this->JunctionImbalance, this->JunctionBalance(node, next));
}

double NetworkSolver::JunctionBalance(int node, const std::vector<VesselState>& states) const
{
  // The imbalance relative to the largest flow, or to 1e-6 of the characteristic flux S c when
  // the flows are smaller: the characteristic relation u = U + (c / S)(S - Sf) turns the
  // round-off of S (1e-16 S) into eps S c of flow, a floor no solver of it can pass.
  double balance = 0.0, scale = 0.0;
  for (const Connection& c : this->NodeConnections[std::size_t(node)])
  {
    const int i = c.AtStart ? 0 : this->Net.Vessels[c.Vessel].Cells;
    const double S = states[c.Vessel].S[i], Q = S * states[c.Vessel].U[i];
    balance += (c.AtStart ? -1.0 : 1.0) * Q;
    scale = std::max({ scale, std::abs(Q), 1e-6 * S * this->Walls[c.Vessel][i].WaveSpeed(S) });
  }
  return std::abs(balance) / scale;
}

void NetworkSolver::EvaluateNodes()
{
  this->Nodes.resize(this->Net.Vessels.size());
  for (std::size_t k = 0; k < this->Net.Vessels.size(); ++k)
  {
    const VesselState& s = this->States[k];
    NodeValues& node = this->Nodes[k];
    node.G.resize(s.S.size());
    node.C.resize(s.S.size());
    node.F.resize(s.S.size());
    const int n = int(s.S.size());
    this->NodeLaws[k].Evaluate(
      n, s.S.data(), s.U.data(), 1.0 / this->Net.Rho, node.G.data(), node.C.data(), node.F.data());
    for (int i = 0; i < n; ++i)
      node.G[i] += 0.5 * s.U[i] * s.U[i];
    if (this->Net.MomentumFluxCoefficient != 1.0)
    {
      // -(alpha - 1) u (du/dx + dQ/dx / S): central differences inside, one-sided at the ends.
      const double c = -(this->Net.MomentumFluxCoefficient - 1.0);
      const double inv2h = 0.5 * this->Net.Vessels[k].Cells / this->Net.Vessels[k].Length;
      const double *S = s.S.data(), *u = s.U.data();
      for (int i = 1; i < n - 1; ++i)
        node.F[i] += c * u[i] *
          (inv2h * (u[i + 1] - u[i - 1]) +
            inv2h * (S[i + 1] * u[i + 1] - S[i - 1] * u[i - 1]) / S[i]);
      node.F[0] += this->MomentumFluxSource(int(k), 0);
      node.F[n - 1] += this->MomentumFluxSource(int(k), n - 1);
    }
  }
}

double NetworkSolver::MomentumFluxSource(int k, int i) const
{
  // -(alpha - 1) u (du/dx + dQ/dx / S) at node i: central differences, one-sided at the ends.
  const VesselState& s = this->States[k];
  const Vessel& v = this->Net.Vessels[k];
  const int n = v.Cells, a = std::max(i - 1, 0), b = std::min(i + 1, n);
  const double dx = (b - a) * v.Length / n;
  const double du = (s.U[b] - s.U[a]) / dx, dQ = (s.S[b] * s.U[b] - s.S[a] * s.U[a]) / dx;
  return -(this->Net.MomentumFluxCoefficient - 1.0) * s.U[i] * (du + dQ / s.S[i]);
}

double NetworkSolver::Step(double maxDt)
{
  if (this->Implicit)
  {
    const double dt = std::min(maxDt, this->Options.TimeStep);
    if (!(dt > 0.0) || !std::isfinite(dt))
      throw SimulationError("no positive time step at t = " + std::to_string(this->T) + " s");
    this->Implicit->Advance(this->T, dt, this->States, this->Pc, this->Pc2,
      this->Options.ImplicitTolerance, this->Options.NewtonIterations);
    this->NewtonCount += this->Implicit->Iterations();
    this->T += dt;
    // The junctions' mass balance as the explicit step measures it (Newton leaves its tolerance).
    this->JunctionImbalance = 0.0;
    for (std::size_t n = 0; n < this->Net.Nodes.size(); ++n)
      if (this->Net.Nodes[n].Kind == NodeKind::Junction)
        this->JunctionImbalance =
          std::max(this->JunctionImbalance, this->JunctionBalance(int(n), this->States));
    return dt;
  }
  // Pressure, wave speed and friction at every node once: for the CFL step and the update.
  this->EvaluateNodes();
  double stable = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < this->Net.Vessels.size(); ++k)
  {
    const double h = this->Net.Vessels[k].Length / this->Net.Vessels[k].Cells;
    double fastest = 0.0;
    for (std::size_t i = 0; i < this->Nodes[k].C.size(); ++i)
      fastest = std::max(fastest, std::abs(this->States[k].U[i]) + this->Nodes[k].C[i]);
    stable = std::min(stable, h / fastest);
  }
  const double dt = std::min(maxDt, this->Options.Courant * stable);
  if (!(dt > 0.0) || !std::isfinite(dt))
  {
    throw SimulationError("no stable time step at t = " + std::to_string(this->T) + " s");
  }
  // Every node of next is written below (interiors by UpdateInterior, ends by the node
  // solvers), so only its shape is set: no copy of the state.
  std::vector<VesselState>& next = this->Next;
  next.resize(this->States.size());
  for (std::size_t k = 0; k < next.size(); ++k)
  {
    next[k].S.resize(this->States[k].S.size());
    next[k].U.resize(this->States[k].U.size());
  }
  for (std::size_t k = 0; k < this->Net.Vessels.size(); ++k)
    this->UpdateInterior(int(k), dt, next[k]);

  // Windkessels: C dPc/dt = Q - (Pc - Pv) / R2 with the outflow at time t. Coronary beds:
  // Ca dP1/dt = Q - (P1 - P2) / Ram, Cim d(P2 - Pim)/dt = (P1 - P2) / Ram - (P2 - Pv) / Rv.
  for (std::size_t n = 0; n < this->Net.Nodes.size(); ++n)
  {
    const NodeCondition& bc = this->Net.Nodes[n];
    if (bc.Kind != NodeKind::OutletWindkessel && bc.Kind != NodeKind::OutletCoronary)
      continue;
    const Connection& end = this->NodeConnections[n][0];
    const Vessel& v = this->Net.Vessels[end.Vessel];
    const int i = end.AtStart ? 0 : v.Cells;
    const double Q = (end.AtStart ? -1.0 : 1.0) * this->Flow(end.Vessel, i);
    if (bc.Kind == NodeKind::OutletWindkessel)
    {
      this->Pc[n] += dt / bc.C * (Q - (this->Pc[n] - bc.VenousPressure) / bc.R2);
      continue;
    }
    const double p1 = this->Pc[n], p2 = this->Pc2[n], micro = (p1 - p2) / bc.R2;
    this->Pc[n] += dt / bc.C * (Q - micro);
    this->Pc2[n] += dt / bc.C2 * (micro - (p2 - bc.VenousPressure) / bc.R3) +
      bc.Table(this->T + dt) - bc.Table(this->T);
  }

  this->JunctionImbalance = 0.0;
  for (std::size_t n = 0; n < this->Net.Nodes.size(); ++n)
  {
    std::vector<EndRelation>& relations = this->Relations;
    relations.clear();
    for (const Connection& c : this->NodeConnections[n])
      relations.push_back(this->Compatibility(c.Vessel, c.AtStart, dt));
    if (this->Net.Nodes[n].Kind == NodeKind::Junction)
      this->SolveJunction(int(n), relations, next);
    else
      this->SolveBoundary(int(n), relations[0], dt, next);
  }
  this->States.swap(next); // every node of next was checked where it was computed
  this->T += dt;
  return dt;
}

void NetworkSolver::AdvanceTo(double t)
{
  while (this->T < t - 1e-14 * std::max(1.0, std::abs(t)))
    this->Step(t - this->T);
}
}

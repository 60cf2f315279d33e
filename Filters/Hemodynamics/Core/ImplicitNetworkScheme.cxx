#include "ImplicitNetworkScheme.h"

#include "NetworkSolver.h"

#include <Eigen/SparseCore>
#include <klu.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pamtk::hemo
{
// SuiteSparse's KLU (sparse LU for circuit-like matrices: block triangular form, AMD ordering):
// analysed once, factored with pivoting once, then refactored on the same pivots (again with
// pivoting when the refactored pivots are poor). Eigen's SparseLU, refactored in full each
// Newton iteration, took 7.7x as long on 12_AortoFem_Pulse_R (Benchmarks/README.md).
struct ImplicitNetworkScheme::Solver
{
  Eigen::SparseMatrix<double> A; // compressed columns: KLU's layout
  klu_common Common;
  klu_symbolic* Symbolic = nullptr;
  klu_numeric* Numeric = nullptr;
  Solver() { klu_defaults(&this->Common); }
  ~Solver()
  {
    if (this->Numeric)
      klu_free_numeric(&this->Numeric, &this->Common);
    if (this->Symbolic)
      klu_free_symbolic(&this->Symbolic, &this->Common);
  }
  /// Factors A; false if it is singular.
  bool Factor()
  {
    int* p = this->A.outerIndexPtr();
    int* i = this->A.innerIndexPtr();
    double* x = this->A.valuePtr();
    const int n = int(this->A.rows());
    if (!this->Symbolic)
      this->Symbolic = klu_analyze(n, p, i, &this->Common);
    if (!this->Symbolic)
      return false;
    if (this->Numeric && klu_refactor(p, i, x, this->Symbolic, this->Numeric, &this->Common) &&
      klu_rcond(this->Symbolic, this->Numeric, &this->Common) && this->Common.rcond > 1e-12)
      return true;
    if (this->Numeric)
      klu_free_numeric(&this->Numeric, &this->Common);
    this->Numeric = klu_factor(p, i, x, this->Symbolic, &this->Common);
    return this->Numeric != nullptr && this->Common.status == KLU_OK;
  }
  /// b := A^-1 b
  void Solve(double* b)
  {
    klu_solve(this->Symbolic, this->Numeric, int(this->A.rows()), 1, b, &this->Common);
  }
};

namespace
{
/// S f_fr(S, Q / S) x factor, the friction of the flow equation, and its derivatives.
struct FrictionTerm
{
  double F, dS, dQ;
};
FrictionTerm FrictionOf(const Friction& fr, double factor, double S, double Q, double S0)
{
  if (fr.Type == FrictionType::Profile) // -2 (gamma + 2) pi nu Q / S
  {
    const double k = -2.0 * (fr.Gamma + 2.0) * M_PI * fr.Nu * factor;
    return { k * Q / S, -k * Q / (S * S), k / S };
  }
  // The paper's (9.8): -4 pi nu Q (1 / S + S0^2 / S^3)
  const double k = -4.0 * M_PI * fr.Nu * factor, s2 = S0 * S0;
  const double g = 1.0 / S + s2 / (S * S * S), dg = -1.0 / (S * S) - 3.0 * s2 / (S * S * S * S);
  return { k * Q * g, k * Q * dg, k * g };
}

/// A cell's momentum space term from its two ends' states, phi = alpha (Qb^2 / Sb - Qa^2 / Sa) / h
/// + (Sa + Sb) / (2 rho h) (pb - pa) - (fa + fb) / 2, with the end pressures and frictions its
/// derivatives use (the Newton rows at the new time, the old time's term once per step).
struct CellMomentum
{
  double Phi, Pa, Pb;
  FrictionTerm Fa, Fb;
};
CellMomentum CellMomentumOf(const Network& net, const Vessel& v, const WallLaw& wa,
  const WallLaw& wb, double h, double Sa, double Qa, double Sb, double Qb)
{
  CellMomentum c;
  c.Pa = wa.Pressure(Sa);
  c.Pb = wb.Pressure(Sb);
  c.Fa = FrictionOf(net.FrictionLaw, v.FrictionFactor, Sa, Qa, wa.S0);
  c.Fb = FrictionOf(net.FrictionLaw, v.FrictionFactor, Sb, Qb, wb.S0);
  c.Phi = net.MomentumFluxCoefficient * (Qb * Qb / Sb - Qa * Qa / Sa) / h +
    (Sa + Sb) / (2.0 * net.Rho * h) * (c.Pb - c.Pa) - 0.5 * (c.Fa.F + c.Fb.F);
  return c;
}
}

ImplicitNetworkScheme::ImplicitNetworkScheme(
  const Network& net, const std::vector<std::vector<WallLaw>>& walls, double theta)
  : Net(net)
  , Walls(walls)
  , Theta(theta)
  , LU(std::make_unique<Solver>())
{
  if (!(theta >= 0.5 && theta <= 1.0))
    throw std::invalid_argument(
      "the implicit scheme's theta must be in [0.5, 1] (0.5: second order, undamped)");
  this->NodeEnds.resize(net.Nodes.size());
  for (std::size_t k = 0; k < net.Vessels.size(); ++k)
  {
    this->Offset.push_back(this->Unknowns);
    this->Unknowns += 2 * (net.Vessels[k].Cells + 1);
    this->FirstCell.push_back(this->Cells);
    this->Cells += net.Vessels[k].Cells;
    this->NodeEnds[net.Vessels[k].StartNode].push_back({ int(k), true });
    this->NodeEnds[net.Vessels[k].EndNode].push_back({ int(k), false });
  }
  this->Capacitor.assign(net.Nodes.size(), -1);
  this->Capacitor2.assign(net.Nodes.size(), -1);
  for (std::size_t n = 0; n < net.Nodes.size(); ++n)
  {
    if (net.Nodes[n].Kind == NodeKind::OutletReflection)
      throw std::invalid_argument("node " + std::to_string(n) +
        ": a reflection-coefficient outlet has no implicit form; use the explicit scheme or a "
        "resistance or Windkessel outlet");
    if (net.Nodes[n].Kind == NodeKind::OutletWindkessel ||
      net.Nodes[n].Kind == NodeKind::OutletCoronary)
      this->Capacitor[n] = this->Unknowns++;
    if (net.Nodes[n].Kind == NodeKind::OutletCoronary)
      this->Capacitor2[n] = this->Unknowns++;
  }
}

ImplicitNetworkScheme::~ImplicitNetworkScheme() = default;

// The residual F(X) of the step's equations and its Jacobian entries, in a fixed order: the first
// call records their pattern (and builds the matrix), later calls add into the matrix's values.
void ImplicitNetworkScheme::Assemble(double t, double dt)
{
  const Network& net = this->Net;
  const double th = this->Theta, rho = net.Rho, alpha = net.MomentumFluxCoefficient;
  const bool record = this->Pattern.empty();
  std::size_t entry = 0;
  double* a = this->LU->A.valuePtr();
  const auto add = [&](int row, int col, double v)
  {
    if (record)
      this->Pattern.emplace_back(row, col);
    else
      a[this->Slot[entry]] += v;
    ++entry;
  };
  if (!record)
    std::fill(a, a + this->LU->A.nonZeros(), 0.0);
  const double* x = this->X.data();
  double* F = this->F.data();

  // Cells: continuity and momentum.
  for (std::size_t k = 0; k < net.Vessels.size(); ++k)
  {
    const Vessel& v = net.Vessels[k];
    const std::vector<WallLaw>& walls = this->Walls[k];
    const int o = this->Offset[k];
    const double h = v.Length / v.Cells;
    for (int j = 0; j < v.Cells; ++j)
    {
      const int sa = o + 2 * j, qa = sa + 1, sb = sa + 2, qb = sa + 3;
      const double Sa = x[sa], Qa = x[qa], Sb = x[sb], Qb = x[qb];
      const int rc = o + 1 + 2 * j, rm = rc + 1;
      F[rc] = (Sa + Sb - this->Old[sa] - this->Old[sb]) / (2.0 * dt) + th * (Qb - Qa) / h +
        this->OldFlux[2 * (this->FirstCell[k] + j)];
      add(rc, sa, 1.0 / (2.0 * dt));
      add(rc, sb, 1.0 / (2.0 * dt));
      add(rc, qa, -th / h);
      add(rc, qb, th / h);

      const CellMomentum cell = CellMomentumOf(net, v, walls[j], walls[j + 1], h, Sa, Qa, Sb, Qb);
      const FrictionTerm &fa = cell.Fa, &fb = cell.Fb;
      const double mean = (Sa + Sb) / (2.0 * rho * h);
      F[rm] = (Qa + Qb - this->Old[qa] - this->Old[qb]) / (2.0 * dt) + th * cell.Phi +
        this->OldFlux[2 * (this->FirstCell[k] + j) + 1];
      const double dp = (cell.Pb - cell.Pa) / (2.0 * rho * h);
      add(rm, sa,
        th * (alpha * Qa * Qa / (Sa * Sa * h) + dp - mean * walls[j].Slope(Sa) - 0.5 * fa.dS));
      add(rm, sb,
        th * (-alpha * Qb * Qb / (Sb * Sb * h) + dp + mean * walls[j + 1].Slope(Sb) - 0.5 * fb.dS));
      add(rm, qa, 1.0 / (2.0 * dt) + th * (-2.0 * alpha * Qa / (Sa * h) - 0.5 * fa.dQ));
      add(rm, qb, 1.0 / (2.0 * dt) + th * (2.0 * alpha * Qb / (Sb * h) - 0.5 * fb.dQ));
    }
  }

  // Nodes: each vessel end's row is the first (start) or last (end) of its vessel's rows.
  const double tn = t + dt;
  for (std::size_t n = 0; n < net.Nodes.size(); ++n)
  {
    const NodeCondition& bc = net.Nodes[n];
    const std::vector<End>& ends = this->NodeEnds[n];
    const auto rowOf = [&](const End& e)
    { return this->Offset[e.Vessel] + (e.AtStart ? 0 : 2 * net.Vessels[e.Vessel].Cells + 1); };
    const auto nodeOf = [&](const End& e) { return e.AtStart ? 0 : net.Vessels[e.Vessel].Cells; };
    // The end's pressure as (9.9) compares it: p [+ rho u^2 / 2] - eps (R + K |Q|) Q, and its
    // derivatives in S and Q.
    // At an outlet the vessel's own end resistance is not used (as the explicit scheme's).
    const auto endPressure = [&](const End& e, double dynamic, double& dS, double& dQ)
    {
      const bool junction = bc.Kind == NodeKind::Junction;
      const Vessel& v = net.Vessels[e.Vessel];
      const int i = nodeOf(e), s = this->Offset[e.Vessel] + 2 * i;
      const double S = x[s], Q = x[s + 1], eps = e.AtStart ? -1.0 : 1.0;
      const WallLaw& wall = this->Walls[e.Vessel][i];
      const double R = !junction ? 0.0 : e.AtStart ? v.StartResistance : v.EndResistance;
      const double K = e.AtStart ? v.StartLoss : v.EndLoss;
      const double u = Q / S;
      dS = wall.Slope(S) - 2.0 * dynamic * u * u / S;
      dQ = 2.0 * dynamic * u / S - eps * (R + 2.0 * K * std::abs(Q));
      return wall.Pressure(S) + dynamic * u * u - eps * (R + K * std::abs(Q)) * Q;
    };
    if (bc.Kind == NodeKind::Junction)
    {
      const double dynamic = bc.TotalPressure ? 0.5 * rho : 0.0;
      const int r0 = rowOf(ends[0]);
      F[r0] = 0.0; // sum eps Q = 0 (9.10)
      for (const End& e : ends)
      {
        const int q = this->Offset[e.Vessel] + 2 * nodeOf(e) + 1;
        const double eps = e.AtStart ? -1.0 : 1.0;
        F[r0] += eps * x[q];
        add(r0, q, eps);
      }
      double d0S, d0Q;
      const double p0 = endPressure(ends[0], dynamic, d0S, d0Q);
      const int s0 = this->Offset[ends[0].Vessel] + 2 * nodeOf(ends[0]);
      for (std::size_t m = 1; m < ends.size(); ++m)
      {
        const int r = rowOf(ends[m]), s = this->Offset[ends[m].Vessel] + 2 * nodeOf(ends[m]);
        double dS, dQ;
        F[r] = endPressure(ends[m], dynamic, dS, dQ) - p0;
        add(r, s, dS);
        add(r, s + 1, dQ);
        add(r, s0, -d0S);
        add(r, s0 + 1, -d0Q);
      }
      continue;
    }
    const End& e = ends[0];
    const int r = rowOf(e), s = this->Offset[e.Vessel] + 2 * nodeOf(e);
    const double sigma = e.AtStart ? -1.0 : 1.0; // outflow = sigma Q
    const WallLaw& wall = this->Walls[e.Vessel][nodeOf(e)];
    const double S = x[s], Q = x[s + 1];
    switch (bc.Kind)
    {
      case NodeKind::InletFlow: // -sigma Q = Q(t)
        F[r] = sigma * Q + bc.Table(tn);
        add(r, s + 1, sigma);
        break;
      case NodeKind::InletVelocity: // -sigma Q / S = u(t): -sigma Q - u(t) S = 0
      {
        const double u = bc.Table(tn);
        F[r] = -sigma * Q - u * S;
        add(r, s, -u);
        add(r, s + 1, -sigma);
        break;
      }
      case NodeKind::InletPressure:
        F[r] = wall.Pressure(S) - bc.Table(tn);
        add(r, s, wall.Slope(S));
        break;
      case NodeKind::OutletResistance:
      case NodeKind::OutletWindkessel:
      case NodeKind::OutletCoronary:
      {
        // p - (Pv, Pc or P1) = (R1 + K |q|) q, q = sigma Q the outflow (the vessel's own end
        // loss K: endPressure's eps K |Q| Q with eps = sigma).
        double dS, dQ;
        const double p = endPressure(e, 0.0, dS, dQ);
        const double q = sigma * Q;
        F[r] = p - bc.R1 * q;
        add(r, s, dS);
        add(r, s + 1, dQ - bc.R1 * sigma);
        if (bc.Kind == NodeKind::OutletResistance)
          F[r] -= bc.VenousPressure;
        else if (bc.Kind == NodeKind::OutletWindkessel)
        {
          const int c = this->Capacitor[n];
          F[r] -= x[c];
          add(r, c, -1.0);
          // C (Pc - Pc^n) / dt = theta (q - (Pc - Pv) / R2) + (1 - theta) (old)
          F[c] = bc.C * (x[c] - this->Old[c]) / dt - th * (q - (x[c] - bc.VenousPressure) / bc.R2) -
            (1.0 - th) * this->OldCapacitor[n];
          add(c, c, bc.C / dt + th / bc.R2);
          add(c, s + 1, -th * sigma);
        }
        else // the coronary bed: P1 at Ca, P2 at Cim
        {
          const int c = this->Capacitor[n], c2 = this->Capacitor2[n];
          F[r] -= x[c];
          add(r, c, -1.0);
          // Ca (P1 - P1^n) / dt = theta (q - (P1 - P2) / Ram) + (1 - theta) (old)
          const double micro = (x[c] - x[c2]) / bc.R2;
          F[c] = bc.C * (x[c] - this->Old[c]) / dt - th * (q - micro) -
            (1.0 - th) * this->OldCapacitor[n];
          add(c, c, bc.C / dt + th / bc.R2);
          add(c, c2, -th / bc.R2);
          add(c, s + 1, -th * sigma);
          // Cim (P2 - P2^n - (Pim - Pim^n)) / dt = theta ((P1 - P2) / Ram - (P2 - Pv) / Rv) + ...
          const double pim = bc.Table(tn) - bc.Table(t);
          F[c2] = bc.C2 * (x[c2] - this->Old[c2] - pim) / dt -
            th * (micro - (x[c2] - bc.VenousPressure) / bc.R3) -
            (1.0 - th) * this->OldCapacitor2[n];
          add(c2, c2, bc.C2 / dt + th / bc.R2 + th / bc.R3);
          add(c2, c, -th / bc.R2);
        }
        break;
      }
      case NodeKind::Junction:
      case NodeKind::OutletReflection:
        break;
    }
  }
  if (record)
  {
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(this->Pattern.size());
    for (const auto& [row, col] : this->Pattern)
      triplets.emplace_back(row, col, 1.0);
    this->LU->A.resize(this->Unknowns, this->Unknowns);
    this->LU->A.setFromTriplets(triplets.begin(), triplets.end());
    this->LU->A.makeCompressed();
    this->Slot.clear();
    for (const auto& [row, col] : this->Pattern)
    {
      const double* base = this->LU->A.valuePtr();
      this->Slot.push_back(int(&this->LU->A.coeffRef(row, col) - base));
    }
    this->Pattern.shrink_to_fit();
    // Now fill the values recorded above: assemble again into the pattern.
    this->Assemble(t, dt);
  }
}

void ImplicitNetworkScheme::Advance(double t, double dt, std::vector<VesselState>& state,
  std::vector<double>& pc, std::vector<double>& pc2, double tolerance, int maxIterations)
{
  const Network& net = this->Net;
  this->X.resize(this->Unknowns);
  this->F.assign(this->Unknowns, 0.0);
  this->Delta.resize(this->Unknowns);
  double qScale = 0.0;
  for (std::size_t k = 0; k < net.Vessels.size(); ++k)
    for (std::size_t i = 0; i < state[k].S.size(); ++i)
    {
      const double S = state[k].S[i], Q = S * state[k].U[i];
      this->X[this->Offset[k] + 2 * i] = S;
      this->X[this->Offset[k] + 2 * i + 1] = Q;
      // The flow scale: the largest flow, at least 1e-3 of the characteristic flux S c.
      qScale = std::max({ qScale, std::abs(Q), 1e-3 * S * this->Walls[k][i].WaveSpeed(S) });
    }
  for (std::size_t n = 0; n < net.Nodes.size(); ++n)
  {
    if (this->Capacitor[n] >= 0)
      this->X[this->Capacitor[n]] = pc[n];
    if (this->Capacitor2[n] >= 0)
      this->X[this->Capacitor2[n]] = pc2[n];
  }
  this->Old = this->X;
  // Newton starts from the linear extrapolation of the last two states when the last step had
  // the same length and ended where this one starts (about one iteration fewer per step), else
  // from the old state; and from the old state wherever the extrapolation is not positive.
  const bool extrapolate = this->Previous.size() == this->X.size() &&
    std::abs(this->PreviousStep - dt) <= 1e-12 * dt &&
    std::abs(this->PreviousEnd - t) <= 1e-12 * dt;
  if (extrapolate)
  {
    std::vector<double>& guess = this->Guess;
    guess.resize(this->X.size());
    bool positive = true;
    for (std::size_t i = 0; i < guess.size(); ++i)
      guess[i] = 2.0 * this->Old[i] - this->Previous[i];
    for (std::size_t k = 0; k < net.Vessels.size() && positive; ++k)
      for (int i = 0; i <= net.Vessels[k].Cells; ++i)
        positive = positive && guess[std::size_t(this->Offset[k] + 2 * i)] > 0.0;
    if (positive)
      this->X.swap(guess);
  }

  // The old time's space terms, (1 - theta) x theirs, per cell; the capacitors' old inflow.
  const double th = 1.0 - this->Theta;
  this->OldFlux.assign(2 * std::size_t(this->Cells), 0.0);
  this->OldCapacitor.assign(net.Nodes.size(), 0.0);
  this->OldCapacitor2.assign(net.Nodes.size(), 0.0);
  for (std::size_t k = 0; k < net.Vessels.size(); ++k)
  {
    const Vessel& v = net.Vessels[k];
    const int o = this->Offset[k];
    const double h = v.Length / v.Cells;
    for (int j = 0; j < v.Cells; ++j)
    {
      const double* x = this->Old.data() + o + 2 * j;
      const double Sa = x[0], Qa = x[1], Sb = x[2], Qb = x[3];
      this->OldFlux[2 * (this->FirstCell[k] + j)] = th * (Qb - Qa) / h;
      this->OldFlux[2 * (this->FirstCell[k] + j) + 1] = th *
        CellMomentumOf(net, v, this->Walls[k][j], this->Walls[k][j + 1], h, Sa, Qa, Sb, Qb).Phi;
    }
  }
  for (std::size_t n = 0; n < net.Nodes.size(); ++n)
  {
    const NodeCondition& bc = net.Nodes[n];
    if (this->Capacitor[n] < 0)
      continue;
    const End& e = this->NodeEnds[n][0];
    const int i = e.AtStart ? 0 : net.Vessels[e.Vessel].Cells;
    const double q = (e.AtStart ? -1.0 : 1.0) * this->Old[this->Offset[e.Vessel] + 2 * i + 1];
    if (bc.Kind == NodeKind::OutletWindkessel)
      this->OldCapacitor[n] = q - (pc[n] - bc.VenousPressure) / bc.R2;
    else // coronary: the flows into Ca and into Cim
    {
      const double micro = (pc[n] - pc2[n]) / bc.R2;
      this->OldCapacitor[n] = q - micro;
      this->OldCapacitor2[n] = micro - (pc2[n] - bc.VenousPressure) / bc.R3;
    }
  }

  bool converged = false;
  double worst = 0.0;
  int it = 0;
  for (; it < maxIterations && !converged; ++it)
  {
    this->Assemble(t, dt);
    if (!this->LU->Factor())
    {
      std::ostringstream m;
      m << "the implicit step's Jacobian is singular at t = " << t + dt
        << " s: check the vessels' and outlets' parameters";
      throw SimulationError(m.str());
    }
    for (int r = 0; r < this->Unknowns; ++r)
      this->Delta[r] = -this->F[r];
    this->LU->Solve(this->Delta.data());
    // Halve the update while it would make an area non-positive.
    double scale = 1.0;
    for (int halvings = 0; halvings < 30; ++halvings)
    {
      bool positive = true;
      for (std::size_t k = 0; k < net.Vessels.size() && positive; ++k)
        for (int i = 0; i <= net.Vessels[k].Cells; ++i)
        {
          const int s = this->Offset[k] + 2 * i;
          if (!(this->X[s] + scale * this->Delta[s] > 0.0))
          {
            positive = false;
            break;
          }
        }
      if (positive)
        break;
      scale *= 0.5;
    }
    worst = 0.0;
    for (std::size_t k = 0; k < net.Vessels.size(); ++k)
      for (int i = 0; i <= net.Vessels[k].Cells; ++i)
      {
        const int s = this->Offset[k] + 2 * i;
        this->X[s] += scale * this->Delta[s];
        this->X[s + 1] += scale * this->Delta[s + 1];
        worst = std::max({ worst, std::abs(scale * this->Delta[s]) / this->X[s],
          std::abs(scale * this->Delta[s + 1]) / qScale });
      }
    for (std::size_t n = 0; n < net.Nodes.size(); ++n)
      for (const int c : { this->Capacitor[n], this->Capacitor2[n] })
        if (c >= 0)
        {
          this->X[c] += scale * this->Delta[c];
          worst =
            std::max(worst, std::abs(scale * this->Delta[c]) / std::max(std::abs(this->X[c]), 1.0));
        }
    if (!std::isfinite(worst))
      break;
    converged = scale == 1.0 && worst <= tolerance;
  }
  this->LastIterations = it;
  if (!converged)
  {
    std::ostringstream m;
    m << "the implicit step from t = " << t << " s did not converge in " << maxIterations
      << " Newton iterations (last update " << worst << "): shorten the time step";
    throw SimulationError(m.str());
  }
  for (std::size_t k = 0; k < net.Vessels.size(); ++k)
    for (std::size_t i = 0; i < state[k].S.size(); ++i)
    {
      const double S = this->X[this->Offset[k] + 2 * i], Q = this->X[this->Offset[k] + 2 * i + 1];
      state[k].S[i] = S;
      state[k].U[i] = Q / S;
    }
  for (std::size_t n = 0; n < net.Nodes.size(); ++n)
  {
    if (this->Capacitor[n] >= 0)
      pc[n] = this->X[this->Capacitor[n]];
    if (this->Capacitor2[n] >= 0)
      pc2[n] = this->X[this->Capacitor2[n]];
  }
  this->Previous.swap(this->Old);
  this->PreviousStep = dt;
  this->PreviousEnd = t + dt;
}
}

// Tube laws and friction of the 1D vessel model (Sect. 9.2 of the paper): plain C++, SI units.
#ifndef pamtk_WallLaw_h
#define pamtk_WallLaw_h

#include "PhysicalConstants.h"

#include <cmath>
#include <limits>

namespace pamtk::hemo
{
enum class WallLawType
{
  /// The paper's (9.11, 9.12): p - p* = rho c_k^2 f(S~), f = exp(S~ - 1) - 1 for S~ > 1 and
  /// ln S~ for S~ <= 1, S~ = S / S0; c_k is the pulse wave velocity of the unstressed vessel.
  ExpLn,
  /// Boileau / openBF / Nektar: p = p_ext + beta (sqrt(S / S0) - 1).
  Beta,
  /// Olufsen (1999), svOneDSolver's OLUFSEN and LINEAR materials: p = p_ref + E (1 - sqrt(S0 /
  /// S)), E = (4/3) E h / r0 [Pa] held in BetaPa; S0 is the area at p_ref (held in P0).
  Olufsen
};

/// The pressure-area relation of one vessel.
struct WallLaw
{
  WallLawType Type = WallLawType::ExpLn;
  double S0 = 1.0;                  // reference area [m^2] (for Beta: at zero transmural pressure)
  double P0 = 0.0;                  // p* (ExpLn) or p_ext (Beta) [Pa]
  double C0 = 5.0;                  // c_k [m/s] (ExpLn)
  double BetaPa = 0.0;              // beta (Beta) or (4/3) E h / r0 (Olufsen) [Pa]
  double Rho = pamtk::BloodDensity; // [kg/m^3]

  double Pressure(double S) const
  {
    const double s = S / this->S0;
    if (this->Type == WallLawType::Beta)
      return this->P0 + this->BetaPa * (std::sqrt(s) - 1.0);
    if (this->Type == WallLawType::Olufsen)
      return this->P0 + this->BetaPa * (1.0 - std::sqrt(1.0 / s));
    const double rc2 = this->Rho * this->C0 * this->C0;
    return this->P0 + rc2 * (s > 1.0 ? std::expm1(s - 1.0) : std::log(s));
  }
  /// dp/dS
  double Slope(double S) const
  {
    const double s = S / this->S0;
    if (this->Type == WallLawType::Beta)
      return this->BetaPa / (2.0 * this->S0 * std::sqrt(s));
    if (this->Type == WallLawType::Olufsen) // E sqrt(S0) / (2 S^(3/2))
      return 0.5 * this->BetaPa * std::sqrt(1.0 / s) / S;
    const double rc2 = this->Rho * this->C0 * this->C0;
    return rc2 / this->S0 * (s > 1.0 ? std::exp(s - 1.0) : 1.0 / s);
  }
  /// Wave speed c(S) = sqrt(S / rho dp/dS).
  double WaveSpeed(double S) const { return std::sqrt(S * this->Slope(S) / this->Rho); }
  /// Pressure and wave speed together (one square root or logarithm fewer).
  void PressureAndWaveSpeed(double S, double& p, double& c) const
  {
    const double s = S / this->S0;
    if (this->Type == WallLawType::Beta)
    {
      const double r = std::sqrt(s);
      p = this->P0 + this->BetaPa * (r - 1.0);
      c = std::sqrt(this->BetaPa * r / (2.0 * this->Rho)); // c^2 = beta sqrt(S~) / (2 rho)
      return;
    }
    if (this->Type == WallLawType::Olufsen)
    {
      const double r = std::sqrt(1.0 / s);
      p = this->P0 + this->BetaPa * (1.0 - r);
      c = std::sqrt(this->BetaPa * r / (2.0 * this->Rho)); // c^2 = E sqrt(S0 / S) / (2 rho)
      return;
    }
    const double c2 = this->C0 * this->C0;
    if (s > 1.0)
    {
      const double e = std::exp(s - 1.0);
      p = this->P0 + this->Rho * c2 * (e - 1.0);
      c = std::sqrt(c2 * s * e); // c^2 = c_k^2 S~ e^{S~ - 1}
    }
    else
    {
      p = this->P0 + this->Rho * c2 * std::log(s);
      c = this->C0; // c^2 = c_k^2 S~ (1 / S~)
    }
  }
  /// The area at pressure p (the inverse of Pressure). Olufsen: infinite (no area) for
  /// p - p_ref >= E.
  double Area(double p) const
  {
    if (this->Type == WallLawType::Beta)
    {
      const double r = 1.0 + (p - this->P0) / this->BetaPa;
      return this->S0 * r * r;
    }
    if (this->Type == WallLawType::Olufsen)
    {
      const double r = 1.0 - (p - this->P0) / this->BetaPa;
      return r > 0.0 ? this->S0 / (r * r) : std::numeric_limits<double>::infinity();
    }
    const double x = (p - this->P0) / (this->Rho * this->C0 * this->C0);
    return this->S0 * (x > 0.0 ? 1.0 + std::log1p(x) : std::exp(x));
  }
};

enum class FrictionType
{
  /// The paper's (9.8): f = -(4 pi nu u / (S S~)) (S~ + 1/S~); Poiseuille's -8 pi nu u / S at S~
  /// = 1.
  Paper,
  /// A velocity profile of order gamma: f = -2 (gamma + 2) pi nu u / S (gamma = 2: Poiseuille).
  Profile
};

struct Friction
{
  FrictionType Type = FrictionType::Paper;
  double Nu = pamtk::BloodViscosity / pamtk::BloodDensity; // kinematic viscosity [m^2/s]
  double Gamma = 2.0;

  /// The momentum source f_fr(S, u) of (9.7) [m/s^2].
  double operator()(double S, double u, double S0) const
  {
    if (this->Type == FrictionType::Profile)
      return -2.0 * (this->Gamma + 2.0) * M_PI * this->Nu * u / S;
    const double s = S / S0;
    return -(4.0 * M_PI * this->Nu * u / (S * s)) * (s + 1.0 / s);
  }
};
}

#endif

// Tissue electrical properties for the bioimpedance solver (issue 5, first piece): Gabriel,
// Lau & Gabriel's (1996) four-pole Cole-Cole model read from the shipped table
// (Filters/Bioimpedance/Data/gabriel1996_colecole.tsv), and the complex conductivity
// sigma* = sigma + j omega eps0 eps_r of eqs 9.1-9.5. Plain C++, SI units.
#ifndef pamtk_TissueProperties_h
#define pamtk_TissueProperties_h

#include <array>
#include <complex>
#include <istream>
#include <map>
#include <string>

#include "PhysicalConstants.h"

namespace pamtk::bioimpedance
{
using pamtk::VacuumPermittivity; ///< eps0 [F/m] (PhysicalConstants.h)

/// One tissue's Cole-Cole parameters: eps*(w) = EpsInfinity + sum_n Delta_n / (1 + (j w
/// tau_n)^(1 - alpha_n)) + SigmaIonic / (j w eps0); tau in seconds.
struct ColeCole
{
  double EpsInfinity = 1.0;
  std::array<double, 4> Delta{};
  std::array<double, 4> Tau{}; ///< [s]
  std::array<double, 4> Alpha{};
  double SigmaIonic = 0.0; ///< [S/m]
};

/// The tissues of a table in the shipped format (tab-separated, `#` comments, a header line
/// starting with `tissue`; tau columns in ps, ns, us, ms): name -> parameters. Throws
/// std::invalid_argument naming the file and line for a missing file or a malformed row.
std::map<std::string, ColeCole> ReadColeColeTable(const std::string& path);

/// The same from a stream; `path` names it in the errors.
std::map<std::string, ColeCole> ParseColeColeTable(std::istream& in, const std::string& path);

/// The shipped table, compiled into the library (no file to find at run time).
std::map<std::string, ColeCole> ShippedColeColeTable();
extern const char* const ShippedColeColeText;

/// The complex relative permittivity eps*(w) at frequency f [Hz] > 0.
std::complex<double> RelativePermittivity(const ColeCole& tissue, double frequency);

/// The complex conductivity sigma* = j w eps0 eps*(w) = sigma + j w eps0 eps_r [S/m] at f [Hz].
std::complex<double> ComplexConductivity(const ColeCole& tissue, double frequency);
}

#endif

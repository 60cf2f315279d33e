#include "TissueProperties.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace pamtk::bioimpedance
{
std::map<std::string, ColeCole> ReadColeColeTable(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw std::invalid_argument("cannot read the tissue table " + path);
  return ParseColeColeTable(in, path);
}

std::map<std::string, ColeCole> ShippedColeColeTable()
{
  std::istringstream in(ShippedColeColeText);
  return ParseColeColeTable(in, "gabriel1996_colecole.tsv (built in)");
}

std::map<std::string, ColeCole> ParseColeColeTable(std::istream& in, const std::string& path)
{
  std::map<std::string, ColeCole> tissues;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number)
  {
    if (line.empty() || line[0] == '#' || line.rfind("tissue\t", 0) == 0)
      continue;
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, '\t');)
      fields.push_back(field);
    // name, ef, then (del, tau, alf) x 2, sig, (del, tau, alf) x 2.
    if (fields.size() != 15)
      throw std::invalid_argument(path + ":" + std::to_string(number) +
        ": expected 15 columns, got " + std::to_string(fields.size()));
    std::array<double, 14> v;
    for (int i = 0; i < 14; ++i)
    {
      std::size_t used = 0;
      try
      {
        v[i] = std::stod(fields[i + 1], &used);
      }
      catch (const std::exception&)
      {
        used = 0;
      }
      const bool rest = fields[i + 1].find_first_not_of(" \r", used) == std::string::npos;
      if (used == 0 || !rest || !std::isfinite(v[i]))
        throw std::invalid_argument(path + ":" + std::to_string(number) + ": column " +
          std::to_string(i + 2) + " (\"" + fields[i + 1] + "\") is not a number");
    }
    ColeCole t;
    t.EpsInfinity = v[0];
    const double unit[4] = { 1e-12, 1e-9, 1e-6, 1e-3 }; // ps, ns, us, ms
    const int first[4] = { 1, 4, 8, 11 };               // del of poles 1..4 (sig at 7)
    for (int n = 0; n < 4; ++n)
    {
      t.Delta[n] = v[first[n]];
      t.Tau[n] = v[first[n] + 1] * unit[n];
      t.Alpha[n] = v[first[n] + 2];
    }
    t.SigmaIonic = v[7];
    tissues[fields[0]] = t;
  }
  if (tissues.empty())
    throw std::invalid_argument("the tissue table " + path + " has no rows");
  return tissues;
}

std::complex<double> RelativePermittivity(const ColeCole& tissue, double frequency)
{
  if (!(frequency > 0.0) || !std::isfinite(frequency))
    throw std::invalid_argument("the frequency must be positive and finite");
  const double omega = 2.0 * M_PI * frequency;
  const std::complex<double> j(0.0, 1.0);
  std::complex<double> eps = tissue.EpsInfinity;
  for (int n = 0; n < 4; ++n)
    if (tissue.Delta[n] != 0.0)
      eps += tissue.Delta[n] / (1.0 + std::pow(j * omega * tissue.Tau[n], 1.0 - tissue.Alpha[n]));
  return eps + tissue.SigmaIonic / (j * omega * VacuumPermittivity);
}

std::complex<double> ComplexConductivity(const ColeCole& tissue, double frequency)
{
  const double omega = 2.0 * M_PI * frequency;
  return std::complex<double>(0.0, omega * VacuumPermittivity) *
    RelativePermittivity(tissue, frequency);
}
}

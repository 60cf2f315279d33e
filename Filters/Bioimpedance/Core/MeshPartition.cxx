#include "MeshPartition.h"

#include <metis.h>

#include <stdexcept>
#include <string>

namespace pamtk::bioimpedance
{
std::vector<int> PartitionPoints(int points, const std::vector<std::array<int, 4>>& tets, int parts)
{
  std::vector<int> part(std::size_t(points), 0);
  if (parts <= 1)
    return part;
  if (points < parts || tets.empty())
    throw std::invalid_argument("a mesh of " + std::to_string(points) +
      " points cannot be split among " + std::to_string(parts) + " ranks: run fewer ranks");
  static_assert(sizeof(idx_t) == sizeof(int));
  idx_t ne = idx_t(tets.size()), nn = points, nparts = parts, objval = 0;
  std::vector<idx_t> eptr(tets.size() + 1), eind(4 * tets.size()), epart(tets.size());
  for (std::size_t t = 0; t < tets.size(); ++t)
  {
    eptr[t] = idx_t(4 * t);
    for (int a = 0; a < 4; ++a)
      eind[4 * t + std::size_t(a)] = tets[t][std::size_t(a)];
  }
  eptr.back() = idx_t(4 * tets.size());
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1; // the same parts on every run
  const int status = METIS_PartMeshNodal(&ne, &nn, eptr.data(), eind.data(), nullptr, nullptr,
    &nparts, nullptr, options, &objval, epart.data(), part.data());
  if (status != METIS_OK)
    throw std::runtime_error(
      "METIS could not partition the mesh (status " + std::to_string(status) + ")");
  std::vector<int> count(std::size_t(parts), 0);
  for (int p : part)
    ++count[std::size_t(p)];
  for (int p = 0; p < parts; ++p)
    if (count[std::size_t(p)] == 0)
      throw std::invalid_argument("METIS left rank " + std::to_string(p) + " of " +
        std::to_string(parts) +
        " without points (the mesh is too small to split): run fewer ranks");
  return part;
}
}

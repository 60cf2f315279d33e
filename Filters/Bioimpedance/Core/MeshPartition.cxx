#include "MeshPartition.h"

#include <metis.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace pamtk::bioimpedance
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

/// A point id's point, for CGAL's sort adapter (a readable property map).
struct PointOfId
{
  using key_type = int;
  using value_type = Kernel::Point_3;
  using reference = value_type;
  using category = boost::readable_property_map_tag;
  const std::vector<std::array<double, 3>>* Points;
  friend value_type get(const PointOfId& map, int id)
  {
    const auto& p = (*map.Points)[std::size_t(id)];
    return { p[0], p[1], p[2] };
  }
};

/// Parts first .. first + count - 1 for the points [begin, end): halved across the longest
/// extent of their bounding box at the point that gives each half its share of the parts
/// (ties broken by point id, so the parts are the same on every run).
void Bisect(const std::vector<std::array<double, 3>>& points, int* begin, int* end, int first,
  int count, std::vector<int>& part)
{
  if (count == 1)
  {
    for (int* i = begin; i < end; ++i)
      part[std::size_t(*i)] = first;
    return;
  }
  std::array<double, 3> low{ 1e300, 1e300, 1e300 }, high{ -1e300, -1e300, -1e300 };
  for (int* i = begin; i < end; ++i)
    for (int d = 0; d < 3; ++d)
    {
      low[std::size_t(d)] = std::min(low[std::size_t(d)], points[std::size_t(*i)][std::size_t(d)]);
      high[std::size_t(d)] =
        std::max(high[std::size_t(d)], points[std::size_t(*i)][std::size_t(d)]);
    }
  std::size_t axis = 0;
  for (std::size_t d = 1; d < 3; ++d)
    if (high[d] - low[d] > high[axis] - low[axis])
      axis = d;
  const int left = count / 2;
  int* middle = begin + (end - begin) * left / count;
  std::nth_element(begin, middle, end,
    [&](int p, int q)
    {
      const double a = points[std::size_t(p)][axis], b = points[std::size_t(q)][axis];
      return a < b || (a == b && p < q);
    });
  Bisect(points, begin, middle, first, left, part);
  Bisect(points, middle, end, first + left, count - left, part);
}

std::vector<int> Metis(int points, const std::vector<std::array<int, 4>>& tets, int parts)
{
  std::vector<int> part(std::size_t(points), 0);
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
  return part;
}
}

std::vector<int> PartitionPoints(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 4>>& tets, int parts, PartitionMethod method)
{
  const int n = int(points.size());
  if (parts <= 1)
    return std::vector<int>(std::size_t(n), 0);
  if (n < parts || tets.empty())
    throw std::invalid_argument("a mesh of " + std::to_string(n) +
      " points cannot be split among " + std::to_string(parts) + " ranks: run fewer ranks");
  std::vector<int> part(std::size_t(n), 0);
  if (method == PartitionMethod::Metis)
    part = Metis(n, tets, parts);
  else
  {
    std::vector<int> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    Bisect(points, order.data(), order.data() + n, 0, parts, part);
  }
  std::vector<int> count(std::size_t(parts), 0);
  for (int p : part)
    ++count[std::size_t(p)];
  for (int p = 0; p < parts; ++p)
    if (count[std::size_t(p)] == 0)
      throw std::invalid_argument("the partition left rank " + std::to_string(p) + " of " +
        std::to_string(parts) +
        " without points (the mesh is too small to split): run fewer ranks");
  return part;
}

void SortAlongHilbertCurve(const std::vector<std::array<double, 3>>& points, int* begin, int* end)
{
  CGAL::hilbert_sort(
    begin, end, CGAL::Spatial_sort_traits_adapter_3<Kernel, PointOfId>(PointOfId{ &points }));
}
}

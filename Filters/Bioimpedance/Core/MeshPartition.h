// The points of a tet mesh split into parts of equal size with few tets across parts: the rows
// each rank of a distributed solve owns. Two methods: recursive coordinate bisection (each part
// halved across its longest extent, at the median point) and METIS 5.1's k-way partition of the
// mesh's nodal graph. On the paper-density body (621,488 points, 3,590,163 tets) the bisection
// takes 0.015 s and leaves 19,277 tets across 2 parts, METIS 2.0 s and 11,791 tets
// (Benchmarks/README.md): the bisection is the default. Plain C++.
#ifndef pamtk_MeshPartition_h
#define pamtk_MeshPartition_h

#include <array>
#include <vector>

namespace pamtk::bioimpedance
{
enum class PartitionMethod
{
  CoordinateBisection,
  Metis,
};

/// The part (0 .. parts - 1) of each point. parts <= 1: all in part 0. Throws
/// std::invalid_argument when a part would be empty (a mesh of fewer points than parts) and
/// std::runtime_error when METIS fails.
std::vector<int> PartitionPoints(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::array<int, 4>>& tets, int parts,
  PartitionMethod method = PartitionMethod::CoordinateBisection);

/// The point ids [begin, end) reordered along a Hilbert curve through their coordinates (CGAL's
/// hilbert_sort, median policy), so that points near each other in space are near each other
/// in the order: a rank's rows in this order keep a row's columns, and so the entries of x a
/// product with K reads, close in memory (a mesher's numbering scatters them: on the paper body
/// the median tet spans 164,000 of the 621,648 point ids). Deterministic: every rank gets the
/// same order from the same points.
void SortAlongHilbertCurve(const std::vector<std::array<double, 3>>& points, int* begin, int* end);
}

#endif

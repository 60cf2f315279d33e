// The points of a tet mesh split into parts of about equal size with few tets across parts (METIS
// 5.1's k-way partition of the mesh's nodal graph): the rows each rank of a distributed solve
// owns. Plain C++.
#ifndef pamtk_MeshPartition_h
#define pamtk_MeshPartition_h

#include <array>
#include <vector>

namespace pamtk::bioimpedance
{
/// The part (0 .. parts - 1) of each of `points` points. parts <= 1: all in part 0. Throws
/// std::invalid_argument when a part would be empty (a mesh of fewer points than parts) and
/// std::runtime_error when METIS fails.
std::vector<int> PartitionPoints(
  int points, const std::vector<std::array<int, 4>>& tets, int parts);
}

#endif

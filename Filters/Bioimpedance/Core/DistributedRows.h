// The rows of a linear system shared by the ranks of a ProcessGroup: rank r owns the contiguous
// global rows [Offset(r), Offset(r + 1)); a rank's vectors hold its own rows first, then its
// ghosts (the other ranks' rows its rows' columns reach, by increasing global row), which
// Exchange fills from their owners. On one rank there are no ghosts and nothing is exchanged.
// Plain C++ on MPI.
#ifndef pamtk_DistributedRows_h
#define pamtk_DistributedRows_h

#include "ProcessGroup.h"

#include <complex>
#include <memory>
#include <vector>

namespace pamtk::bioimpedance
{
class DistributedRows
{
public:
  /// offsets: Size() + 1 increasing global rows (offsets[0] = 0); ghosts: the global rows this
  /// rank's vectors also hold, sorted, none its own. Collective on the group (each rank tells
  /// the owners of its ghosts which rows it needs).
  DistributedRows(
    std::shared_ptr<const ProcessGroup> group, std::vector<int> offsets, std::vector<int> ghosts);

  const ProcessGroup& Group() const { return *this->Ranks; }
  int Begin() const { return this->Offsets[std::size_t(this->Ranks->Rank())]; }
  int Owned() const { return this->Offsets[std::size_t(this->Ranks->Rank()) + 1] - this->Begin(); }
  int Ghosts() const { return int(this->Ghost.size()); }
  int GlobalSize() const { return this->Offsets.back(); }
  /// The global row of a local index (own rows, then ghosts).
  int Global(int local) const
  {
    return local < this->Owned() ? this->Begin() + local
                                 : this->Ghost[std::size_t(local - this->Owned())];
  }

  /// x[Owned() .. Owned() + Ghosts()) from the ranks that own those rows (x holds both).
  void Exchange(double* x) const;
  void Exchange(std::complex<double>* x) const;
  /// Every rank's own rows, in global order, on every rank.
  std::vector<double> Gather(const double* owned) const;
  std::vector<std::complex<double>> Gather(const std::complex<double>* owned) const;

private:
  template <typename T>
  void ExchangeValues(T* x) const;
  template <typename T>
  std::vector<T> GatherValues(const T* owned) const;

  std::shared_ptr<const ProcessGroup> Ranks;
  std::vector<int> Offsets;
  std::vector<int> Ghost;
  /// Per neighbour rank: the ghosts it owns (a contiguous run of Ghost) and the own rows (local)
  /// it needs from this rank.
  struct Neighbour
  {
    int Rank = 0;
    int GhostStart = 0, GhostCount = 0;
    std::vector<int> Send;
  };
  std::vector<Neighbour> Neighbours;
  mutable std::vector<char> SendBuffer;
};
}

#endif

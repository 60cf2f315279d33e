#include "DistributedRows.h"

#include "LargeArrays.h"

#include <algorithm>
#include <stdexcept>
#include <type_traits>

namespace pamtk::bioimpedance
{
DistributedRows::DistributedRows(
  std::shared_ptr<const ProcessGroup> group, std::vector<int> offsets, std::vector<int> ghosts)
  : Ranks(std::move(group))
  , Offsets(std::move(offsets))
  , Ghost(std::move(ghosts))
{
  const int size = this->Ranks->Size(), rank = this->Ranks->Rank();
  if (int(this->Offsets.size()) != size + 1 || this->Offsets.front() != 0 ||
    !std::is_sorted(this->Offsets.begin(), this->Offsets.end()))
    throw std::invalid_argument("DistributedRows: give one increasing offset per rank and the end");
  if (double(this->GlobalSize()) * sizeof(std::complex<double>) > 2147483647.0)
    throw std::invalid_argument("DistributedRows: more than 134 million rows (MPI counts of bytes "
                                "are ints); split the gathered vectors");
  if (size == 1)
  {
    if (!this->Ghost.empty())
      throw std::invalid_argument("DistributedRows: one rank has no ghosts");
    return;
  }
  // The ghosts are sorted, so each owner's are one run.
  std::vector<int> need(static_cast<std::size_t>(size), 0);
  for (std::size_t g = 0; g < this->Ghost.size(); ++g)
  {
    const int row = this->Ghost[g];
    const int owner = int(std::upper_bound(this->Offsets.begin(), this->Offsets.end(), row) -
                        this->Offsets.begin()) -
      1;
    if (owner < 0 || owner >= size || owner == rank || (g > 0 && this->Ghost[g - 1] >= row))
      throw std::invalid_argument("DistributedRows: ghosts must be other ranks' rows, sorted");
    if (need[std::size_t(owner)]++ == 0)
      this->Neighbours.push_back({ owner, int(g), 0, {} });
    ++this->Neighbours.back().GhostCount;
  }
  // Each owner learns which of its rows every other rank needs.
  std::vector<int> give(static_cast<std::size_t>(size), 0);
  MPI_Alltoall(need.data(), 1, MPI_INT, give.data(), 1, MPI_INT, this->Ranks->Communicator());
  std::vector<int> sendOffsets(static_cast<std::size_t>(size), 0), receiveOffsets(sendOffsets);
  for (int r = 1; r < size; ++r)
  {
    sendOffsets[std::size_t(r)] = sendOffsets[std::size_t(r - 1)] + need[std::size_t(r - 1)];
    receiveOffsets[std::size_t(r)] = receiveOffsets[std::size_t(r - 1)] + give[std::size_t(r - 1)];
  }
  std::vector<int> wanted(std::size_t(receiveOffsets.back() + give.back()));
  MPI_Alltoallv(this->Ghost.data(), need.data(), sendOffsets.data(), MPI_INT, wanted.data(),
    give.data(), receiveOffsets.data(), MPI_INT, this->Ranks->Communicator());
  for (int r = 0; r < size; ++r)
  {
    if (give[std::size_t(r)] == 0)
      continue;
    auto it = std::find_if(this->Neighbours.begin(), this->Neighbours.end(),
      [r](const Neighbour& n) { return n.Rank == r; });
    if (it == this->Neighbours.end())
    {
      this->Neighbours.push_back({ r, 0, 0, {} });
      it = this->Neighbours.end() - 1;
    }
    const int begin = this->Begin();
    for (int k = 0; k < give[std::size_t(r)]; ++k)
      it->Send.push_back(wanted[std::size_t(receiveOffsets[std::size_t(r)] + k)] - begin);
  }
}

template <typename T>
void DistributedRows::ExchangeValues(T* x) const
{
  if (this->Neighbours.empty())
    return;
  static_assert(std::is_trivially_copyable_v<T>);
  std::size_t total = 0;
  for (const Neighbour& n : this->Neighbours)
    total += n.Send.size();
  this->SendBuffer.resize(total * sizeof(T));
  std::vector<MPI_Request> requests;
  requests.reserve(2 * this->Neighbours.size());
  T* ghosts = x + this->Owned();
  const MPI_Comm comm = this->Ranks->Communicator();
  for (const Neighbour& n : this->Neighbours)
    if (n.GhostCount > 0)
    {
      requests.emplace_back();
      MPI_Irecv(ghosts + n.GhostStart, int(std::size_t(n.GhostCount) * sizeof(T)), MPI_BYTE, n.Rank,
        0, comm, &requests.back());
    }
  T* packed = reinterpret_cast<T*>(this->SendBuffer.data());
  for (const Neighbour& n : this->Neighbours)
    if (!n.Send.empty())
    {
      T* start = packed;
      for (int local : n.Send)
        *packed++ = x[local];
      requests.emplace_back();
      MPI_Isend(start, int(n.Send.size() * sizeof(T)), MPI_BYTE, n.Rank, 0, comm, &requests.back());
    }
  MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

template <typename T>
std::vector<T> DistributedRows::GatherValues(const T* owned) const
{
  std::vector<T> all = LargeVector<T>(std::size_t(this->GlobalSize()));
  if (this->Ranks->Alone())
  {
    std::copy(owned, owned + this->Owned(), all.begin());
    return all;
  }
  const int size = this->Ranks->Size();
  std::vector<int> counts(static_cast<std::size_t>(size)), displacements(counts);
  for (int r = 0; r < size; ++r)
  {
    counts[std::size_t(r)] = int(
      std::size_t(this->Offsets[std::size_t(r) + 1] - this->Offsets[std::size_t(r)]) * sizeof(T));
    displacements[std::size_t(r)] = int(std::size_t(this->Offsets[std::size_t(r)]) * sizeof(T));
  }
  MPI_Allgatherv(owned, counts[std::size_t(this->Ranks->Rank())], MPI_BYTE, all.data(),
    counts.data(), displacements.data(), MPI_BYTE, this->Ranks->Communicator());
  return all;
}

void DistributedRows::Exchange(double* x) const
{
  this->ExchangeValues(x);
}

void DistributedRows::Exchange(std::complex<double>* x) const
{
  this->ExchangeValues(x);
}

std::vector<double> DistributedRows::Gather(const double* owned) const
{
  return this->GatherValues(owned);
}

std::vector<std::complex<double>> DistributedRows::Gather(const std::complex<double>* owned) const
{
  return this->GatherValues(owned);
}
}

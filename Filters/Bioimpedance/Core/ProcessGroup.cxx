#include "ProcessGroup.h"

#include "AlgebraicMultigrid.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace pamtk::bioimpedance
{
ProcessGroup::ProcessGroup(MPI_Comm comm, bool owned)
  : Comm(comm)
  , Owned(owned)
{
  MPI_Comm_rank(comm, &this->MyRank);
  MPI_Comm_size(comm, &this->Ranks);
}

ProcessGroup::~ProcessGroup()
{
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (this->Owned && !finalized)
    MPI_Comm_free(&this->Comm);
}

std::shared_ptr<const ProcessGroup> ProcessGroup::Self()
{
  EnsureMpi();
  static const std::shared_ptr<const ProcessGroup> self(new ProcessGroup(MPI_COMM_SELF, false));
  return self;
}

std::shared_ptr<const ProcessGroup> ProcessGroup::World()
{
  EnsureMpi();
  static const std::shared_ptr<const ProcessGroup> world(new ProcessGroup(MPI_COMM_WORLD, false));
  return world;
}

std::shared_ptr<const ProcessGroup> ProcessGroup::Split(int colour)
{
  EnsureMpi();
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm comm = MPI_COMM_NULL;
  MPI_Comm_split(MPI_COMM_WORLD, colour, rank, &comm);
  return std::shared_ptr<const ProcessGroup>(new ProcessGroup(comm, true));
}

void ProcessGroup::GatherBlocks(void* data, std::size_t n, std::size_t bytes) const
{
  // Counts and displacements in items of `bytes` bytes (a contiguous type): a block may exceed
  // 2 GB, the array not 2^31 items (pamtk's point and tet ids are ints).
  if (n > std::size_t(std::numeric_limits<int>::max()))
    throw std::length_error("GatherBlocks: more than 2^31 items");
  MPI_Datatype item = MPI_DATATYPE_NULL;
  MPI_Type_contiguous(int(bytes), MPI_BYTE, &item);
  MPI_Type_commit(&item);
  std::vector<int> counts(std::size_t(this->Ranks)), displacements(counts);
  for (int r = 0; r < this->Ranks; ++r)
  {
    displacements[std::size_t(r)] = int(this->BlockBegin(n, r));
    counts[std::size_t(r)] = int(this->BlockBegin(n, r + 1) - this->BlockBegin(n, r));
  }
  MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, data, counts.data(), displacements.data(),
    item, this->Comm);
  MPI_Type_free(&item);
}

void ProcessGroup::Sum(double* values, int count) const
{
  if (this->Ranks == 1 || count <= 0)
    return;
  this->Scratch.resize(std::size_t(count) * std::size_t(this->Ranks));
  MPI_Allgather(values, count, MPI_DOUBLE, this->Scratch.data(), count, MPI_DOUBLE, this->Comm);
  for (int i = 0; i < count; ++i)
  {
    double s = 0.0;
    for (int r = 0; r < this->Ranks; ++r)
      s += this->Scratch[std::size_t(r) * std::size_t(count) + std::size_t(i)];
    values[i] = s;
  }
}

double ProcessGroup::Sum(double value) const
{
  this->Sum(&value, 1);
  return value;
}

std::complex<double> ProcessGroup::Sum(std::complex<double> value) const
{
  double parts[2] = { value.real(), value.imag() };
  this->Sum(parts, 2);
  return { parts[0], parts[1] };
}

void ProcessGroup::Broadcast(void* data, long long bytes, int root) const
{
  if (this->Ranks == 1)
    return;
  constexpr long long chunk = 1LL << 30;
  auto* at = static_cast<char*>(data);
  for (long long start = 0; start < bytes; start += chunk)
    MPI_Bcast(at + start, int(std::min(chunk, bytes - start)), MPI_BYTE, root, this->Comm);
}

std::pair<int, Failure> ProcessGroup::LowestFailure(const Failure& mine) const
{
  const int failed = this->Min(mine.Kind != 0 ? this->MyRank : this->Ranks);
  if (failed == this->Ranks)
    return { failed, {} };
  Failure shared = mine;
  this->Broadcast(&shared.Kind, sizeof shared.Kind, failed);
  std::vector<char> text(shared.Message.begin(), shared.Message.end());
  this->Broadcast(text, failed);
  shared.Message.assign(text.begin(), text.end());
  return { failed, shared };
}

void ProcessGroup::ThrowLowestFailure(const Failure& mine, bool namingRank) const
{
  const auto [failed, failure] = this->LowestFailure(mine);
  if (failed == this->Ranks)
    return;
  const std::string message = namingRank ? "On rank " + std::to_string(failed) + " of " +
      std::to_string(this->Ranks) + ": " + failure.Message
                                         : failure.Message;
  if (failure.Kind == 1)
    throw std::invalid_argument(message);
  throw std::runtime_error(message);
}
}

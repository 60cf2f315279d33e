// The MPI ranks that solve one bioimpedance system together: a communicator and the reductions
// the distributed solve needs. Every reduction gathers each rank's partial value and adds them in
// rank order, so every rank gets the same bits (MPI_Allreduce may add in a different order on
// different ranks, and ranks whose Krylov scalars differ in the last bit could stop at different
// iterations: a hang). Plain C++ on MPI.
#ifndef pamtk_ProcessGroup_h
#define pamtk_ProcessGroup_h

#include <mpi.h>

#include <algorithm>
#include <complex>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace pamtk::bioimpedance
{
/// An error a rank met, to be shared with the others before they enter a collective call.
struct Failure
{
  int Kind = 0; ///< 0: none, 1: std::invalid_argument, 2: another error
  std::string Message;

  /// Runs f, keeping what it throws.
  template <typename F>
  static Failure Of(F&& f)
  {
    try
    {
      f();
    }
    catch (const std::invalid_argument& e)
    {
      return { 1, e.what() };
    }
    catch (const std::exception& e)
    {
      return { 2, e.what() };
    }
    return {};
  }
};

class ProcessGroup
{
public:
  /// This process alone: no communication at all.
  static std::shared_ptr<const ProcessGroup> Self();
  /// Every rank of MPI_COMM_WORLD (MPI initialised when the program has not done it).
  static std::shared_ptr<const ProcessGroup> World();
  /// MPI_COMM_WORLD split by colour (collective on the world): the ranks of one colour, ordered
  /// by their world rank.
  static std::shared_ptr<const ProcessGroup> Split(int colour);
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  MPI_Comm Communicator() const { return this->Comm; }
  int Rank() const { return this->MyRank; }
  int Size() const { return this->Ranks; }
  bool Alone() const { return this->Ranks == 1; }

  /// The sum over the ranks, the same on every rank.
  double Sum(double value) const;
  std::complex<double> Sum(std::complex<double> value) const;
  /// values[i] summed over the ranks, in place.
  void Sum(double* values, int count) const;
  /// The smallest and largest value over the ranks (exact, so the same on every rank).
  int Min(int value) const { return this->Extreme(value, MPI_INT, MPI_MIN); }
  int Max(int value) const { return this->Extreme(value, MPI_INT, MPI_MAX); }
  double Min(double value) const { return this->Extreme(value, MPI_DOUBLE, MPI_MIN); }
  double Max(double value) const { return this->Extreme(value, MPI_DOUBLE, MPI_MAX); }
  /// `bytes` bytes at `data` from `root` to every rank (in chunks: MPI counts are ints).
  void Broadcast(void* data, long long bytes, int root) const;
  /// A vector of plain values (its size too) from `root` to every rank.
  template <typename T>
  void Broadcast(std::vector<T>& values, int root) const
  {
    static_assert(std::is_trivially_copyable_v<T>);
    long long n = static_cast<long long>(values.size());
    this->Broadcast(&n, sizeof n, root);
    values.resize(std::size_t(n));
    this->Broadcast(values.data(), n * static_cast<long long>(sizeof(T)), root);
  }
  /// The split of n items into consecutive blocks, one per rank in rank order: rank r's items
  /// are [BlockBegin(n, r), BlockBegin(n, r + 1)).
  std::size_t BlockBegin(std::size_t n, int rank) const
  {
    return n / std::size_t(this->Ranks) * std::size_t(rank) +
      std::min(n % std::size_t(this->Ranks), std::size_t(rank));
  }
  /// Every rank's block of `values` (BlockBegin's split of values.size(), which every rank gives
  /// alike) to every rank, in place: the work of a whole-mesh array shared by the ranks.
  template <typename T>
  void GatherBlocks(std::vector<T>& values) const
  {
    static_assert(std::is_trivially_copyable_v<T>);
    if (this->Ranks > 1)
      this->GatherBlocks(values.data(), values.size(), sizeof(T));
  }

  /// The lowest rank whose `mine` is set and its failure, on every rank (Size() and none when no
  /// rank failed).
  std::pair<int, Failure> LowestFailure(const Failure& mine) const;
  /// Throws the lowest failing rank's error on every rank, of its type, prefixed "On rank r of
  /// N: " when namingRank; returns when no rank failed.
  void ThrowLowestFailure(const Failure& mine, bool namingRank) const;

private:
  void GatherBlocks(void* data, std::size_t n, std::size_t bytes) const;
  template <typename T>
  T Extreme(T value, MPI_Datatype type, MPI_Op op) const
  {
    if (this->Ranks > 1)
      MPI_Allreduce(MPI_IN_PLACE, &value, 1, type, op, this->Comm);
    return value;
  }
  ProcessGroup(MPI_Comm comm, bool owned);
  MPI_Comm Comm;
  bool Owned; ///< freed at destruction (a split)
  int MyRank = 0;
  int Ranks = 1;
  mutable std::vector<double> Scratch;
};
}

#endif

// The MPI ranks that solve one bioimpedance system together: a communicator and the reductions
// the distributed solve needs. Every reduction gathers each rank's partial value and adds them in
// rank order, so every rank gets the same bits (MPI_Allreduce may add in a different order on
// different ranks, and ranks whose Krylov scalars differ in the last bit could stop at different
// iterations: a hang). Plain C++ on MPI.
#ifndef pamtk_ProcessGroup_h
#define pamtk_ProcessGroup_h

#include <mpi.h>

#include <complex>
#include <memory>
#include <vector>

namespace pamtk::bioimpedance
{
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
  int Min(int value) const;
  int Max(int value) const;
  double Min(double value) const;
  double Max(double value) const;
  /// `bytes` bytes at `data` from `root` to every rank (in chunks: MPI counts are ints).
  void Broadcast(void* data, long long bytes, int root) const;

private:
  ProcessGroup(MPI_Comm comm, bool owned);
  MPI_Comm Comm;
  bool Owned; ///< freed at destruction (a split)
  int MyRank = 0;
  int Ranks = 1;
  mutable std::vector<double> Scratch;
};
}

#endif

// An algebraic multigrid V-cycle (hypre's BoomerAMG) as a fixed, symmetric preconditioner for
// a real symmetric positive definite matrix in CSR form, for the bioimpedance solver's Krylov
// iterations: on one process (MPI_COMM_SELF) or on the rows of a DistributedRows (a ParCSR
// matrix across its group's communicator). MPI is initialised here when the program has not
// done it (and finalised at exit), so plain programs, Python and pvbatch all work.
#ifndef pamtk_AlgebraicMultigrid_h
#define pamtk_AlgebraicMultigrid_h

#include <memory>
#include <vector>

namespace pamtk::bioimpedance
{
class DistributedRows;

/// A square sparse matrix in compressed sparse row form (column indices sorted per row).
template <typename T>
struct CsrMatrix
{
  int Size = 0;
  std::vector<int> RowStart; ///< Size + 1 offsets into Column and Value
  std::vector<int> Column;
  std::vector<T> Value;
};

/// Initialises MPI (and hypre) once per process unless the program already did; MPI is then
/// finalised at exit.
void EnsureMpi();

class AlgebraicMultigrid
{
public:
  /// Builds the hierarchy (BoomerAMG: HMIS coarsening, extended+i interpolation truncated to
  /// 4 entries, symmetric Gauss-Seidel smoothing, so the V-cycle is a symmetric operator). From
  /// aggressiveRows rows on, the first level coarsens aggressively (multipass interpolation)
  /// with strength threshold 0.25, below it the threshold is 0.5 (hypre's advice for 3D) and
  /// no level is aggressive. Throws std::runtime_error when hypre fails.
  /// (SolverOptions::AggressiveCoarseningRows holds the default.)
  /// `matrix` holds this rank's rows of `rows` (Size() = rows.Owned()), its columns local
  /// indices (own rows, then ghosts); aggressiveRows compares with the global size.
  AlgebraicMultigrid(
    const CsrMatrix<double>& matrix, const DistributedRows& rows, int aggressiveRows);
  ~AlgebraicMultigrid();
  AlgebraicMultigrid(const AlgebraicMultigrid&) = delete;
  AlgebraicMultigrid& operator=(const AlgebraicMultigrid&) = delete;

  /// z = M^-1 r: one V-cycle from a zero initial guess, on this rank's rows (collective).
  void Apply(const double* r, double* z) const;

  int Size() const { return this->N; }
  double SetupSeconds() const { return this->Setup; }

private:
  struct Hypre;
  std::unique_ptr<Hypre> H;
  int N = 0;
  double Setup = 0.0;
};
}

#endif

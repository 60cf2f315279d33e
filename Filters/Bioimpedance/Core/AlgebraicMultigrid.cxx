#include "AlgebraicMultigrid.h"

#include "DistributedRows.h"

#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <string>

namespace pamtk::bioimpedance
{
namespace
{
void Check(HYPRE_Int code, const char* what)
{
  if (code != 0)
  {
    HYPRE_ClearAllErrors();
    throw std::runtime_error(std::string("hypre failed in ") + what + " (error " +
      std::to_string(static_cast<long long>(code)) + ")");
  }
}

/// MPI (hypre's communication layer) once per process: initialised here unless the program
/// (pvbatch, an MPI application) already did; then finalised at exit.
void EnsureMpiAndHypre()
{
  static const bool ready = []
  {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized)
    {
      int provided = 0;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
      std::atexit(
        []
        {
          int finalized = 0;
          MPI_Finalized(&finalized);
          if (!finalized)
            MPI_Finalize();
        });
    }
    HYPRE_Init();
    return true;
  }();
  (void)ready;
}
}

void EnsureMpi()
{
  EnsureMpiAndHypre();
}

struct AlgebraicMultigrid::Hypre
{
  HYPRE_IJMatrix Matrix = nullptr;
  HYPRE_IJVector B = nullptr;
  HYPRE_IJVector X = nullptr;
  HYPRE_Solver Solver = nullptr;
  HYPRE_ParCSRMatrix ParMatrix = nullptr;
  HYPRE_ParVector ParB = nullptr;
  HYPRE_ParVector ParX = nullptr;
  std::vector<HYPRE_BigInt> Index;
  mutable std::vector<HYPRE_Real> Zero;

  ~Hypre()
  {
    if (this->Solver)
      HYPRE_BoomerAMGDestroy(this->Solver);
    if (this->X)
      HYPRE_IJVectorDestroy(this->X);
    if (this->B)
      HYPRE_IJVectorDestroy(this->B);
    if (this->Matrix)
      HYPRE_IJMatrixDestroy(this->Matrix);
  }
};

AlgebraicMultigrid::AlgebraicMultigrid(
  const CsrMatrix<double>& m, const DistributedRows& rows, int aggressiveRows)
  : H(std::make_unique<Hypre>())
  , N(m.Size)
{
  if (m.Size != rows.Owned() || rows.GlobalSize() <= 0 ||
    m.RowStart.size() != std::size_t(m.Size) + 1)
    throw std::invalid_argument("the multigrid needs a non-empty matrix of its rows in CSR form");
  const auto start = std::chrono::steady_clock::now();
  EnsureMpiAndHypre();
  const MPI_Comm comm = rows.Group().Communicator();
  const HYPRE_BigInt first = rows.Begin(), last = first + m.Size - 1;
  auto& h = *this->H;
  Check(HYPRE_IJMatrixCreate(comm, first, last, first, last, &h.Matrix), "IJMatrixCreate");
  Check(HYPRE_IJMatrixSetObjectType(h.Matrix, HYPRE_PARCSR), "IJMatrixSetObjectType");
  std::vector<HYPRE_Int> sizes(std::size_t(m.Size));
  for (int i = 0; i < m.Size; ++i)
    sizes[std::size_t(i)] = m.RowStart[std::size_t(i) + 1] - m.RowStart[std::size_t(i)];
  Check(HYPRE_IJMatrixSetRowSizes(h.Matrix, sizes.data()), "IJMatrixSetRowSizes");
  Check(HYPRE_IJMatrixInitialize(h.Matrix), "IJMatrixInitialize");
  h.Index.resize(std::size_t(m.Size));
  std::iota(h.Index.begin(), h.Index.end(), first);
  std::vector<HYPRE_BigInt> columns(m.Column.size());
  for (std::size_t e = 0; e < columns.size(); ++e)
    columns[e] = rows.Global(m.Column[e]);
  Check(HYPRE_IJMatrixSetValues(
          h.Matrix, m.Size, sizes.data(), h.Index.data(), columns.data(), m.Value.data()),
    "IJMatrixSetValues");
  Check(HYPRE_IJMatrixAssemble(h.Matrix), "IJMatrixAssemble");
  Check(
    HYPRE_IJMatrixGetObject(h.Matrix, reinterpret_cast<void**>(&h.ParMatrix)), "IJMatrixGetObject");
  for (auto* v : { &h.B, &h.X })
  {
    Check(HYPRE_IJVectorCreate(comm, first, last, v), "IJVectorCreate");
    Check(HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR), "IJVectorSetObjectType");
    Check(HYPRE_IJVectorInitialize(*v), "IJVectorInitialize");
    Check(HYPRE_IJVectorAssemble(*v), "IJVectorAssemble");
  }
  Check(HYPRE_IJVectorGetObject(h.B, reinterpret_cast<void**>(&h.ParB)), "IJVectorGetObject");
  Check(HYPRE_IJVectorGetObject(h.X, reinterpret_cast<void**>(&h.ParX)), "IJVectorGetObject");
  h.Zero.assign(std::size_t(m.Size), 0.0);

  Check(HYPRE_BoomerAMGCreate(&h.Solver), "BoomerAMGCreate");
  HYPRE_BoomerAMGSetPrintLevel(h.Solver, 0);
  HYPRE_BoomerAMGSetCoarsenType(h.Solver, 10); // HMIS
  HYPRE_BoomerAMGSetInterpType(h.Solver, 6);   // extended+i
  HYPRE_BoomerAMGSetPMaxElmts(h.Solver, 4);
  // Aggressive coarsening on the first level of a large matrix (multipass interpolation there):
  // on the reference body at 620k points the operator complexity falls from 2.48 to 1.16 and a
  // V-cycle costs about half, for 37 GMRES-PRESB iterations instead of 29: one frequency
  // 29 s -> 22 s, the multigrid's setup 6.2 s -> 3.3 s; at 266k points 11.8 s -> 9.4 s, at
  // 158k 5.8 s -> 5.6 s (Benchmarks/README.md). On a few thousand points it triples the
  // iterations (the sphere tests), hence the threshold. With it the strength threshold 0.25
  // beats 0.5 (37 against 46 iterations on the body).
  const bool aggressive = rows.GlobalSize() >= aggressiveRows;
  HYPRE_BoomerAMGSetAggNumLevels(h.Solver, aggressive ? 1 : 0);
  HYPRE_BoomerAMGSetStrongThreshold(h.Solver, aggressive ? 0.25 : 0.5);
  HYPRE_BoomerAMGSetRelaxType(h.Solver, 6); // symmetric hybrid Gauss-Seidel
  HYPRE_BoomerAMGSetNumSweeps(h.Solver, 1);
  HYPRE_BoomerAMGSetMaxIter(h.Solver, 1);
  HYPRE_BoomerAMGSetTol(h.Solver, 0.0);
  Check(HYPRE_BoomerAMGSetup(h.Solver, h.ParMatrix, h.ParB, h.ParX), "BoomerAMGSetup");
  this->Setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

AlgebraicMultigrid::~AlgebraicMultigrid() = default;

void AlgebraicMultigrid::Apply(const double* r, double* z) const
{
  auto& h = *this->H;
  HYPRE_IJVectorSetValues(h.B, this->N, h.Index.data(), r);
  HYPRE_IJVectorSetValues(h.X, this->N, h.Index.data(), h.Zero.data());
  // The V-cycle's own convergence test is off (tolerance 0): hypre reports "not converged"
  // after its one iteration, which is what a preconditioner asks for.
  HYPRE_BoomerAMGSolve(h.Solver, h.ParMatrix, h.ParB, h.ParX);
  HYPRE_ClearAllErrors();
  HYPRE_IJVectorGetValues(h.X, this->N, h.Index.data(), z);
}
}

#include "BioimpedanceFEM.h"

#include "DistributedRows.h"
#include "LargeArrays.h"
#include "MeshPartition.h"
#include "ProcessGroup.h"

#include <Eigen/Dense>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

namespace pamtk::bioimpedance
{
namespace
{
using Vec = Eigen::Vector3d;
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

Vec At(const std::vector<std::array<double, 3>>& points, int p)
{
  const auto& x = points[std::size_t(p)];
  return Vec(x[0], x[1], x[2]);
}

/// The gradients of the 4 barycentric (P1) functions of a tet and its volume (0 or less when
/// it is degenerate or inverted).
double Gradients(const std::vector<std::array<double, 3>>& points, const std::array<int, 4>& t,
  Eigen::Matrix<double, 4, 3>& grad)
{
  Eigen::Matrix3d J;
  for (int k = 0; k < 3; ++k)
    J.col(k) = At(points, t[std::size_t(k) + 1]) - At(points, t[0]);
  const double det = J.determinant();
  if (!(det > 0.0))
    return det;
  const Eigen::Matrix3d inverseT = J.inverse().transpose(); // columns: grads of lambda 1..3
  for (int k = 0; k < 3; ++k)
    grad.row(k + 1) = inverseT.col(k).transpose();
  grad.row(0) = -(grad.row(1) + grad.row(2) + grad.row(3));
  return det / 6.0;
}

}

namespace
{
double FaceArea(const std::vector<std::array<double, 3>>& points, const std::array<int, 3>& f)
{
  return 0.5 *
    (At(points, f[1]) - At(points, f[0])).cross(At(points, f[2]) - At(points, f[0])).norm();
}

/// Parallel loops over [0, n) in fixed chunks; the reductions add the chunks in a fixed
/// order, so results do not depend on the thread count or timing.
template <typename F>
void ForEach(std::size_t n, F&& f)
{
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096),
    [&](const tbb::blocked_range<std::size_t>& r)
    {
      for (std::size_t i = r.begin(); i < r.end(); ++i)
        f(i);
    });
}

template <typename T, typename F>
T Sum(std::size_t n, F&& term)
{
  return tbb::parallel_deterministic_reduce(
    tbb::blocked_range<std::size_t>(0, n, 4096), T(0),
    [&](const tbb::blocked_range<std::size_t>& r, T s)
    {
      for (std::size_t i = r.begin(); i < r.end(); ++i)
        s += term(i);
      return s;
    },
    [](T a, T b) { return a + b; });
}

/// The vector kernels below read complex vectors as arrays of 2n doubles (std::complex's
/// array-oriented access, [complex.numbers] 4) and keep four partial sums: four independent
/// additions per step instead of one chain bound by the adder's latency (the sums are in a fixed
/// order, so the same bits on any thread count).

/// sum over the doubles [begin, end) of x[i] y[i].
double DotOfDoubles(const double* x, const double* y, std::size_t begin, std::size_t end)
{
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  std::size_t i = begin;
  for (; i + 4 <= end; i += 4)
  {
    s0 += x[i] * y[i];
    s1 += x[i + 1] * y[i + 1];
    s2 += x[i + 2] * y[i + 2];
    s3 += x[i + 3] * y[i + 3];
  }
  for (; i < end; ++i)
    s0 += x[i] * y[i];
  return (s0 + s1) + (s2 + s3);
}

const double* Doubles(const std::vector<Complex>& v)
{
  return reinterpret_cast<const double*>(v.data());
}

double* Doubles(std::vector<Complex>& v)
{
  return reinterpret_cast<double*>(v.data());
}

/// sum over the entries [begin, end) of Re(conj(a) b) = Re a Re b + Im a Im b.
double RealDotRange(
  const std::vector<Complex>& a, const std::vector<Complex>& b, std::size_t begin, std::size_t end)
{
  return DotOfDoubles(Doubles(a), Doubles(b), 2 * begin, 2 * end);
}

/// Chunks of [0, n) in a fixed split, summed in a fixed order (the split does not depend on the
/// threads).
template <typename T, typename F>
T SumOfChunks(std::size_t n, F&& chunk)
{
  return tbb::parallel_deterministic_reduce(
    tbb::blocked_range<std::size_t>(0, n, 4096), T(0),
    [&](const tbb::blocked_range<std::size_t>& r, T s) { return s + chunk(r.begin(), r.end()); },
    [](T a, T b) { return a + b; });
}

/// Parallel loop over chunks [begin, end) of [0, n).
template <typename F>
void ForEachChunk(std::size_t n, F&& f)
{
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096),
    [&](const tbb::blocked_range<std::size_t>& r) { f(r.begin(), r.end()); });
}

/// Complex symmetric products without conjugation (COCG's bilinear form), over every rank's rows.
Complex Dot(const ProcessGroup& group, const std::vector<Complex>& a, const std::vector<Complex>& b)
{
  return group.Sum(SumOfChunks<Complex>(a.size(),
    [&](std::size_t begin, std::size_t end)
    {
      // Re: Re a Re b - Im a Im b; Im: Re a Im b + Im a Re b; two partial sums of each.
      double re0 = 0.0, re1 = 0.0, im0 = 0.0, im1 = 0.0;
      for (std::size_t i = begin; i < end; ++i)
      {
        const double ar = a[i].real(), ai = a[i].imag(), br = b[i].real(), bi = b[i].imag();
        re0 += ar * br;
        re1 -= ai * bi;
        im0 += ar * bi;
        im1 += ai * br;
      }
      return Complex(re0 + re1, im0 + im1);
    }));
}

/// The real inner product of the block form: sum Re(conj(a) b) over both halves.
double RealDot(
  const ProcessGroup& group, const std::vector<Complex>& a, const std::vector<Complex>& b)
{
  return group.Sum(SumOfChunks<double>(
    a.size(), [&](std::size_t begin, std::size_t end) { return RealDotRange(a, b, begin, end); }));
}

double Norm(const ProcessGroup& group, const std::vector<Complex>& a)
{
  return std::sqrt(RealDot(group, a, a));
}

/// Products with K on this rank's rows: a vector holds the rank's own rows, and the ghosts its
/// rows' columns reach are fetched into a copy first (none on one rank: no copy).
class Product
{
public:
  Product(
    const CsrMatrix<double>& pattern, const DistributedRows& rows, const std::vector<Complex>& k)
    : Pattern(pattern)
    , Rows(rows)
    , K(k)
  {
  }

  const ProcessGroup& Group() const { return this->Rows.Group(); }

  /// y = K x.
  void operator()(const std::vector<Complex>& x, std::vector<Complex>& y) const
  {
    // In real arithmetic, (a + jb)(c + jd) = (ac - bd) + j(ad + bc) in four partial sums:
    // std::complex's product checks every entry for NaN (C99 Annex G), and one sum per part is
    // bound by the adder's latency (in perf's profile of rank 0 in the paper body's sweep on two
    // ranks: 11.1% of the samples with std::complex, 8.6% this way).
    const Complex* in = this->Extend(x.data(), this->Extended);
    const double* k = reinterpret_cast<const double*>(this->K.data());
    const double* v = reinterpret_cast<const double*>(in);
    ForEach(std::size_t(this->Pattern.Size),
      [&](std::size_t i)
      {
        double re0 = 0.0, re1 = 0.0, im0 = 0.0, im1 = 0.0;
        for (int e = this->Pattern.RowStart[i]; e < this->Pattern.RowStart[i + 1]; ++e)
        {
          const double a = k[2 * std::size_t(e)], b = k[2 * std::size_t(e) + 1];
          const std::size_t c = 2 * std::size_t(this->Pattern.Column[std::size_t(e)]);
          re0 += a * v[c];
          re1 -= b * v[c + 1];
          im0 += a * v[c + 1];
          im1 += b * v[c];
        }
        y[i] = Complex(re0 + re1, im0 + im1);
      });
  }

  /// | |K| |x| | over every rank's rows (entrywise moduli): the scale of the rounding in K x.
  double AbsoluteProductNorm(const std::vector<Complex>& x) const
  {
    const Complex* in = this->Extend(x.data(), this->Extended);
    return std::sqrt(this->Group().Sum(Sum<double>(std::size_t(this->Pattern.Size),
      [&](std::size_t i)
      {
        double s = 0.0;
        for (int e = this->Pattern.RowStart[i]; e < this->Pattern.RowStart[i + 1]; ++e)
          s +=
            std::abs(this->K[std::size_t(e)]) * std::abs(in[this->Pattern.Column[std::size_t(e)]]);
        return s * s;
      })));
  }

  /// y = (Im K) x for a real x.
  void Imaginary(const double* x, double* y) const
  {
    const double* in = this->Extend(x, this->ExtendedReal);
    const double* k = reinterpret_cast<const double*>(this->K.data());
    ForEach(std::size_t(this->Pattern.Size),
      [&](std::size_t i)
      {
        // Two partial sums (the even and odd entries), for operator()'s reason.
        double s0 = 0.0, s1 = 0.0;
        int e = this->Pattern.RowStart[i];
        const int end = this->Pattern.RowStart[i + 1];
        for (; e + 1 < end; e += 2)
        {
          s0 += k[2 * std::size_t(e) + 1] * in[this->Pattern.Column[std::size_t(e)]];
          s1 += k[2 * std::size_t(e) + 3] * in[this->Pattern.Column[std::size_t(e) + 1]];
        }
        if (e < end)
          s0 += k[2 * std::size_t(e) + 1] * in[this->Pattern.Column[std::size_t(e)]];
        y[i] = s0 + s1;
      });
  }

private:
  template <typename T>
  const T* Extend(const T* x, std::vector<T>& extended) const
  {
    if (this->Rows.Ghosts() == 0)
      return x;
    const auto size = std::size_t(this->Rows.Owned() + this->Rows.Ghosts());
    if (extended.size() != size) // once: every entry is written below
      AssignLarge(extended, size);
    std::copy(x, x + this->Rows.Owned(), extended.begin());
    this->Rows.Exchange(extended.data());
    return extended.data();
  }

  const CsrMatrix<double>& Pattern;
  const DistributedRows& Rows;
  const std::vector<Complex>& K;
  mutable std::vector<Complex> Extended;
  mutable std::vector<double> ExtendedReal;
};

/// z = M^-1 r with the real multigrid on the real and imaginary parts.
void Precondition(const AlgebraicMultigrid& amg, const std::vector<Complex>& r,
  std::vector<Complex>& z, std::vector<double>& re, std::vector<double>& im,
  std::vector<double>& out)
{
  ForEach(r.size(),
    [&](std::size_t i)
    {
      re[i] = r[i].real();
      im[i] = r[i].imag();
    });
  amg.Apply(re.data(), out.data());
  amg.Apply(im.data(), re.data());
  ForEach(r.size(), [&](std::size_t i) { z[i] = Complex(out[i], re[i]); });
}

/// The PRESB preconditioner of K = W + jT on a complex vector r = p + jq (the real block
/// vector [p; q]): with H = W + T (the multigrid's matrix), t = H^-1 (p + q),
/// s = H^-1 (p + T t), z = s + j (t - s). Two V-cycles and a product with T = Im K.
void PresbPrecondition(const AlgebraicMultigrid& amg, const Product& K,
  const std::vector<Complex>& r, std::vector<Complex>& z, std::vector<double>& a,
  std::vector<double>& t, std::vector<double>& s)
{
  ForEach(r.size(), [&](std::size_t i) { a[i] = r[i].real() + r[i].imag(); });
  amg.Apply(a.data(), t.data());
  K.Imaginary(t.data(), a.data());
  ForEach(r.size(), [&](std::size_t i) { a[i] += r[i].real(); });
  amg.Apply(a.data(), s.data());
  ForEach(r.size(), [&](std::size_t i) { z[i] = Complex(s[i], t[i] - s[i]); });
}

/// x += sum_i c_i basis_i over the first c.size() basis vectors, a chunk of x at a time (it stays
/// in cache while each basis vector streams by; every entry takes the terms in the order i = 0,
/// 1, ...).
void AddCombination(
  std::vector<Complex>& x, const std::vector<std::vector<Complex>>& basis, const Eigen::VectorXd& c)
{
  ForEachChunk(x.size(),
    [&](std::size_t begin, std::size_t end)
    {
      double* out = Doubles(x);
      for (Eigen::Index i = 0; i < c.size(); ++i)
      {
        const double* v = Doubles(basis[std::size_t(i)]);
        const double ci = c[i];
        for (std::size_t q = 2 * begin; q < 2 * end; ++q)
          out[q] += ci * v[q];
      }
    });
}

struct KrylovResult
{
  int Iterations = 0;
  double Residual = 0.0; ///< GMRES: |f - K u| / |f| recomputed; COCG: its recursive residual
  bool Converged = false;
};

/// COCG (van der Vorst & Melissen 1990) with the symmetric multigrid preconditioner on the
/// real and imaginary parts; stops on its recursive residual. u holds the initial guess.
KrylovResult Cocg(const Product& K, const AlgebraicMultigrid& amg, const std::vector<Complex>& f,
  std::vector<Complex>& u, double tolerance, int maxIterations)
{
  const ProcessGroup& group = K.Group();
  const std::size_t size = f.size();
  std::vector<Complex> r = LargeVector<Complex>(size), z = LargeVector<Complex>(size),
                       p = LargeVector<Complex>(size), q = LargeVector<Complex>(size);
  std::vector<double> re = LargeVector<double>(size), im = LargeVector<double>(size),
                      out = LargeVector<double>(size);
  K(u, q);
  ForEach(size, [&](std::size_t i) { r[i] = f[i] - q[i]; });
  const double fNorm = Norm(group, f);
  KrylovResult result;
  result.Residual = Norm(group, r) / fNorm;
  result.Converged = result.Residual <= tolerance;
  if (result.Converged)
    return result;
  Precondition(amg, r, z, re, im, out);
  p = z;
  Complex rho = Dot(group, r, z);
  while (result.Iterations < maxIterations)
  {
    ++result.Iterations;
    K(p, q);
    const Complex pq = Dot(group, p, q);
    if (std::abs(pq) == 0.0 || !std::isfinite(std::abs(pq)))
      throw std::runtime_error("COCG broke down (p^T K p = 0) at iteration " +
        std::to_string(result.Iterations) + "; the conductivities may be far out of range");
    const Complex alpha = rho / pq;
    ForEach(size,
      [&](std::size_t i)
      {
        u[i] += alpha * p[i];
        r[i] -= alpha * q[i];
      });
    result.Residual = Norm(group, r) / fNorm;
    if ((result.Converged = result.Residual <= tolerance))
      break;
    Precondition(amg, r, z, re, im, out);
    const Complex rhoNext = Dot(group, r, z);
    const Complex beta = rhoNext / rho;
    rho = rhoNext;
    ForEach(size, [&](std::size_t i) { p[i] = z[i] + beta * p[i]; });
  }
  return result;
}

/// GMRES's residual estimate reaches Tolerance; the residual recomputed from u then carries
/// rounding (on the reference body it stalls at about 4e-10 |f|, the entries of K spanning
/// the tissues' conductivities): it is accepted within this factor of the tolerance, or at the
/// rounding floor of f - K u (below), and otherwise GMRES restarts from it.
constexpr double AttainableFactor = 100.0;

/// The relative residual below which f - K u cannot be computed: eps (| |K| |u| | + |f|) / |f|,
/// the normwise backward error at unit roundoff (where LAPACK's iterative refinement, xGERFS,
/// stops too). On the reference body at 1 kHz | |K| |u| | / |f| = 1.1e8, so the floor is 2.4e-8,
/// above AttainableFactor x 1e-10: GMRES's restarts there left the recomputed residual at 0.9 -
/// 1.4e-8 each, and whether one came under 1e-8 decided between 35 and 78 iterations.
double RoundingFloor(const Product& K, const std::vector<Complex>& u, double fNorm)
{
  return std::numeric_limits<double>::epsilon() * (K.AbsoluteProductNorm(u) + fNorm) / fNorm;
}

/// Both sums over the doubles [begin, end): v . a and v . b, in one read of v.
void TwoDots(const double* v, const double* a, const double* b, std::size_t begin, std::size_t end,
  double& va, double& vb)
{
  double a0 = 0.0, a1 = 0.0, b0 = 0.0, b1 = 0.0;
  std::size_t i = begin;
  for (; i + 2 <= end; i += 2)
  {
    a0 += v[i] * a[i];
    a1 += v[i + 1] * a[i + 1];
    b0 += v[i] * b[i];
    b1 += v[i + 1] * b[i + 1];
  }
  for (; i < end; ++i)
  {
    a0 += v[i] * a[i];
    b0 += v[i] * b[i];
  }
  va += a0 + a1;
  vb += b0 + b1;
}

/// The one read of the basis in step j of the Gram-Schmidt with delayed reorthogonalization
/// below: [V_0 .. V_j] . w (j + 1 values), [V_0 .. V_{j-1}] . V_j (j), V_j . V_j and w . w,
/// summed over the ranks (one reduction).
Eigen::VectorXd BasisProducts(const ProcessGroup& group, const std::vector<std::vector<Complex>>& V,
  int j, const std::vector<Complex>& w)
{
  const int count = 2 * j + 3;
  Eigen::VectorXd x = tbb::parallel_deterministic_reduce(
    tbb::blocked_range<std::size_t>(0, w.size(), 4096),
    Eigen::VectorXd(Eigen::VectorXd::Zero(count)),
    [&](const tbb::blocked_range<std::size_t>& r, Eigen::VectorXd x)
    {
      const std::size_t begin = 2 * r.begin(), end = 2 * r.end();
      const double* last = Doubles(V[std::size_t(j)]);
      const double* in = Doubles(w);
      for (int k = 0; k < j; ++k)
        TwoDots(Doubles(V[std::size_t(k)]), in, last, begin, end, x[k], x[j + 1 + k]);
      TwoDots(last, in, last, begin, end, x[j], x[2 * j + 1]);
      x[2 * j + 2] += DotOfDoubles(in, in, begin, end);
      return x;
    },
    [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) -> Eigen::VectorXd { return a + b; });
  group.Sum(x.data(), count);
  return x;
}

/// The one update of the basis in step j: V_j <- (V_j - sum_{k<j} s_k V_k) / rho (its
/// reorthogonalization), and when `next` is given next <- scale (w - sum_{k<j} d_k V_k -
/// d_j V_j) with the V_j before its update; a chunk at a time, so each V_k is read once.
void UpdateBasis(std::vector<std::vector<Complex>>& V, int j, const Eigen::VectorXd& s, double rho,
  const std::vector<Complex>& w, const Eigen::VectorXd& d, double scale, std::vector<Complex>* next)
{
  if (j == 0 && !next) // V_0 is final
    return;
  ForEachChunk(w.size(),
    [&](std::size_t first, std::size_t last)
    {
      const std::size_t begin = 2 * first, end = 2 * last;
      double* vj = Doubles(V[std::size_t(j)]);
      double* out = next ? Doubles(*next) : nullptr;
      const double* in = Doubles(w);
      if (out)
        for (std::size_t q = begin; q < end; ++q)
          out[q] = in[q] - d[j] * vj[q];
      for (int k = 0; k < j; ++k)
      {
        const double* v = Doubles(V[std::size_t(k)]);
        const double sk = s[k], dk = out ? d[k] : 0.0;
        for (std::size_t q = begin; q < end; ++q)
        {
          vj[q] -= sk * v[q];
          if (out)
            out[q] -= dk * v[q];
        }
      }
      if (j > 0)
        for (std::size_t q = begin; q < end; ++q)
          vj[q] /= rho;
      if (out)
        for (std::size_t q = begin; q < end; ++q)
          out[q] *= scale;
    });
}

/// Restarted GMRES, right preconditioned, on the real block form of K u = f, stored as complex
/// vectors. u holds the initial guess. PRESB is a fixed linear operator (its V-cycles start from
/// zero), so only the Arnoldi basis V is kept and each restart adds M^-1 (V y) to u: one
/// preconditioning more per restart, where the flexible form keeps every M^-1 v as well (on the
/// paper body on two ranks 185 MB per rank, whose first touch costs about 1.4 s per GB on the
/// reference machine: Benchmarks/README.md).
///
/// The Arnoldi basis is orthogonalized by classical Gram-Schmidt with delayed
/// reorthogonalization (DCGS2: Bielich, Langou, Thomas, Swirydowicz, Yamazaki & Boman, Parallel
/// Computing 2022): each new vector is orthogonalized once and normalized by the Pythagorean
/// norm, and the next step reorthogonalizes it in the same read of the basis that projects the
/// next vector, correcting the Hessenberg column it entered. Each step reads the basis twice
/// and reduces once; classical Gram-Schmidt with reorthogonalization (CGS2), which this
/// replaced, read it four times and reduced five times (its second pass ran at every step on
/// the paper body: the first left 0.34 of w).
KrylovResult PresbGmres(const Product& K, const AlgebraicMultigrid& amg,
  const std::vector<Complex>& f, std::vector<Complex>& u, double tolerance, int maxIterations,
  int restart)
{
  const ProcessGroup& group = K.Group();
  const std::size_t n = f.size();
  const double fNorm = std::sqrt(RealDot(group, f, f));
  std::vector<Complex> r = LargeVector<Complex>(n), w = LargeVector<Complex>(n);
  std::vector<double> a = LargeVector<double>(n), t = LargeVector<double>(n),
                      s = LargeVector<double>(n);
  auto trueResidual = [&]()
  {
    K(u, w);
    ForEach(n, [&](std::size_t i) { r[i] = f[i] - w[i]; });
    return std::sqrt(RealDot(group, r, r));
  };
  KrylovResult result;
  double beta = trueResidual();
  result.Residual = beta / fNorm;
  result.Converged = result.Residual <= tolerance;
  double estimate = result.Residual;
  const int m = std::max(1, restart);
  std::vector<std::vector<Complex>> V;
  std::vector<Complex> z = LargeVector<Complex>(n);
  // Hessenberg: A V_k = sum_i H(i, k) V_i (A = K M^-1), unrotated (the delayed corrections need
  // it so); R its columns rotated by the Givens rotations (cs, sn), once each column is final.
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m + 1, m), R = H;
  std::vector<double> cs(static_cast<std::size_t>(m)), sn(static_cast<std::size_t>(m));
  auto breakdown = [&]
  {
    return std::runtime_error("GMRES broke down at iteration " + std::to_string(result.Iterations) +
      "; the conductivities may be far out of range");
  };
  // Column k's rotated form by the rotations of the columns before it (with `low`, H(k + 1, k),
  // in place of the stored one), and its own rotation.
  auto rotate = [&](int k, double low, Eigen::VectorXd& column, double& c, double& sine)
  {
    column = H.col(k).head(k + 2);
    column[k + 1] = low;
    for (int i = 0; i < k; ++i)
    {
      const double x = cs[std::size_t(i)] * column[i] + sn[std::size_t(i)] * column[i + 1];
      column[i + 1] = -sn[std::size_t(i)] * column[i] + cs[std::size_t(i)] * column[i + 1];
      column[i] = x;
    }
    const double d = std::hypot(column[k], column[k + 1]);
    if (!(d > 0.0) || !std::isfinite(d))
      throw breakdown();
    c = column[k] / d;
    sine = column[k + 1] / d;
    column[k] = d;
    column[k + 1] = 0.0;
  };
  auto finish = [&](int k, double low, Eigen::VectorXd& g) // column k final: its rotation on g
  {
    Eigen::VectorXd column;
    rotate(k, low, column, cs[std::size_t(k)], sn[std::size_t(k)]);
    R.col(k).head(k + 2) = column;
    g[k + 1] = -sn[std::size_t(k)] * g[k];
    g[k] = cs[std::size_t(k)] * g[k];
  };
  while (!result.Converged && result.Iterations < maxIterations)
  {
    V.clear();
    V.push_back(LargeVector<Complex>(n));
    ForEach(n, [&](std::size_t i) { V[0][i] = r[i] / beta; });
    Eigen::VectorXd g = Eigen::VectorXd::Zero(m + 1);
    g[0] = beta;
    int j = 0;
    for (;; ++j)
    {
      // V_j is final for j = 0, and otherwise orthogonalized once and normalized by an
      // estimate: this step reorthogonalizes it.
      PresbPrecondition(amg, K, V[std::size_t(j)], z, a, t, s);
      K(z, w); // A V_j, before V_j's reorthogonalization
      ++result.Iterations;
      const Eigen::VectorXd x = BasisProducts(group, V, j, w);
      const Eigen::VectorXd p = x.head(j + 1), sj = x.segment(j + 1, j);
      const double nu = x[2 * j + 1], omega = x[2 * j + 2];
      double rho = 1.0;
      Eigen::VectorXd tj = Eigen::VectorXd::Zero(j + 1), q = p;
      if (j > 0)
      {
        const double rho2 = nu - sj.squaredNorm();
        if (!(rho2 > 0.25 * nu) || !std::isfinite(rho2))
          throw std::runtime_error("GMRES lost the orthogonality of its basis at iteration " +
            std::to_string(result.Iterations) + "; the conductivities may be far out of range");
        rho = std::sqrt(rho2);
        // V_j = (V_j - sum s_k V_k) / rho: column j - 1 in terms of it, then final.
        H.col(j - 1).head(j) += H(j, j - 1) * sj;
        H(j, j - 1) *= rho;
        finish(j - 1, H(j, j - 1), g);
        // A V_j(final) = (w - sum_{k<j} s_k A V_k) / rho = (w - sum_i tj_i V_i) / rho.
        tj = H.topLeftCorner(j + 1, j) * sj;
        q[j] = (p[j] - sj.dot(p.head(j))) / rho; // V_j(final) . w
      }
      const Eigen::VectorXd h = (q - tj) / rho;
      H.col(j).head(j + 1) = h;
      // |A V_j - sum h_i V_i|^2 by Pythagoras; the next step's rho corrects the estimate.
      const double low2 = (omega - q.squaredNorm()) / (rho * rho);
      // w_next = (w - sum_i c_i V_i(final)) / rho, c = tj + rho h, in terms of the V_j held.
      const Eigen::VectorXd c = tj + rho * h;
      Eigen::VectorXd d(j + 1);
      for (int k = 0; k < j; ++k)
        d[k] = c[k] - c[j] * sj[k] / rho;
      d[j] = c[j] / rho;
      std::vector<Complex> next;
      double low = 0.0;
      const bool explicitNorm = !(low2 > 1e-12 * omega / (rho * rho));
      if (explicitNorm) // a cancellation beyond the Pythagorean norm's accuracy
      {
        next = LargeVector<Complex>(n);
        UpdateBasis(V, j, sj, rho, w, d, 1.0 / rho, &next);
        low = std::sqrt(RealDot(group, next, next));
        if (low > 0.0)
          ForEach(n, [&](std::size_t i) { next[i] /= low; });
      }
      else
        low = std::sqrt(low2);
      // The residual estimate with column j as it stands (its delayed correction is of the
      // order of the basis's loss of orthogonality).
      {
        Eigen::VectorXd column;
        double c0 = 0.0, s0 = 0.0;
        rotate(j, low, column, c0, s0);
        estimate = std::abs(s0 * g[j]) / fNorm;
      }
      const bool last =
        estimate <= tolerance || j + 1 == m || result.Iterations >= maxIterations || low == 0.0;
      if (!explicitNorm)
      {
        if (!last)
          next = LargeVector<Complex>(n);
        UpdateBasis(V, j, sj, rho, w, d, 1.0 / (rho * low), last ? nullptr : &next);
      }
      H(j + 1, j) = low;
      if (last)
      {
        finish(j, low, g);
        ++j;
        break;
      }
      V.push_back(std::move(next));
    }
    // u += M^-1 (V y) with R y = g (upper triangular j x j); r is free until the residual.
    const Eigen::VectorXd y = R.topLeftCorner(j, j).triangularView<Eigen::Upper>().solve(g.head(j));
    ForEach(n, [&](std::size_t i) { r[i] = 0.0; });
    AddCombination(r, V, y);
    PresbPrecondition(amg, K, r, z, a, t, s);
    ForEach(n, [&](std::size_t i) { u[i] += z[i]; });
    H.setZero();
    R.setZero();
    beta = trueResidual();
    result.Residual = beta / fNorm;
    result.Converged = estimate <= tolerance &&
      (result.Residual <= AttainableFactor * tolerance ||
        result.Residual <= RoundingFloor(K, u, fNorm));
  }
  return result;
}
}

ConductorSystem::ConductorSystem(std::vector<std::array<double, 3>> points,
  std::vector<std::array<int, 4>> tets, std::vector<Electrode> electrodes, int ground,
  std::vector<double> contactImpedance, std::shared_ptr<const ProcessGroup> solvers,
  PartitionMethod partition)
  : Points(std::move(points))
  , Tets(std::move(tets))
  , Electrodes(std::move(electrodes))
  , Group(solvers ? std::move(solvers) : ProcessGroup::Self())
  , Contact(std::move(contactImpedance))
{
  const int n = int(this->Points.size());
  if (this->Tets.empty() || n == 0)
    throw std::invalid_argument("the mesh is empty: give a tetrahedral mesh");
  for (std::size_t t = 0; t < this->Tets.size(); ++t)
    for (int v : this->Tets[t])
      if (v < 0 || v >= n)
        throw std::invalid_argument(
          "tet " + std::to_string(t) + " has a point id outside the mesh");
  // The rows of the points each rank owns: the partition's parts, found on the first rank (the
  // same for every rank, and its failure every rank's).
  const ProcessGroup& group = *this->Group;
  const int ranks = group.Size(), rank = group.Rank();
  std::vector<int> part = LargeVector<int>(std::size_t(n), 0);
  if (ranks > 1)
  {
    Failure failure;
    if (rank == 0)
      failure =
        Failure::Of([&] { part = PartitionPoints(this->Points, this->Tets, ranks, partition); });
    group.ThrowLowestFailure(failure, false);
    group.Broadcast(part, 0);
  }
  // The global rows: the parts one after the other, each part's points along a Hilbert curve
  // (each rank orders its part, then every rank gets every part's order). rowPoints[row] is the
  // row's point.
  std::vector<int> partStart(std::size_t(ranks) + 1, 0);
  for (int p = 0; p < n; ++p)
    ++partStart[std::size_t(part[std::size_t(p)]) + 1];
  std::partial_sum(partStart.begin(), partStart.end(), partStart.begin());
  std::vector<int> rowPoints = LargeVector<int>(std::size_t(n));
  {
    std::vector<int> next(partStart.begin(), partStart.end() - 1);
    for (int p = 0; p < n; ++p)
      rowPoints[std::size_t(next[std::size_t(part[std::size_t(p)])]++)] = p;
  }
  SortAlongHilbertCurve(this->Points, rowPoints.data() + partStart[std::size_t(rank)],
    rowPoints.data() + partStart[std::size_t(rank) + 1]);
  for (int r = 0; r < ranks && ranks > 1; ++r)
    group.Broadcast(rowPoints.data() + partStart[std::size_t(r)],
      (long long)(partStart[std::size_t(r) + 1] - partStart[std::size_t(r)]) *
        (long long)sizeof(int),
      r);
  this->OwnedPoints.assign(rowPoints.begin() + partStart[std::size_t(rank)],
    rowPoints.begin() + partStart[std::size_t(rank) + 1]);
  ReserveLarge(this->LocalTets, this->Tets.size()); // untouched room costs no memory
  for (std::size_t t = 0; t < this->Tets.size(); ++t)
    for (int v : this->Tets[t])
      if (part[std::size_t(v)] == rank)
      {
        this->LocalTets.push_back(int(t));
        break;
      }
  // Each tet's V grad(phi_a) . grad(phi_b), a <= b (10 values), kept for every assembly: the
  // tets of the rank's rows (every tet is some rank's, so the first bad one is found).
  AssignLarge(this->Local, this->LocalTets.size());
  std::vector<char> bad = LargeVector<char>(this->LocalTets.size(), 0);
  ForEach(this->LocalTets.size(),
    [&](std::size_t l)
    {
      Eigen::Matrix<double, 4, 3> grad;
      const auto& T = this->Tets[std::size_t(this->LocalTets[l])];
      if (MeasureTet(this->Points[std::size_t(T[0])], this->Points[std::size_t(T[1])],
            this->Points[std::size_t(T[2])], this->Points[std::size_t(T[3])])
            .Flat())
      {
        bad[l] = 1;
        return;
      }
      const double volume = Gradients(this->Points, T, grad);
      if (!(volume > 0.0))
      {
        bad[l] = 1;
        return;
      }
      int k = 0;
      for (int a = 0; a < 4; ++a)
        for (int b = a; b < 4; ++b)
          this->Local[l][std::size_t(k++)] = volume * grad.row(a).dot(grad.row(b));
    });
  const auto firstBad = std::find(bad.begin(), bad.end(), 1);
  const int badTet =
    group.Min(firstBad == bad.end() ? int(this->Tets.size())
                                    : this->LocalTets[std::size_t(firstBad - bad.begin())]);
  if (badTet < int(this->Tets.size()))
    throw std::invalid_argument("tet " + std::to_string(badTet) +
      " is flat (6 V <= " + std::to_string(FlatTetTolerance) +
      " x its longest edge cubed) or inverted: remove or repair flat tets, orient every tet "
      "positively");
  const int ne = int(this->Electrodes.size());
  if (ne < 2)
    throw std::invalid_argument("at least two electrodes are needed (a current pair)");
  if (!this->Contact.empty() && this->Contact.size() != std::size_t(ne))
    throw std::invalid_argument("give one contact impedance per electrode (or none)");
  for (double z : this->Contact)
    if (!(z > 0.0) || !std::isfinite(z))
      throw std::invalid_argument(
        "a contact impedance must be positive and finite [ohm m^2] (none: the paper's model)");
  std::vector<int> owner(std::size_t(n), -1);
  this->Area.assign(std::size_t(ne), 0.0);
  this->Weights.resize(std::size_t(ne));
  std::vector<Vec> centre(std::size_t(ne), Vec::Zero());
  for (int e = 0; e < ne; ++e)
  {
    const Electrode& faces = this->Electrodes[std::size_t(e)];
    if (faces.empty())
      throw std::invalid_argument("electrode " + std::to_string(e) + " covers no face");
    std::vector<double> share;
    for (const auto& f : faces)
      for (int v : f)
      {
        if (v < 0 || v >= n)
          throw std::invalid_argument(
            "electrode " + std::to_string(e) + " has a vertex outside the mesh");
        if (owner[std::size_t(v)] >= 0 && owner[std::size_t(v)] != e)
          throw std::invalid_argument("electrodes " + std::to_string(owner[std::size_t(v)]) +
            " and " + std::to_string(e) + " share a vertex: separate them");
        owner[std::size_t(v)] = e;
      }
    std::vector<int> vertices;
    for (const auto& f : faces)
      vertices.insert(vertices.end(), f.begin(), f.end());
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    share.assign(vertices.size(), 0.0);
    for (const auto& f : faces)
    {
      const double a = FaceArea(this->Points, f);
      this->Area[std::size_t(e)] += a;
      centre[std::size_t(e)] +=
        a * (At(this->Points, f[0]) + At(this->Points, f[1]) + At(this->Points, f[2])) / 3.0;
      for (int v : f)
        share[std::size_t(
          std::lower_bound(vertices.begin(), vertices.end(), v) - vertices.begin())] += a / 3.0;
    }
    if (!(this->Area[std::size_t(e)] > 0.0))
      throw std::invalid_argument("electrode " + std::to_string(e) + " has no area");
    centre[std::size_t(e)] /= this->Area[std::size_t(e)];
    for (std::size_t k = 0; k < vertices.size(); ++k)
      this->Weights[std::size_t(e)].push_back(
        { vertices[k], share[k] / this->Area[std::size_t(e)] });
  }

  // One piece: a piece without the ground would float (a singular system).
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i)
  {
    while (parent[std::size_t(i)] != i)
      i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
    return i;
  };
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  for (const auto& t : this->Tets)
  {
    const int root = find(t[0]); // the tet's other points join its first point's set
    used[std::size_t(t[0])] = 1;
    for (int a = 1; a < 4; ++a)
    {
      used[std::size_t(t[std::size_t(a)])] = 1;
      const int other = find(t[std::size_t(a)]);
      if (other != root)
        parent[std::size_t(other)] = root;
    }
  }
  int pieces = 0;
  for (int p = 0; p < n; ++p)
    pieces += used[std::size_t(p)] && find(p) == p;
  if (pieces != 1)
    throw std::invalid_argument("the mesh is in " + std::to_string(pieces) +
      " pieces: the current cannot reach all of it; mesh one connected body (pieces of a file "
      "that share points by coordinates only: merge them, e.g. with ParaView's Clean to Grid)");
  for (int e = 0; e < ne; ++e)
    for (const Weight& w : this->Weights[std::size_t(e)])
      if (!used[std::size_t(w.Vertex)])
        throw std::invalid_argument(
          "electrode " + std::to_string(e) + " has a vertex that no tet uses");

  // Ground: the used vertex off the electrodes farthest from its nearest electrode.
  if (ground >= n)
    throw std::invalid_argument("the ground vertex is outside the mesh");
  if (ground >= 0 && !used[std::size_t(ground)])
    throw std::invalid_argument("the ground vertex is not a vertex of any tet");
  if (ground < 0)
  {
    double best = -1.0;
    for (int p = 0; p < n; ++p)
    {
      if (owner[std::size_t(p)] >= 0 || !used[std::size_t(p)])
        continue;
      double nearest = 1e300;
      for (const Vec& c : centre)
        nearest = std::min(nearest, (At(this->Points, p) - c).squaredNorm());
      if (nearest > best)
      {
        best = nearest;
        ground = p;
      }
    }
    if (ground < 0) // every vertex on an electrode
      ground = this->Tets[0][0];
  }
  this->GroundVertex = ground;
  for (std::size_t t = 0; t < this->Tets.size(); ++t)
    if (std::find(this->Tets[t].begin(), this->Tets[t].end(), ground) != this->Tets[t].end())
      this->GroundTets.push_back(int(t));

  // The global rows: rowPoints (each rank's points, the ranks one after the other); with the
  // complete electrode model, row n + e is electrode e's potential (the last rank's), coupled to
  // its vertices.
  const bool cem = !this->Contact.empty();
  std::vector<int> offsets = partStart;
  if (cem)
    offsets.back() += ne;
  AssignLarge(this->Permutation, std::size_t(n));
  for (int row = 0; row < n; ++row)
    this->Permutation[std::size_t(rowPoints[std::size_t(row)])] = row;
  const int ownPoints = int(this->OwnedPoints.size());
  const bool holdsElectrodes = cem && rank == ranks - 1;
  // Local indices: the rank's rows (its points, then the electrodes' when it holds them), then
  // the ghosts: the other ranks' rows its rows reach, in increasing global row.
  std::vector<int> ghosts;
  for (int t : this->LocalTets)
    for (int v : this->Tets[std::size_t(t)])
      if (part[std::size_t(v)] != rank)
        ghosts.push_back(this->Permutation[std::size_t(v)]);
  if (cem)
  {
    if (holdsElectrodes)
    {
      for (const auto& weights : this->Weights)
        for (const Weight& w : weights)
          if (part[std::size_t(w.Vertex)] != rank)
            ghosts.push_back(this->Permutation[std::size_t(w.Vertex)]);
    }
    else
      for (int p : this->OwnedPoints)
        if (owner[std::size_t(p)] >= 0)
          ghosts.push_back(n + owner[std::size_t(p)]);
  }
  std::sort(ghosts.begin(), ghosts.end());
  ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
  this->Layout = std::make_unique<DistributedRows>(this->Group, offsets, ghosts);
  const int owned = this->Layout->Owned();
  auto ghostIndex = [&](int global)
  {
    const auto it = std::lower_bound(ghosts.begin(), ghosts.end(), global);
    return it != ghosts.end() && *it == global ? owned + int(it - ghosts.begin()) : -1;
  };
  this->LocalIndex.assign(std::size_t(n), -1);
  for (int i = 0; i < ownPoints; ++i)
    this->LocalIndex[std::size_t(this->OwnedPoints[std::size_t(i)])] = i;
  if (ranks > 1)
    for (int p = 0; p < n; ++p)
      if (part[std::size_t(p)] != rank)
        this->LocalIndex[std::size_t(p)] = ghostIndex(this->Permutation[std::size_t(p)]);
  this->ElectrodeIndex.assign(std::size_t(cem ? ne : 0), -1);
  for (int e = 0; e < int(this->ElectrodeIndex.size()); ++e)
    this->ElectrodeIndex[std::size_t(e)] = holdsElectrodes ? ownPoints + e : ghostIndex(n + e);

  // Own point -> its tets (CSR over the rank's tets), then the pattern of the rank's rows of K:
  // the point and its tets' others (local indices).
  this->TetStart.assign(std::size_t(ownPoints) + 1, 0);
  for (int t : this->LocalTets)
    for (int v : this->Tets[std::size_t(t)])
      if (part[std::size_t(v)] == rank)
        ++this->TetStart[std::size_t(this->LocalIndex[std::size_t(v)]) + 1];
  std::partial_sum(this->TetStart.begin(), this->TetStart.end(), this->TetStart.begin());
  AssignLarge(this->TetOfVertex, std::size_t(this->TetStart.back()));
  {
    std::vector<int> fill(this->TetStart.begin(), this->TetStart.end() - 1);
    for (std::size_t l = 0; l < this->LocalTets.size(); ++l)
      for (int a = 0; a < 4; ++a)
      {
        const int v = this->Tets[std::size_t(this->LocalTets[l])][std::size_t(a)];
        if (part[std::size_t(v)] == rank)
          this->TetOfVertex[std::size_t(fill[std::size_t(this->LocalIndex[std::size_t(v)])]++)] =
            4 * int(l) + a;
      }
  }
  // Row i's columns (an own point's: the point and its tets' others, and its electrode's unknown
  // with the complete electrode model; an electrode's: its points and itself), sorted, into
  // `row`, each column once (a thread's `seen` marks the columns of the row it is on): counted
  // first for the offsets, then written in place with each tet entry's slot (`seen` then holds
  // each column's place in the row). On the paper body (one rank, 2 threads) 1.0 + 2.1 s with a
  // sort of every candidate and a binary search per slot; this way 0.3 + 0.9 s.
  const int localSize = owned + this->Layout->Ghosts();
  tbb::enumerable_thread_specific<std::vector<int>> marks(
    [&] { return std::vector<int>(std::size_t(localSize), -1); });
  const auto columnsOf = [&](int i, std::vector<int>& row, std::vector<int>& seen)
  {
    row.clear();
    auto add = [&](int c)
    {
      if (seen[std::size_t(c)] != i)
      {
        seen[std::size_t(c)] = i;
        row.push_back(c);
      }
    };
    if (i < ownPoints)
    {
      add(i);
      for (int k = this->TetStart[std::size_t(i)]; k < this->TetStart[std::size_t(i) + 1]; ++k)
        for (int v : this->Tets[std::size_t(
               this->LocalTets[std::size_t(this->TetOfVertex[std::size_t(k)] / 4)])])
          add(this->LocalIndex[std::size_t(v)]);
      const int electrode = owner[std::size_t(this->OwnedPoints[std::size_t(i)])];
      if (cem && electrode >= 0)
        add(this->ElectrodeIndex[std::size_t(electrode)]);
    }
    else
    {
      for (const Weight& w : this->Weights[std::size_t(i - ownPoints)])
        add(this->LocalIndex[std::size_t(w.Vertex)]);
      add(i);
    }
    std::sort(row.begin(), row.end());
  };
  this->Pattern.Size = owned;
  this->Pattern.RowStart.assign(std::size_t(owned) + 1, 0);
  ForEach(std::size_t(owned),
    [&](std::size_t i)
    {
      thread_local std::vector<int> row;
      columnsOf(int(i), row, marks.local());
      this->Pattern.RowStart[i + 1] = int(row.size());
    });
  std::partial_sum(
    this->Pattern.RowStart.begin(), this->Pattern.RowStart.end(), this->Pattern.RowStart.begin());
  AssignLarge(this->Pattern.Column, std::size_t(this->Pattern.RowStart.back()));
  for (auto& seen : marks)
    std::fill(seen.begin(), seen.end(), -1);
  // Where each tet's entry (its vertex a's row, vertex b's column) goes, found once for every
  // assembly of a sweep (-1: the ground's column, dropped).
  AssignLarge(this->Slots, 4 * this->TetOfVertex.size());
  ForEach(std::size_t(owned),
    [&](std::size_t i)
    {
      thread_local std::vector<int> row;
      std::vector<int>& seen = marks.local();
      columnsOf(int(i), row, seen);
      const int start = this->Pattern.RowStart[i];
      std::copy(row.begin(), row.end(), this->Pattern.Column.begin() + start);
      if (i >= std::size_t(ownPoints))
        return;
      // seen[c] = i marks the row's columns; their places now, as -2 - place (not a row id).
      for (std::size_t k = 0; k < row.size(); ++k)
        seen[std::size_t(row[k])] = -2 - int(k);
      for (int e = this->TetStart[i]; e < this->TetStart[i + 1]; ++e)
        for (int b = 0; b < 4; ++b)
        {
          const int column = this->Tets[std::size_t(
            this->LocalTets[std::size_t(this->TetOfVertex[std::size_t(e)] / 4)])][std::size_t(b)];
          this->Slots[std::size_t(4 * e + b)] = column == this->GroundVertex
            ? -1
            : start - 2 - seen[std::size_t(this->LocalIndex[std::size_t(column)])];
        }
    });
}

ConductorSystem::~ConductorSystem() = default;

int ConductorSystem::Slot(int row, int column) const
{
  const auto begin = this->Pattern.Column.begin() + this->Pattern.RowStart[std::size_t(row)];
  const auto end = this->Pattern.Column.begin() + this->Pattern.RowStart[std::size_t(row) + 1];
  return int(std::lower_bound(begin, end, column) - this->Pattern.Column.begin());
}

void ConductorSystem::Assemble(const std::vector<Complex>& c, const Fibres* fibres,
  std::vector<Complex>& k, std::vector<double>* kReal)
{
  // K_ij = sum_t C_t V_t grad(phi_i) . grad(phi_j), row by row (in parallel, no races); the
  // ground's row and column are the identity's (U = 0 there is exact, so the column's
  // entries are simply dropped).
  const int g = this->GroundVertex;
  AssignLarge(k, this->Pattern.Column.size(), Complex(0.0));
  if (kReal)
    AssignLarge(*kReal, this->Pattern.Column.size(), 0.0);
  static constexpr int index[4][4] = { { 0, 1, 2, 3 }, { 1, 4, 5, 6 }, { 2, 5, 7, 8 },
    { 3, 6, 8, 9 } };
  // The rank's tets' conductivities in its order (LocalTets increases, so this reads c nearly in
  // sequence), beside Local for the rows' loop: c[t] there was a read from anywhere in the whole
  // mesh's array for every tet of every row. One rank's tets are all of them, in order: c itself.
  const Complex* conductivity = c.data();
  if (this->LocalTets.size() < this->Tets.size())
  {
    AssignLarge(this->LocalConductivity, this->LocalTets.size());
    ForEach(this->LocalTets.size(),
      [&](std::size_t l) { this->LocalConductivity[l] = c[std::size_t(this->LocalTets[l])]; });
    conductivity = this->LocalConductivity.data();
  }
  ForEach(this->OwnedPoints.size(),
    [&](std::size_t i)
    {
      if (this->OwnedPoints[i] == g)
        return;
      for (int e = this->TetStart[i]; e < this->TetStart[i + 1]; ++e)
      {
        const auto l = std::size_t(this->TetOfVertex[std::size_t(e)] / 4);
        const int a = this->TetOfVertex[std::size_t(e)] % 4; // i is the tet's point a
        const Complex C = conductivity[l];
        const double preconditionerC = C.real() + std::abs(C.imag());
        const auto& values = this->Local[l];
        // Along a fibre d: + (C_l - C) V (grad phi_a . d)(grad phi_b . d).
        std::array<double, 4> along{};
        Complex extra = 0.0;
        double extraReal = 0.0;
        const auto t = fibres ? std::size_t(this->LocalTets[l]) : 0;
        if (fibres && fibres->Direction[t] != std::array<double, 3>{})
        {
          Eigen::Matrix<double, 4, 3> grad;
          const double volume = Gradients(this->Points, this->Tets[t], grad);
          const Vec d(fibres->Direction[t][0], fibres->Direction[t][1], fibres->Direction[t][2]);
          for (int b = 0; b < 4; ++b)
            along[std::size_t(b)] = grad.row(b).dot(d) * std::sqrt(volume);
          const Complex longitudinal = fibres->Longitudinal[t];
          extra = longitudinal - C;
          extraReal = longitudinal.real() + std::abs(longitudinal.imag()) - preconditionerC;
        }
        for (int b = 0; b < 4; ++b)
        {
          const int slot = this->Slots[std::size_t(4 * e + b)];
          if (slot < 0) // the ground's column
            continue;
          const auto s = std::size_t(slot);
          const double local = values[std::size_t(index[a][b])];
          const double fibre = along[std::size_t(a)] * along[std::size_t(b)];
          k[s] += C * local + extra * fibre;
          if (kReal)
            (*kReal)[s] += preconditionerC * local + extraReal * fibre;
        }
      }
    });
  // Complete electrode model: (1/z_e) (int U w - V_e int w) under each electrode and its row
  // (1/z_e) (|S_e| V_e - int U) = I_e (z_e real and positive, so the same in the real matrix).
  // Points are named by their ids, the electrode's unknown by -1; the rank adds to its rows.
  const int owned = this->Layout->Owned();
  for (std::size_t e = 0; e < this->Contact.size(); ++e)
  {
    const double y = 1.0 / this->Contact[e];
    const int electrode = this->ElectrodeIndex[e];
    auto add = [&](int rowPoint, int columnPoint, double value)
    {
      if (rowPoint == g || columnPoint == g)
        return;
      const int row = rowPoint < 0 ? electrode : this->LocalIndex[std::size_t(rowPoint)];
      if (row < 0 || row >= owned)
        return;
      const int column = columnPoint < 0 ? electrode : this->LocalIndex[std::size_t(columnPoint)];
      const auto s = std::size_t(this->Slot(row, column));
      k[s] += value;
      if (kReal)
        (*kReal)[s] += value;
    };
    for (const auto& face : this->Electrodes[e])
    {
      const double area = FaceArea(this->Points, face);
      for (int a = 0; a < 3; ++a)
      {
        for (int b = 0; b < 3; ++b)
          add(face[std::size_t(a)], face[std::size_t(b)], y * area * (a == b ? 2.0 : 1.0) / 12.0);
        add(face[std::size_t(a)], -1, -y * area / 3.0);
        add(-1, face[std::size_t(a)], -y * area / 3.0);
      }
    }
    add(-1, -1, y * this->Area[e]);
  }
  const int ground = this->LocalIndex[std::size_t(g)];
  if (ground >= 0 && ground < owned)
  {
    const auto s = std::size_t(this->Slot(ground, ground));
    k[s] = 1.0;
    if (kReal)
      (*kReal)[s] = 1.0;
  }
}

FieldSolution ConductorSystem::Solve(const std::vector<Complex>& conductivity,
  const Injection& injection, const SolverOptions& options, const std::vector<Complex>* initial,
  const Fibres* fibres)
{
  const int n = int(this->Points.size());
  const int ne = this->NumberOfElectrodes();
  if (conductivity.size() != this->Tets.size())
    throw std::invalid_argument("give one conductivity per tet");
  const ProcessGroup& group = *this->Group;
  // The checks of whole-mesh arrays: each rank its block of the tets (BlockBegin), the first
  // failing tet the group's.
  const std::size_t blockBegin = group.BlockBegin(this->Tets.size(), group.Rank()),
                    blockEnd = group.BlockBegin(this->Tets.size(), group.Rank() + 1);
  const auto firstFailing = [&](auto&& fails)
  {
    std::size_t t = blockBegin;
    while (t < blockEnd && !fails(t))
      ++t;
    return std::size_t(group.Min(int(t < blockEnd ? t : this->Tets.size())));
  };
  if (const std::size_t t = firstFailing(
        [&](std::size_t t)
        {
          return !std::isfinite(conductivity[t].real()) || !std::isfinite(conductivity[t].imag()) ||
            std::abs(conductivity[t]) == 0.0;
        });
      t < this->Tets.size())
    throw std::invalid_argument("tet " + std::to_string(t) +
      " has a zero or non-finite conductivity: give every material its properties");
  if (injection.Source == injection.Sink || injection.Source < 0 || injection.Sink < 0 ||
    injection.Source >= ne || injection.Sink >= ne)
    throw std::invalid_argument("the current must enter and leave by two different electrodes");
  if (!(std::abs(injection.Current) > 0.0) || !std::isfinite(injection.Current))
    throw std::invalid_argument("the injected current must be finite and not zero");
  if (fibres)
  {
    if (fibres->Direction.size() != conductivity.size() ||
      fibres->Longitudinal.size() != conductivity.size())
      throw std::invalid_argument("give one fibre direction and longitudinal conductivity per tet");
    if (const std::size_t t = firstFailing(
          [&](std::size_t t)
          {
            const auto& d = fibres->Direction[t];
            const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            const Complex l = fibres->Longitudinal[t];
            return length != 0.0 &&
              (std::abs(length - 1.0) > 1e-6 || !std::isfinite(l.real()) ||
                !std::isfinite(l.imag()) || std::abs(l) == 0.0);
          });
        t < this->Tets.size())
      throw std::invalid_argument("tet " + std::to_string(t) +
        " has a fibre direction that is not a unit vector or a zero or non-finite "
        "longitudinal conductivity");
  }
  if (initial && initial->size() != std::size_t(n))
    throw std::invalid_argument("the initial potential needs one value per point");
  const int unknowns = this->Pattern.Size; // the rank's rows
  const int ownPoints = int(this->OwnedPoints.size());
  const bool cem = !this->Contact.empty();
  const int ground = this->LocalIndex[std::size_t(this->GroundVertex)];
  const bool ownsGround = ground >= 0 && ground < ownPoints;

  FieldSolution s;
  auto start = Clock::now();
  std::vector<Complex> k;
  std::vector<double> kReal;
  // The multigrid is kept while the preconditioner's coefficients Re C + |Im C| stay within a
  // factor RebuildSpread (max / min of their ratios to those it was built from bounds the
  // preconditioned condition number's growth). Each rank looks at the tets of its rows (on one
  // rank: all), and the extremes are the group's.
  std::vector<double> coefficient = LargeVector<double>(this->LocalTets.size());
  ForEach(coefficient.size(),
    [&](std::size_t l)
    {
      const Complex c = conductivity[std::size_t(this->LocalTets[l])];
      coefficient[l] = c.real() + std::abs(c.imag());
    });
  if (this->Multigrid)
  {
    auto [low, high] = tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, coefficient.size(), 4096), std::pair{ 1e300, 0.0 },
      [&](const tbb::blocked_range<std::size_t>& r, std::pair<double, double> m)
      {
        for (std::size_t t = r.begin(); t < r.end(); ++t)
        {
          const double ratio = coefficient[t] / this->BuiltFrom[t];
          m = { std::min(m.first, ratio), std::max(m.second, ratio) };
        }
        return m;
      },
      [](std::pair<double, double> a, std::pair<double, double> b) {
        return std::pair{ std::min(a.first, b.first), std::max(a.second, b.second) };
      });
    low = group.Min(low);
    high = group.Max(high);
    if (high > options.RebuildSpread * low)
      this->Multigrid.reset();
  }
  const bool build = !this->Multigrid;

  this->Assemble(conductivity, fibres, k, build ? &kReal : nullptr);
  // Load: +-I0 / S spread over the electrode faces (each vertex a third of each face's area).
  // With the complete electrode model the net currents I_e are the electrode rows' load.
  std::vector<Complex> f(std::size_t(unknowns), 0.0);
  auto ownRow = [&](int local) { return local >= 0 && local < unknowns; };
  for (const auto& [e, sign] :
    { std::pair{ injection.Source, 1.0 }, std::pair{ injection.Sink, -1.0 } })
    if (cem)
    {
      if (const int row = this->ElectrodeIndex[std::size_t(e)]; ownRow(row))
        f[std::size_t(row)] += sign * injection.Current;
    }
    else
      for (const Weight& w : this->Weights[std::size_t(e)])
        if (const int row = this->LocalIndex[std::size_t(w.Vertex)]; ownRow(row))
          f[std::size_t(row)] += sign * injection.Current * w.Share;
  if (ownsGround)
    f[std::size_t(ground)] = 0.0;
  s.AssemblySeconds = Since(start);

  if (build)
  {
    CsrMatrix<double> real{ this->Pattern.Size, this->Pattern.RowStart, this->Pattern.Column,
      std::move(kReal) };
    this->Multigrid =
      std::make_unique<AlgebraicMultigrid>(real, *this->Layout, options.AggressiveCoarseningRows);
    s.PreconditionerSeconds = this->Multigrid->SetupSeconds();
    ++this->Builds;
    this->Fresh = true;
    this->BuiltFrom = std::move(coefficient);
  }

  start = Clock::now();
  const auto size = static_cast<std::size_t>(unknowns);
  std::vector<Complex> u = LargeVector<Complex>(size);
  if (initial)
  {
    for (int i = 0; i < ownPoints; ++i)
      u[std::size_t(i)] = (*initial)[std::size_t(this->OwnedPoints[std::size_t(i)])];
    for (int e = 0; e < unknowns - ownPoints; ++e) // electrode potentials: the mean beneath
      for (const Weight& w : this->Weights[std::size_t(e)])
        u[std::size_t(ownPoints + e)] += w.Share * (*initial)[std::size_t(w.Vertex)];
    if (ownsGround)
      u[std::size_t(ground)] = 0.0;
  }
  const Product K(this->Pattern, *this->Layout, k);
  // Recycling across a sweep: the Galerkin projection on the span of the earlier solutions of
  // this current pair (and the initial guess): u0 = V y with V^T K V y = V^T f.
  if (this->BasisPair != std::pair{ injection.Source, injection.Sink })
    this->Basis.clear();
  this->BasisPair = { injection.Source, injection.Sink };
  if (options.RecycledSolutions > 0 && !this->Basis.empty())
  {
    std::vector<const std::vector<Complex>*> columns;
    for (const auto& b : this->Basis)
      columns.push_back(&b);
    if (initial)
      columns.push_back(&u);
    const auto m = columns.size();
    std::vector<std::vector<Complex>> kv(m, std::vector<Complex>(size));
    Eigen::MatrixXcd G(m, m);
    Eigen::VectorXcd g(m);
    for (std::size_t j = 0; j < m; ++j)
      K(*columns[j], kv[j]);
    for (std::size_t i = 0; i < m; ++i)
    {
      g[Eigen::Index(i)] = Dot(group, *columns[i], f);
      for (std::size_t j = 0; j < m; ++j)
        G(Eigen::Index(i), Eigen::Index(j)) = Dot(group, *columns[i], kv[j]);
    }
    const Eigen::VectorXcd y = G.fullPivLu().solve(g);
    if (y.allFinite())
    {
      std::vector<Complex> projected(size, 0.0);
      for (std::size_t j = 0; j < m; ++j)
        ForEach(
          size, [&](std::size_t i) { projected[i] += y[Eigen::Index(j)] * (*columns[j])[i]; });
      u = std::move(projected);
    }
  }
  // PRESB needs T = Im K positive semidefinite: Im C >= 0 in every tet (and along fibres).
  // It is used with a multigrid built for this solve's W + T: with one kept from other
  // conductivities GMRES-PRESB's iterations grow faster than COCG's (on the body's sweep up to
  // 88 against COCG's 45), so reused multigrids go with COCG.
  const bool presb = options.Method == KrylovMethod::PresbGmres && build &&
    firstFailing(
      [&](std::size_t t)
      {
        return conductivity[t].imag() < 0.0 ||
          (fibres && fibres->Direction[t] != std::array<double, 3>{} &&
            fibres->Longitudinal[t].imag() < 0.0);
      }) == this->Tets.size();
  s.Method = presb ? KrylovMethod::PresbGmres : KrylovMethod::Cocg;
  const KrylovResult krylov = presb
    ? PresbGmres(
        K, *this->Multigrid, f, u, options.Tolerance, options.MaxIterations, options.Restart)
    : Cocg(K, *this->Multigrid, f, u, options.Tolerance, options.MaxIterations);
  const int it = krylov.Iterations;
  const double residual = krylov.Residual;
  if (!krylov.Converged)
  {
    std::ostringstream message; // %g-like: std::to_string would print 1e-10 as 0.000000
    message << (presb ? "GMRES" : "COCG") << " did not converge: relative residual " << residual
            << " after " << it << " iterations (tolerance " << options.Tolerance
            << "); raise MaxIterations or the tolerance";
    throw std::runtime_error(message.str());
  }
  s.SolveSeconds = Since(start);
  s.Iterations = it;
  s.RelativeResidual = residual;
  // Keep the multigrid while it stays good: rebuild when a solve's iterations double those of
  // the first solve by the same method on it (GMRES-PRESB runs on a fresh multigrid, COCG on the
  // reused one, and GMRES-PRESB needs fewer: 37 against 48 on the body at 50 kHz).
  if (this->Fresh || s.Method != this->BaselineMethod)
  {
    this->BaselineIterations = std::max(it, 1);
    this->BaselineMethod = s.Method;
    this->Fresh = false;
  }
  else if (it > 2 * this->BaselineIterations)
    this->Multigrid.reset();

  // Keep the solution for the next solves (orthonormalised; the oldest dropped when full).
  if (options.RecycledSolutions > 0)
  {
    std::vector<Complex> v = u;
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& b : this->Basis)
      {
        const Complex c =
          group.Sum(Sum<Complex>(size, [&](std::size_t i) { return std::conj(b[i]) * v[i]; }));
        ForEach(size, [&](std::size_t i) { v[i] -= c * b[i]; });
      }
    const double length = Norm(group, v);
    if (length > 1e-10 * Norm(group, u))
    {
      ForEach(size, [&](std::size_t i) { v[i] /= length; });
      this->Basis.push_back(std::move(v));
      while (int(this->Basis.size()) > options.RecycledSolutions)
        this->Basis.erase(this->Basis.begin());
    }
  }
  // Every rank's rows on every rank, in point order.
  std::vector<Complex> all = group.Alone() ? std::move(u) : this->Layout->Gather(u.data());
  s.ElectrodePotential.assign(std::size_t(ne), 0.0);
  for (int e = 0; e < ne && cem; ++e)
    s.ElectrodePotential[std::size_t(e)] = all[std::size_t(n + e)];
  AssignLarge(s.Potential, std::size_t(n));
  ForEach(std::size_t(n),
    [&](std::size_t p) { s.Potential[p] = all[std::size_t(this->Permutation[p])]; });
  for (int e = 0; e < ne && !cem; ++e)
    for (const Weight& w : this->Weights[std::size_t(e)])
      s.ElectrodePotential[std::size_t(e)] += w.Share * s.Potential[std::size_t(w.Vertex)];
  const auto& U = s.Potential;
  // The current density -C grad U per tet.
  const auto current = [&](std::size_t t)
  {
    std::array<Complex, 3> J;
    Eigen::Matrix<double, 4, 3> grad;
    Gradients(this->Points, this->Tets[t], grad);
    for (int d = 0; d < 3; ++d)
    {
      Complex g = 0.0;
      for (int a = 0; a < 4; ++a)
        g += U[std::size_t(this->Tets[t][std::size_t(a)])] * grad(a, d);
      J[std::size_t(d)] = -conductivity[t] * g;
    }
    if (fibres && fibres->Direction[t] != std::array<double, 3>{})
    {
      const auto& d = fibres->Direction[t];
      Complex along = 0.0; // d . grad U
      for (int a = 0; a < 4; ++a)
        along += U[std::size_t(this->Tets[t][std::size_t(a)])] *
          (grad(a, 0) * d[0] + grad(a, 1) * d[1] + grad(a, 2) * d[2]);
      for (int k = 0; k < 3; ++k)
        J[std::size_t(k)] -=
          (fibres->Longitudinal[t] - conductivity[t]) * along * d[std::size_t(k)];
    }
    return J;
  };
  // Each rank computes its block of the tets from the gathered potential, then the blocks are
  // gathered (on the paper body on two ranks 0.27 s for the whole field on each rank, against
  // 0.13 s on one rank's two threads).
  AssignLarge(s.Current, options.CurrentDensity ? this->Tets.size() : 0);
  if (!s.Current.empty())
  {
    ForEach(blockEnd - blockBegin,
      [&](std::size_t i) { s.Current[blockBegin + i] = current(blockBegin + i); });
    group.GatherBlocks(s.Current);
  }
  Eigen::Matrix<double, 4, 3> grad;
  // The current through the ground: its row of the unconstrained K times U.
  Complex groundCurrent = 0.0;
  for (int t : this->GroundTets)
  {
    const auto& T = this->Tets[std::size_t(t)];
    const double volume = Gradients(this->Points, T, grad);
    const int a = int(std::find(T.begin(), T.end(), this->GroundVertex) - T.begin());
    for (int b = 0; b < 4; ++b)
    {
      Complex entry = conductivity[std::size_t(t)] * volume * grad.row(a).dot(grad.row(b));
      if (fibres && fibres->Direction[std::size_t(t)] != std::array<double, 3>{})
      {
        const auto& dd = fibres->Direction[std::size_t(t)];
        const Vec d(dd[0], dd[1], dd[2]);
        entry += (fibres->Longitudinal[std::size_t(t)] - conductivity[std::size_t(t)]) * volume *
          grad.row(a).dot(d) * grad.row(b).dot(d);
      }
      groundCurrent += entry * U[std::size_t(T[std::size_t(b)])];
    }
  }
  s.GroundCurrent = std::abs(groundCurrent) / std::abs(injection.Current);
  return s;
}

FieldSolution SolveInjection(const ConductorMesh& mesh, const std::vector<Electrode>& electrodes,
  const Injection& injection, int ground)
{
  ConductorSystem system(mesh.Points, mesh.Tets, electrodes, ground);
  return system.Solve(mesh.Conductivity, injection);
}

Complex TransferImpedance(
  const FieldSolution& solution, int plus, int minus, const Injection& injection)
{
  const int ne = int(solution.ElectrodePotential.size());
  if (plus < 0 || minus < 0 || plus >= ne || minus >= ne || plus == minus)
    throw std::invalid_argument("a measuring pair needs two different electrodes");
  return (solution.ElectrodePotential[std::size_t(plus)] -
           solution.ElectrodePotential[std::size_t(minus)]) /
    injection.Current;
}
}

// The volume warp between control planes (the paper's Sect. 9.3.2): each output voxel's
// reference position is the linear combination, by its position along the body axis (z), of the
// two neighbouring planes' piecewise affine maps, repaired on the slices where that combination
// folds (PlaneBlend.h); the reference image is sampled there (nearest neighbour for labels,
// trilinear for intensities). Plain C++, no VTK types; TBB over slices.
#ifndef pamtk_personalization_PlaneWarp_h
#define pamtk_personalization_PlaneWarp_h

#include "ImageGrid.h"
#include "PlaneBlend.h"
#include "PlaneMap.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

namespace pamtk
{
namespace personalization
{
/// An axis-aligned image grid; z is the body axis, control planes are z = const.
using VolumeGrid = pamtk::GridGeometry;

/// What the warp measured: the smallest det of the 3D Jacobian (output -> reference) over the
/// voxels and how many voxels fold (det <= 0): none when the blend is repaired (the default),
/// else where the linear blend of two fold-free planes folds (PlaneBlend.h).
struct WarpReport
{
  double MinJacobian3D = std::numeric_limits<double>::infinity();
  std::size_t FoldedVoxels = 0;
};

class PlaneWarp
{
public:
  /// Builds each plane's map on the output grid's in-plane box (PlaneMapOptions::Frame is set
  /// from it) and samples it on the grid. Between two planes, the linear blend of their maps is
  /// checked exactly on the maps' overlay (PlaneBlend.h); with repairBlend (the default), if it
  /// folds for some t, every output slice between the two planes takes RepairedBlend's map on
  /// one region around the folds (pairs of planes in parallel; the slices of a pair in z order,
  /// each from the previous one's solution). Throws std::invalid_argument for no plane,
  /// two planes at one patient position, planes whose reference positions are not in the patient
  /// positions' order ("planes in the wrong order"), an empty grid, a plane's own error (prefixed
  /// by the plane's number), or a blend the repair cannot unfold (naming the planes and the slice).
  PlaneWarp(std::vector<ControlPlane> planes, const VolumeGrid& output, PlaneMapOptions options,
    bool repairBlend = true);

  const std::vector<ControlPlane>& Planes() const { return this->Sorted; }
  const std::vector<PlaneMap>& Maps() const { return this->PlaneMaps; }
  const VolumeGrid& Output() const { return this->Grid; }

  /// Slice k's blend: planes a and b, weight t of b, the reference z and dz_ref/dz. Beyond the
  /// outer planes the outer plane's map holds, shifted along z by its displacement.
  struct SliceBlend
  {
    int A = 0, B = 0;
    double T = 0.0, ReferenceZ = 0.0, DzRef = 1.0;
  };
  SliceBlend Blend(int k) const;

  /// The blend between planes A and A + 1 on the output slices between them: the linear blend's
  /// folds, and the repair (PlaneBlend.h) when repairBlend and the blend folds for some t.
  struct PairRepair
  {
    int A = 0;
    int FoldedSlices = 0;     ///< output slices whose linear blend folds
    int FoldingTriangles = 0; ///< overlay triangles whose linear blend folds for some t in (0, 1)
    int RepairedSlices = 0;   ///< slices that take the repaired map (all between the planes)
    int FreeVertices = 0;     ///< the repair region
    int Rings = 0;            ///< rings of neighbours around the folding triangles in it
    double MinDetJAfter = 0.0;
  };
  /// One per pair of neighbouring planes with output slices between them.
  const std::vector<PairRepair>& Repairs() const { return this->PairRepairs; }
  /// The smallest det J of the linear blend over the slices between planes, on the overlays
  /// (infinity when no slice lies strictly between two planes).
  double LinearBlendMinDetJ() const { return this->BlendMinDetJ; }

  /// The reference position of output voxel (i, j, k).
  std::array<double, 3> ReferencePosition(int i, int j, int k) const;

  /// Warps `input` (on grid `in`) onto the output grid: nearest neighbour or trilinear, `outside`
  /// where the reference position leaves the input. `displacement` (3 per voxel: reference
  /// position - output position), if not null, is filled too.
  template <class T>
  WarpReport Warp(const T* input, const VolumeGrid& in, T* output, bool linear, T outside,
    double* displacement = nullptr) const;

private:
  std::vector<ControlPlane> Sorted;
  std::vector<PlaneMap> PlaneMaps;
  /// The samples as separate arrays (the warp's inner loops vectorize over them).
  struct PlaneSamples
  {
    std::vector<double> X, Y, J0, J1, J2, J3;
  };
  std::vector<PlaneSamples> Soa;
  /// Per output slice, the index into RepairedMaps (the slice), or -1; each repaired map holds
  /// only the triangles that touch the repair region (the linear blend holds elsewhere).
  std::vector<int> RepairedIndex;
  std::vector<PlaneMap> RepairedMaps;
  std::vector<PairRepair> PairRepairs;
  double BlendMinDetJ = std::numeric_limits<double>::infinity();
  PlaneGrid InPlane;
  VolumeGrid Grid;

  /// The linear blend between planes a and a + 1 on `slices` checked, and repaired (filling
  /// RepairedMaps) if `repair` and it folds; the linear blend's smallest det J into linearMinDet.
  PairRepair BlendPair(std::size_t a, const std::vector<int>& slices,
    const PlaneMapOptions& options, bool repair, double& linearMinDet);
};

template <class T>
WarpReport PlaneWarp::Warp(const T* input, const VolumeGrid& in, T* output, bool linear, T outside,
  double* displacement) const
{
  const int nx = this->Grid.Dimensions[0], ny = this->Grid.Dimensions[1],
            nz = this->Grid.Dimensions[2];
  const std::size_t slice = std::size_t(nx) * std::size_t(ny);
  const int mx = in.Dimensions[0], my = in.Dimensions[1], mz = in.Dimensions[2];
  const double ix0 = in.Origin[0], iy0 = in.Origin[1];
  const double sx = 1.0 / in.Spacing[0], sy = 1.0 / in.Spacing[1];
  std::vector<double> sliceMin(std::size_t(nz), std::numeric_limits<double>::infinity());
  std::vector<std::size_t> sliceFolded(std::size_t(nz), 0);
  tbb::enumerable_thread_specific<PlaneSamples> buffers;
  tbb::parallel_for(0, nz,
    [&](int k)
    {
      const SliceBlend b = this->Blend(k);
      const PlaneSamples *sa = &this->Soa[std::size_t(b.A)], *sb = &this->Soa[std::size_t(b.B)];
      double t = b.T;
      const int repaired = this->RepairedIndex[std::size_t(k)];
      if (repaired >= 0)
      {
        // The linear blend, overwritten inside the repair region by the repaired map.
        PlaneSamples& local = buffers.local();
        const std::size_t n = sa->X.size();
        for (std::vector<double>* v :
          { &local.X, &local.Y, &local.J0, &local.J1, &local.J2, &local.J3 })
          v->resize(n);
        for (std::size_t p = 0; p < n; ++p)
        {
          local.X[p] = (1.0 - t) * sa->X[p] + t * sb->X[p];
          local.Y[p] = (1.0 - t) * sa->Y[p] + t * sb->Y[p];
          local.J0[p] = (1.0 - t) * sa->J0[p] + t * sb->J0[p];
          local.J1[p] = (1.0 - t) * sa->J1[p] + t * sb->J1[p];
          local.J2[p] = (1.0 - t) * sa->J2[p] + t * sb->J2[p];
          local.J3[p] = (1.0 - t) * sa->J3[p] + t * sb->J3[p];
        }
        SampleInside(this->RepairedMaps[std::size_t(repaired)], this->InPlane,
          [&](std::size_t p, const Point2& r, const std::array<double, 4>& J)
          {
            local.X[p] = r[0];
            local.Y[p] = r[1];
            local.J0[p] = J[0];
            local.J1[p] = J[1];
            local.J2[p] = J[2];
            local.J3[p] = J[3];
          });
        sa = sb = &local;
        t = 0.0;
      }
      const PlaneSamples &pa = *sa, &pb = *sb;
      const double u = 1.0 - t;
      const double fz = (b.ReferenceZ - in.Origin[2]) / in.Spacing[2];
      const double z = this->Grid.Origin[2] + k * this->Grid.Spacing[2];
      T* out = output + std::size_t(k) * slice;
      // The 3D Jacobian is block triangular (z_ref depends on z only): det = dz_ref/dz det J.
      double localMin = std::numeric_limits<double>::infinity();
      std::size_t folded = 0;
      for (std::size_t p = 0; p < slice; ++p)
      {
        const double j0 = u * pa.J0[p] + t * pb.J0[p], j1 = u * pa.J1[p] + t * pb.J1[p];
        const double j2 = u * pa.J2[p] + t * pb.J2[p], j3 = u * pa.J3[p] + t * pb.J3[p];
        const double det = b.DzRef * (j0 * j3 - j1 * j2);
        localMin = std::min(localMin, det);
        folded += det <= 0.0;
      }
      if (displacement)
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i)
          {
            const std::size_t p = std::size_t(j) * nx + i;
            double* d = displacement + 3 * (std::size_t(k) * slice + p);
            d[0] = u * pa.X[p] + t * pb.X[p] - (this->Grid.Origin[0] + i * this->Grid.Spacing[0]);
            d[1] = u * pa.Y[p] + t * pb.Y[p] - (this->Grid.Origin[1] + j * this->Grid.Spacing[1]);
            d[2] = b.ReferenceZ - z;
          }
      if (!linear)
      {
        // Nearest neighbour: index + 1/2, truncated, checked against the box.
        const double gz = fz + 0.5;
        if (!(gz >= 0.0) || gz >= double(mz))
        {
          std::fill(out, out + slice, outside);
        }
        else
        {
          const T* plane = input + std::size_t(gz) * std::size_t(mx) * std::size_t(my);
          for (std::size_t p = 0; p < slice; ++p)
          {
            const double gx = (u * pa.X[p] + t * pb.X[p] - ix0) * sx + 0.5;
            const double gy = (u * pa.Y[p] + t * pb.Y[p] - iy0) * sy + 0.5;
            const bool inside = gx >= 0.0 && gy >= 0.0 && gx < double(mx) && gy < double(my);
            out[p] = inside ? plane[std::size_t(gy) * std::size_t(mx) + std::size_t(gx)] : outside;
          }
        }
      }
      else
        for (std::size_t p = 0; p < slice; ++p)
        {
          const double fx = (u * pa.X[p] + t * pb.X[p] - ix0) * sx;
          const double fy = (u * pa.Y[p] + t * pb.Y[p] - iy0) * sy;
          if (fx < -0.5 || fy < -0.5 || fz < -0.5 || fx > mx - 0.5 || fy > my - 0.5 ||
            fz > mz - 0.5)
          {
            out[p] = outside;
            continue;
          }
          // Trilinear, corners clamped to the image (half a voxel of border holds the edge).
          const double gx = std::clamp(fx, 0.0, double(mx - 1)),
                       gy = std::clamp(fy, 0.0, double(my - 1)),
                       gz = std::clamp(fz, 0.0, double(mz - 1));
          const int x0 = std::min(int(gx), std::max(mx - 2, 0)),
                    y0 = std::min(int(gy), std::max(my - 2, 0)),
                    z0 = std::min(int(gz), std::max(mz - 2, 0));
          const int x1 = std::min(x0 + 1, mx - 1), y1 = std::min(y0 + 1, my - 1),
                    z1 = std::min(z0 + 1, mz - 1);
          const double wx = gx - x0, wy = gy - y0, wz = gz - z0;
          auto at = [&](int a, int bb, int c)
          { return double(input[(std::size_t(c) * my + std::size_t(bb)) * mx + std::size_t(a)]); };
          const double value = (1 - wz) *
              ((1 - wy) * ((1 - wx) * at(x0, y0, z0) + wx * at(x1, y0, z0)) +
                wy * ((1 - wx) * at(x0, y1, z0) + wx * at(x1, y1, z0))) +
            wz *
              ((1 - wy) * ((1 - wx) * at(x0, y0, z1) + wx * at(x1, y0, z1)) +
                wy * ((1 - wx) * at(x0, y1, z1) + wx * at(x1, y1, z1)));
          out[p] = std::is_integral<T>::value ? T(std::lround(value)) : T(value);
        }
      sliceMin[std::size_t(k)] = localMin;
      sliceFolded[std::size_t(k)] = folded;
    });
  WarpReport report;
  for (int k = 0; k < nz; ++k)
  {
    report.MinJacobian3D = std::min(report.MinJacobian3D, sliceMin[std::size_t(k)]);
    report.FoldedVoxels += sliceFolded[std::size_t(k)];
  }
  return report;
}
}
}

#endif

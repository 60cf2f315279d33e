// vtkLabelImageTetrahedralMesher: volumes per material against the voxels, orientation, the
// image's origin and spacing, the size table, bad input.
#include "vtkAssignTissueNames.h"
#include "vtkCGALImageReader.h"
#include "vtkLabelImageTetrahedralMesher.h"
#include "vtkTetrahedralMeshQuality.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMeshQuality.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCellLocator.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTetra.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVariant.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>

namespace
{
/// Two concentric balls (labels 2 inside 1) centred at the origin, radii 15 and 25 mm, 1.5 mm
/// voxels, the image origin off zero.
vtkNew<vtkImageData> Balls()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(40, 40, 40);
  image->SetSpacing(1.5, 1.5, 1.5);
  image->SetOrigin(-29.25, -29.25, -29.25);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* s = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    double x[3];
    image->GetPoint(p, x);
    const double r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    s->SetValue(p, r2 < 15.0 * 15.0 ? 2 : r2 < 25.0 * 25.0 ? 1 : 0);
  }
  return image;
}

std::map<int, double> Volumes(vtkUnstructuredGrid* mesh, double& smallest)
{
  std::map<int, double> v;
  smallest = 1e300;
  auto* material = vtkIntArray::SafeDownCast(mesh->GetCellData()->GetArray("Material"));
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    double p[4][3];
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, n, ids);
    for (int i = 0; i < 4; ++i)
      mesh->GetPoint(ids[i], p[i]);
    // vtkTetra's orientation: positive when the fourth point is on the side of the normal of
    // (p0, p1, p2) by the right-hand rule.
    const double vol = vtkTetra::ComputeVolume(p[0], p[1], p[2], p[3]);
    smallest = std::min(smallest, vol);
    v[material->GetValue(c)] += vol;
  }
  return v;
}
}

TEST(LabelImageTetrahedralMesher, BallsVolumesAndOrientation)
{
  vtkNew<vtkImageData> image = Balls();
  vtkNew<vtkLabelImageTetrahedralMesher> mesher;
  mesher->SetInputData(image);
  // Surface within h / 3 of the interfaces, facets and cells of 2 and 2.7 voxels.
  mesher->SetFacetDistance(0.5);
  mesher->SetFacetSize(3.0);
  mesher->SetDefaultCellSize(4.0);
  mesher->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  ASSERT_GT(mesh->GetNumberOfCells(), 100);
  EXPECT_EQ(mesh->GetCellType(0), VTK_TETRA);
  double smallest;
  const auto volumes = Volumes(mesh, smallest);
  EXPECT_GT(smallest, 0.0) << "every tet positively oriented";
  // Voxel counts times the voxel volume.
  std::map<int, double> voxels;
  auto* s = image->GetPointData()->GetScalars();
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
    if (s->GetTuple1(p) > 0)
      voxels[int(s->GetTuple1(p))] += 1.5 * 1.5 * 1.5;
  for (const auto& [label, volume] : voxels)
  {
    std::cout << "measured: label " << label << " mesh " << volumes.at(label) << " mm^3, voxels "
              << volume << " mm^3\n";
    EXPECT_NEAR(volumes.at(label), volume, 0.03 * volume) << "label " << label;
  }
  double bounds[6];
  mesh->GetBounds(bounds);
  for (int d = 0; d < 3; ++d)
  {
    EXPECT_NEAR(bounds[2 * d], -25.0, 1.5);
    EXPECT_NEAR(bounds[2 * d + 1], 25.0, 1.5);
  }
  vtkNew<vtkMeshQuality> quality;
  quality->SetInputData(mesh);
  quality->SetTetQualityMeasureToMinAngle();
  quality->Update();
  double range[2];
  quality->GetOutput()->GetCellData()->GetArray("Quality")->GetRange(range);
  std::cout << "measured: min dihedral (vtkMeshQuality) " << range[0] << " deg\n";
  EXPECT_GE(range[0], 10.0);
}

TEST(LabelImageTetrahedralMesher, SizeTableRefinesOneMaterial)
{
  vtkNew<vtkImageData> image = Balls();
  vtkNew<vtkTable> table;
  vtkNew<vtkIntArray> label;
  label->SetName("Label");
  vtkNew<vtkDoubleArray> size;
  size->SetName("CellSize");
  label->InsertNextValue(1);
  size->InsertNextValue(12.0);
  label->InsertNextValue(2);
  size->InsertNextValue(2.5);
  table->AddColumn(label);
  table->AddColumn(size);
  vtkNew<vtkLabelImageTetrahedralMesher> mesher;
  mesher->SetInputData(0, image);
  mesher->SetInputData(1, table);
  mesher->Update();
  auto* material =
    vtkIntArray::SafeDownCast(mesher->GetOutput()->GetCellData()->GetArray("Material"));
  int inner = 0, outer = 0;
  for (vtkIdType c = 0; c < material->GetNumberOfTuples(); ++c)
    (material->GetValue(c) == 2 ? inner : outer)++;
  std::cout << "measured: inner ball (size 2.5) " << inner << " tets, shell (size 12) " << outer
            << " tets\n";
  // The inner ball is a fifth of the volume but finely meshed.
  EXPECT_GT(inner, outer);
}

TEST(LabelImageTetrahedralMesher, BadInputIsAnError)
{
  vtkNew<vtkLabelImageTetrahedralMesher> mesher;
  vtkNew<vtkImageData> empty;
  mesher->SetInputData(empty);
  EXPECT_EQ(mesher->GetExecutive()->Update(), 0);

  vtkNew<vtkImageData> background = Balls();
  background->GetPointData()->GetScalars()->Fill(0);
  mesher->SetInputData(background);
  EXPECT_EQ(mesher->GetExecutive()->Update(), 0);

  vtkNew<vtkImageData> fractional = Balls();
  vtkNew<vtkFloatArray> f;
  f->SetName("labels");
  f->SetNumberOfTuples(fractional->GetNumberOfPoints());
  f->Fill(1.5);
  fractional->GetPointData()->SetScalars(f);
  mesher->SetInputData(fractional);
  EXPECT_EQ(mesher->GetExecutive()->Update(), 0);

  vtkNew<vtkImageData> image = Balls();
  vtkNew<vtkTable> table; // label 2 missing
  vtkNew<vtkIntArray> label;
  label->SetName("Label");
  label->InsertNextValue(1);
  vtkNew<vtkDoubleArray> size;
  size->SetName("CellSize");
  size->InsertNextValue(5.0);
  table->AddColumn(label);
  table->AddColumn(size);
  mesher->SetInputData(0, image);
  mesher->SetInputData(1, table);
  EXPECT_EQ(mesher->GetExecutive()->Update(), 0);
}

TEST(TetrahedralMeshQuality, KnownAnswersAndPerMaterialReport)
{
  // A regular tet (dihedral 70.53 deg everywhere, radius ratio 1) of material 1 and the
  // corner tet (54.74..90 deg) of material 2, inverted.
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  for (const auto& p : { std::array<double, 3>{ 1, 1, 1 }, { 1, -1, -1 }, { -1, 1, -1 },
         { -1, -1, 1 }, { 5, 0, 0 }, { 6, 0, 0 }, { 5, 1, 0 }, { 5, 0, 1 } })
    points->InsertNextPoint(p.data());
  grid->SetPoints(points);
  const vtkIdType regular[4] = { 0, 2, 1, 3 }, corner[4] = { 4, 6, 5, 7 }; // +, -
  grid->InsertNextCell(VTK_TETRA, 4, regular);
  grid->InsertNextCell(VTK_TETRA, 4, corner);
  vtkNew<vtkIntArray> material;
  material->SetName("Material");
  material->InsertNextValue(1);
  material->InsertNextValue(2);
  grid->GetCellData()->AddArray(material);
  vtkNew<vtkTetrahedralMeshQuality> quality;
  quality->SetInputData(grid);
  quality->Update();
  auto* out = vtkUnstructuredGrid::SafeDownCast(quality->GetOutputDataObject(0));
  vtkDataArray* minAngle = out->GetCellData()->GetArray("MinDihedralAngle");
  vtkDataArray* maxAngle = out->GetCellData()->GetArray("MaxDihedralAngle");
  vtkDataArray* ratio = out->GetCellData()->GetArray("RadiusRatio");
  EXPECT_NEAR(minAngle->GetTuple1(0), 70.5288, 1e-3);
  EXPECT_NEAR(maxAngle->GetTuple1(0), 70.5288, 1e-3);
  EXPECT_NEAR(ratio->GetTuple1(0), 1.0, 1e-9);
  EXPECT_NEAR(minAngle->GetTuple1(1), 54.7356, 1e-3);
  EXPECT_NEAR(maxAngle->GetTuple1(1), 90.0, 1e-9);
  auto* summary = vtkTable::SafeDownCast(quality->GetOutputDataObject(1));
  ASSERT_EQ(summary->GetNumberOfRows(), 2);
  EXPECT_EQ(summary->GetValueByName(0, "Inverted").ToInt(), 0);
  EXPECT_EQ(summary->GetValueByName(1, "Inverted").ToInt(), 1);
  auto* histogram = vtkTable::SafeDownCast(quality->GetOutputDataObject(2));
  EXPECT_EQ(histogram->GetNumberOfRows(), 36);
  EXPECT_EQ(histogram->GetValueByName(14, "Material_1").ToInt(), 1); // 70.5 in [70, 75)
  EXPECT_EQ(histogram->GetValueByName(10, "Material_2").ToInt(), 1); // 54.7 in [50, 55)
  EXPECT_EQ(histogram->GetValueByName(14, "All").ToInt(), 1);
  EXPECT_EQ(histogram->GetValueByName(14, "MaxDihedral_Material_1").ToInt(), 1);
  EXPECT_EQ(histogram->GetValueByName(18, "MaxDihedral_Material_2").ToInt(), 1); // 90 in [90, 95)
  EXPECT_EQ(histogram->GetValueByName(14, "MaxDihedral_All").ToInt(), 1);
  // The corner tet: smallest 54.7 deg, none under 15 or over 165; its radius ratio
  // R / (3 r) = (sqrt(3) / 2) / (3 / (3 + sqrt(3))) = 1.366.
  EXPECT_NEAR(ratio->GetTuple1(1), std::sqrt(3.0) / 2.0 * (3.0 + std::sqrt(3.0)) / 3.0, 1e-9);
  EXPECT_EQ(summary->GetValueByName(1, "TetsUnder15Deg").ToInt(), 0);
  EXPECT_EQ(summary->GetValueByName(1, "TetsOver165Deg").ToInt(), 0);
  // Two separate tets: 8 boundary faces, conformal.
  EXPECT_EQ(summary->GetFieldData()->GetArray("BoundaryFaces")->GetTuple1(0), 8.0);
  EXPECT_EQ(summary->GetFieldData()->GetArray("Conformal")->GetTuple1(0), 1.0);

  vtkNew<vtkUnstructuredGrid> empty;
  quality->SetInputData(empty);
  EXPECT_EQ(quality->GetExecutive()->Update(), 0);
}

TEST(CGALImageReader, ReadsTheLiver)
{
  vtkNew<vtkCGALImageReader> reader;
  reader->SetFileName(PAMTK_TEST_DATA_DIR "/images/liver.inr.gz");
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 438);
  EXPECT_EQ(dims[1], 353);
  EXPECT_EQ(dims[2], 165);
  EXPECT_NEAR(image->GetSpacing()[2], 1.33333, 1e-4);
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);
  EXPECT_EQ(range[1], 255.0);
  reader->Modified(); // a second read gives the same image
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 438 * 353 * 165);
  reader->SetFileName("/nonexistent.inr");
  EXPECT_EQ(reader->GetExecutive()->Update(), 0);
}

namespace
{
/// Surfaces keyed by the (smaller, larger) labels they separate (0: outside).
using Pair = std::pair<int, int>;
struct Surfaces
{
  std::map<Pair, vtkSmartPointer<vtkPolyData>> Polys;
  vtkPolyData* Get(const Pair& key)
  {
    auto& pd = this->Polys[key];
    if (!pd)
    {
      pd = vtkSmartPointer<vtkPolyData>::New();
      vtkNew<vtkPoints> points;
      points->SetDataTypeToDouble();
      vtkNew<vtkCellArray> cells;
      pd->SetPoints(points);
      pd->SetPolys(cells);
    }
    return pd;
  }
};

/// The mesh's material interfaces: faces of one tet only, or of two tets of different materials.
Surfaces MeshInterfaces(vtkUnstructuredGrid* mesh)
{
  vtkDataArray* material = mesh->GetCellData()->GetArray("Material");
  std::map<std::array<vtkIdType, 3>, std::vector<int>> faces;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType npts;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, npts, ids);
    for (int skip = 0; skip < 4; ++skip)
    {
      std::array<vtkIdType, 3> f;
      for (int i = 0, m = 0; i < 4; ++i)
        if (i != skip)
          f[m++] = ids[i];
      std::sort(f.begin(), f.end());
      faces[f].push_back(int(material->GetTuple1(c)));
    }
  }
  Surfaces out;
  for (const auto& [f, m] : faces)
  {
    const int a = m[0], b = m.size() > 1 ? m[1] : 0;
    if (a == b)
      continue;
    vtkPolyData* pd = out.Get({ std::min(a, b), std::max(a, b) });
    vtkIdType tri[3];
    for (int i = 0; i < 3; ++i)
      tri[i] = pd->GetPoints()->InsertNextPoint(mesh->GetPoint(f[i]));
    pd->GetPolys()->InsertNextCell(3, tri);
  }
  return out;
}

/// The size (in voxels) of each voxel's 6-connected component of equal labels.
std::vector<vtkIdType> ComponentSizes(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* labels = image->GetPointData()->GetScalars();
  const vtkIdType n = image->GetNumberOfPoints();
  std::vector<vtkIdType> component(n, -1), sizes;
  std::vector<vtkIdType> stack;
  for (vtkIdType seed = 0; seed < n; ++seed)
  {
    if (component[seed] >= 0)
      continue;
    const double l = labels->GetTuple1(seed);
    const vtkIdType id = vtkIdType(sizes.size());
    sizes.push_back(0);
    stack.assign(1, seed);
    component[seed] = id;
    while (!stack.empty())
    {
      const vtkIdType p = stack.back();
      stack.pop_back();
      ++sizes[id];
      const int i = int(p % dims[0]), j = int((p / dims[0]) % dims[1]),
                k = int(p / (vtkIdType(dims[0]) * dims[1]));
      const int nb[6][3] = { { i - 1, j, k }, { i + 1, j, k }, { i, j - 1, k }, { i, j + 1, k },
        { i, j, k - 1 }, { i, j, k + 1 } };
      for (const auto& q : nb)
      {
        if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= dims[0] || q[1] >= dims[1] ||
          q[2] >= dims[2])
          continue;
        const vtkIdType r = q[0] + dims[0] * (q[1] + vtkIdType(dims[1]) * q[2]);
        if (component[r] < 0 && labels->GetTuple1(r) == l)
        {
          component[r] = id;
          stack.push_back(r);
        }
      }
    }
  }
  std::vector<vtkIdType> size(n);
  for (vtkIdType p = 0; p < n; ++p)
    size[p] = sizes[component[p]];
  return size;
}

/// The voxel interfaces: a quad on the face between two face-adjacent voxels of different
/// labels (outside the image counts as label 0), skipping the faces of components smaller than
/// minimumComponent voxels on either side.
Surfaces VoxelInterfaces(vtkImageData* image, vtkIdType minimumComponent, bool skipThin)
{
  const std::vector<vtkIdType> componentSize = ComponentSizes(image);
  int dims[3];
  image->GetDimensions(dims);
  const double* h = image->GetSpacing();
  vtkDataArray* labels = image->GetPointData()->GetScalars();
  auto inside = [&](int i, int j, int k)
  { return i >= 0 && j >= 0 && k >= 0 && i < dims[0] && j < dims[1] && k < dims[2]; };
  auto index = [&](int i, int j, int k) { return i + dims[0] * (j + vtkIdType(dims[1]) * k); };
  auto label = [&](int i, int j, int k)
  { return inside(i, j, k) ? int(labels->GetTuple1(index(i, j, k))) : 0; };
  // A voxel of a one-voxel-thin feature (an isolated voxel, a one-voxel crack or spike): both
  // of its neighbours along some axis carry another label. Below any mesh's resolution.
  auto thin = [&](int i, int j, int k)
  {
    const int l = label(i, j, k);
    return (label(i - 1, j, k) != l && label(i + 1, j, k) != l) ||
      (label(i, j - 1, k) != l && label(i, j + 1, k) != l) ||
      (label(i, j, k - 1) != l && label(i, j, k + 1) != l);
  };
  auto small = [&](int i, int j, int k)
  {
    return inside(i, j, k) &&
      (componentSize[index(i, j, k)] < minimumComponent || (skipThin && thin(i, j, k)));
  };
  Surfaces out;
  for (int k = -1; k < dims[2]; ++k)
    for (int j = -1; j < dims[1]; ++j)
      for (int i = -1; i < dims[0]; ++i)
      {
        const int here = label(i, j, k);
        const int next[3] = { label(i + 1, j, k), label(i, j + 1, k), label(i, j, k + 1) };
        for (int d = 0; d < 3; ++d)
        {
          if (here == next[d] || small(i, j, k) || small(i + (d == 0), j + (d == 1), k + (d == 2)))
            continue;
          // The face between voxel (i, j, k) and its +d neighbour.
          double centre[3] = { image->GetOrigin()[0] + i * h[0], image->GetOrigin()[1] + j * h[1],
            image->GetOrigin()[2] + k * h[2] };
          centre[d] += 0.5 * h[d];
          const int u = (d + 1) % 3, v = (d + 2) % 3;
          vtkPolyData* pd = out.Get({ std::min(here, next[d]), std::max(here, next[d]) });
          vtkIdType quad[4];
          for (int c = 0; c < 4; ++c)
          {
            double x[3] = { centre[0], centre[1], centre[2] };
            x[u] += (c == 1 || c == 2 ? 0.5 : -0.5) * h[u];
            x[v] += (c >= 2 ? 0.5 : -0.5) * h[v];
            quad[c] = pd->GetPoints()->InsertNextPoint(x);
          }
          pd->GetPolys()->InsertNextCell(4, quad);
        }
      }
  return out;
}

/// The largest distance from the vertices and centroids of `from`'s cells to `to`.
double OneSidedHausdorff(vtkPolyData* from, vtkPolyData* to)
{
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(to);
  locator->BuildLocator();
  double worst = 0.0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < from->GetNumberOfCells(); ++c)
  {
    from->GetCellPoints(c, ids);
    double centroid[3] = { 0.0, 0.0, 0.0 };
    auto probe = [&](const double x[3])
    {
      double closest[3], d2;
      vtkIdType cell;
      int sub;
      locator->FindClosestPoint(x, closest, cell, sub, d2);
      worst = std::max(worst, std::sqrt(d2));
    };
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      double x[3];
      from->GetPoint(ids->GetId(i), x);
      probe(x);
      for (int d = 0; d < 3; ++d)
        centroid[d] += x[d] / ids->GetNumberOfIds();
    }
    probe(centroid);
  }
  return worst;
}

/// All the surfaces as one polydata.
vtkSmartPointer<vtkPolyData> Union(const Surfaces& surfaces)
{
  auto all = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIdList> ids;
  for (const auto& entry : surfaces.Polys)
  {
    vtkPolyData* pd = entry.second;
    const vtkIdType offset = points->GetNumberOfPoints();
    for (vtkIdType p = 0; p < pd->GetNumberOfPoints(); ++p)
      points->InsertNextPoint(pd->GetPoint(p));
    for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
    {
      pd->GetCellPoints(c, ids);
      for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
        ids->SetId(i, ids->GetId(i) + offset);
      cells->InsertNextCell(ids);
    }
  }
  all->SetPoints(points);
  all->SetPolys(cells);
  return all;
}
}

TEST(LabelImageTetrahedralMesher, LiverBoundaryWithinOneAndAHalfVoxels)
{
  // The test: the mesh's boundary (all its material interfaces) within 1.5 voxels of
  // the label interfaces of CGAL's liver (the faces between differently labeled voxels), both
  // ways (Hausdorff); the voxel is the largest spacing (1.33 mm across the slices). Every mesh
  // face is near a voxel face; every voxel face is near a mesh face except those of features
  // below any mesh's resolution, which no mesher reproduces and this segmentation has: voxels
  // of one-voxel-thin features (isolated voxels, one-voxel cracks between the liver and its
  // vessels, one-voxel spikes; with them the measured distance is 2 voxels even with 1.5 mm
  // facets) and components under 27 voxels. Each interface (pair of labels) and their union.
  vtkNew<vtkCGALImageReader> reader;
  reader->SetFileName(PAMTK_TEST_DATA_DIR "/images/liver.inr.gz");
  vtkNew<vtkLabelImageTetrahedralMesher> mesher;
  mesher->SetInputConnection(reader->GetOutputPort());
  mesher->SetDefaultCellSize(6.0);
  // Facets of 1.5 mm, 0.3 mm from the labels (with 2 mm / 0.5 mm a two-voxel channel of
  // background inside the vessels is 2.5 voxels from the mesh; with 4 mm / 1 mm 3.9).
  mesher->SetFacetSize(1.5);
  mesher->SetFacetDistance(0.3);
  mesher->PerturbOff(); // interfaces are checked, not angles: no wall-clock limit needed
  ASSERT_TRUE(mesher->GetExecutive()->Update());
  vtkImageData* image = reader->GetOutput();
  const double voxel = *std::max_element(image->GetSpacing(), image->GetSpacing() + 3);
  Surfaces mesh = MeshInterfaces(mesher->GetOutput());
  Surfaces all = VoxelInterfaces(image, 0, false);
  Surfaces resolved = VoxelInterfaces(image, 27, true);
  for (auto& [pair, voxelSurface] : resolved.Polys)
  {
    if (!mesh.Polys.count(pair))
    {
      ADD_FAILURE() << "no mesh interface between labels " << pair.first << " and " << pair.second
                    << " (" << voxelSurface->GetNumberOfCells() << " voxel faces)";
      continue;
    }
    const double toVoxels = OneSidedHausdorff(mesh.Polys[pair], all.Polys[pair]);
    const double toMesh = OneSidedHausdorff(voxelSurface, mesh.Polys[pair]);
    std::cout << "measured: interface " << pair.first << "|" << pair.second << ": "
              << mesh.Polys[pair]->GetNumberOfCells() << " mesh faces, Hausdorff mesh->voxels "
              << toVoxels / voxel << ", voxels->mesh " << toMesh / voxel << " voxels\n";
    EXPECT_LE(toVoxels, 1.5 * voxel) << pair.first << "|" << pair.second;
    EXPECT_LE(toMesh, 1.5 * voxel) << pair.first << "|" << pair.second;
  }
  const auto meshAll = Union(mesh), voxelsAll = Union(all), voxelsResolved = Union(resolved);
  const double toVoxels = OneSidedHausdorff(meshAll, voxelsAll);
  const double toMesh = OneSidedHausdorff(voxelsResolved, meshAll);
  std::cout << "measured: liver boundary Hausdorff mesh->voxels " << toVoxels / voxel
            << " voxels, voxels->mesh " << toMesh / voxel << " voxels ("
            << voxelsResolved->GetNumberOfCells() << " of " << voxelsAll->GetNumberOfCells()
            << " voxel faces resolved); with every voxel face "
            << OneSidedHausdorff(voxelsAll, meshAll) / voxel << "\n";
  EXPECT_LE(toVoxels, 1.5 * voxel);
  EXPECT_LE(toMesh, 1.5 * voxel);
}

namespace
{
vtkNew<vtkTable> TissueTable(const std::vector<std::pair<double, std::string>>& rows,
  const char* labelName = "Label", const char* tissueName = "Tissue")
{
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> label;
  vtkNew<vtkStringArray> tissue;
  label->SetName(labelName);
  tissue->SetName(tissueName);
  for (const auto& [l, name] : rows)
  {
    label->InsertNextValue(l);
    tissue->InsertNextValue(name);
  }
  table->AddColumn(label);
  table->AddColumn(tissue);
  return table;
}
}

TEST(AssignTissueNames, NamesEveryLabelFromTheTable)
{
  vtkNew<vtkImageData> image = Balls(); // labels 0, 1, 2
  vtkNew<vtkAssignTissueNames> names;
  names->SetInputData(image);
  names->SetInputData(
    1, TissueTable({ { 2, "Muscle" }, { 1, "Fat (Not Infiltrated)" }, { 5, "Liver" } }));
  ASSERT_TRUE(names->GetExecutive()->Update());
  auto* tissues = vtkStringArray::SafeDownCast(
    names->GetOutput()->GetFieldData()->GetAbstractArray("TissueNames"));
  ASSERT_NE(tissues, nullptr);
  ASSERT_EQ(tissues->GetNumberOfValues(), 6); // up to the largest label named
  EXPECT_EQ(tissues->GetValue(0), "Background");
  EXPECT_EQ(tissues->GetValue(1), "Fat (Not Infiltrated)");
  EXPECT_EQ(tissues->GetValue(2), "Muscle");
  EXPECT_EQ(tissues->GetValue(3), "");
  EXPECT_EQ(tissues->GetValue(5), "Liver");
  EXPECT_EQ(names->GetOutput()->GetNumberOfPoints(), image->GetNumberOfPoints());

  // Without the column names (e.g. a CSV without header): the first column and the first
  // string column.
  names->SetInputData(1, TissueTable({ { 1, "Fat" }, { 2, "Blood" } }, "Field 0", "Field 1"));
  ASSERT_TRUE(names->GetExecutive()->Update());
  tissues = vtkStringArray::SafeDownCast(
    names->GetOutput()->GetFieldData()->GetAbstractArray("TissueNames"));
  EXPECT_EQ(tissues->GetValue(2), "Blood");

  // The names reach the mesh.
  vtkNew<vtkLabelImageTetrahedralMesher> mesher;
  mesher->SetInputConnection(names->GetOutputPort());
  mesher->SetDefaultCellSize(6.0);
  ASSERT_TRUE(mesher->GetExecutive()->Update());
  EXPECT_NE(mesher->GetOutput()->GetFieldData()->GetAbstractArray("TissueNames"), nullptr);
}

TEST(AssignTissueNames, BadTablesAreAnError)
{
  vtkNew<vtkImageData> image = Balls();
  vtkNew<vtkAssignTissueNames> names;
  names->SetInputData(image);
  names->SetInputData(1, TissueTable({ { 1, "Fat" } })); // label 2 has no row
  EXPECT_EQ(names->GetExecutive()->Update(), 0);
  names->SetInputData(1, TissueTable({ { 1, "Fat" }, { 2, "Blood" }, { 2, "Muscle" } }));
  EXPECT_EQ(names->GetExecutive()->Update(), 0); // two rows for label 2
  names->SetInputData(1, TissueTable({ { 1.5, "Fat" }, { 2, "Blood" } }));
  EXPECT_EQ(names->GetExecutive()->Update(), 0); // not an integer
  names->SetInputData(1, TissueTable({ { 1, "Fat" }, { 300, "Blood" } }));
  EXPECT_EQ(names->GetExecutive()->Update(), 0); // outside 0..255
  vtkNew<vtkTable> numbersOnly;
  vtkNew<vtkIntArray> column;
  column->SetName("Label");
  column->InsertNextValue(1);
  numbersOnly->AddColumn(column);
  names->SetInputData(1, numbersOnly);
  EXPECT_EQ(names->GetExecutive()->Update(), 0); // no tissue column
  vtkNew<vtkImageData> empty;
  names->SetInputData(0, empty);
  names->SetInputData(1, TissueTable({ { 1, "Fat" } }));
  EXPECT_EQ(names->GetExecutive()->Update(), 0);
}

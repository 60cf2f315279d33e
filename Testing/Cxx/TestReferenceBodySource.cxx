// vtkReferenceBodySource: the labels, their names in Gabriel et al.'s table, plausible volumes
// (ICRP 89 reference adult male), landmarks in the body, scaling with height and girth, errors.
#include "vtkReferenceBodySource.h"

#include "vtkLabelImageTetrahedralMesher.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageConnectivityFilter.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTetra.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

namespace
{
std::map<std::string, double> VolumesByName(vtkImageData* image) // [mL]
{
  auto* names =
    vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("TissueNames"));
  std::map<int, long> counts;
  vtkDataArray* labels = image->GetPointData()->GetScalars();
  for (vtkIdType p = 0; p < labels->GetNumberOfTuples(); ++p)
    counts[int(labels->GetTuple1(p))]++;
  const double* s = image->GetSpacing();
  std::map<std::string, double> v;
  for (auto [label, n] : counts)
    if (label > 0)
      v[names->GetValue(label)] = n * s[0] * s[1] * s[2] * 1e-3;
  return v;
}
}

TEST(ReferenceBodySource, LabelsNamesAndVolumes)
{
  vtkNew<vtkReferenceBodySource> source;
  source->Update();
  vtkImageData* image = source->GetOutput();
  ASSERT_NE(image->GetPointData()->GetScalars(), nullptr);
  EXPECT_STREQ(image->GetPointData()->GetScalars()->GetName(), "Tissue");
  EXPECT_EQ(image->GetSpacing()[0], 2.0);
  auto* names =
    vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("TissueNames"));
  ASSERT_NE(names, nullptr);
  ASSERT_EQ(names->GetNumberOfValues(), 19);

  // Every name is a tissue of the shipped Gabriel et al. 1996 table.
  std::ifstream table(PAMTK_SOURCE_DIR "/Filters/Bioimpedance/Data/gabriel1996_colecole.tsv");
  ASSERT_TRUE(table.good());
  std::set<std::string> tissues;
  std::string line;
  while (std::getline(table, line))
    if (!line.empty() && line[0] != '#')
      tissues.insert(line.substr(0, line.find('\t')));
  for (vtkIdType l = 1; l < names->GetNumberOfValues(); ++l)
    EXPECT_TRUE(tissues.count(names->GetValue(l))) << names->GetValue(l) << " not in the table";

  // Every label is present, with a volume in the range of an adult's (ICRP Publication 89
  // reference male, 176 cm, 73 kg: whole body ~70 L, brain 1.45 kg, liver 1.8 kg, kidneys
  // 0.31 kg, spleen 0.15 kg, heart 0.33 kg; the ranges are wide: the body is schematic).
  const auto v = VolumesByName(image);
  EXPECT_EQ(v.size(), 18u);
  double total = 0.0;
  for (const auto& [name, mL] : v)
  {
    std::cout << "measured: " << name << " " << mL << " mL\n";
    total += mL;
  }
  std::cout << "measured: whole body " << total << " mL\n";
  EXPECT_GT(total, 55000.0);
  EXPECT_LT(total, 85000.0);
  const double brain = v.at("Brain (Grey Matter)") + v.at("Brain (White Matter)");
  EXPECT_GT(brain, 1000.0);
  EXPECT_LT(brain, 2000.0);
  EXPECT_GT(v.at("Liver"), 1000.0);
  EXPECT_LT(v.at("Liver"), 2500.0);
  EXPECT_GT(v.at("Kidney"), 150.0);
  EXPECT_LT(v.at("Kidney"), 600.0);
  EXPECT_GT(v.at("Lung (Inflated)"), 2500.0);
  EXPECT_LT(v.at("Lung (Inflated)"), 7000.0);
  EXPECT_GT(v.at("Fat (Not Infiltrated)"), 0.1 * total);
  EXPECT_GT(v.at("Muscle"), 0.3 * total);

  // Landmarks lie in tissue; the right hand is on the right (x < 0, LPS), the vertex on top.
  auto* landmarks = vtkPolyData::SafeDownCast(source->GetOutputDataObject(1));
  ASSERT_NE(landmarks, nullptr);
  auto* which = vtkStringArray::SafeDownCast(landmarks->GetPointData()->GetAbstractArray("Name"));
  ASSERT_NE(which, nullptr);
  std::map<std::string, vtkIdType> id;
  for (vtkIdType p = 0; p < landmarks->GetNumberOfPoints(); ++p)
    id[which->GetValue(p)] = p;
  for (const char* name : { "RightHand", "LeftHand", "RightFoot", "LeftFoot", "Vertex", "Navel" })
    ASSERT_TRUE(id.count(name)) << name;
  double hand[3], foot[3];
  landmarks->GetPoint(id["RightHand"], hand);
  landmarks->GetPoint(id["RightFoot"], foot);
  EXPECT_LT(hand[0], 0.0);
  EXPECT_LT(foot[2], 100.0);
  // The electrode landmarks are on the surface: tissue and background within 2 voxels.
  for (const char* name : { "RightHandDorsum", "RightWristDorsum", "RightFootDorsum",
         "RightAnkleFront", "LeftHandDorsum", "LeftFootDorsum" })
  {
    ASSERT_TRUE(id.count(name)) << name;
    double x[3];
    landmarks->GetPoint(id[name], x);
    bool tissue = false, air = false;
    for (int dz = -2; dz <= 2; ++dz)
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx)
        {
          double q[3] = { x[0] + 2.0 * dx, x[1] + 2.0 * dy, x[2] + 2.0 * dz };
          const vtkIdType v = image->FindPoint(q);
          if (v >= 0)
            (image->GetPointData()->GetScalars()->GetTuple1(v) > 0 ? tissue : air) = true;
        }
    EXPECT_TRUE(tissue && air) << name << " is not on the surface";
  }
  for (const char* name : { "RightHand", "RightFoot" })
  {
    double x[3];
    landmarks->GetPoint(id[name], x);
    const vtkIdType voxel = image->FindPoint(x);
    ASSERT_GE(voxel, 0);
    EXPECT_GT(image->GetPointData()->GetScalars()->GetTuple1(voxel), 0.0) << name;
  }
}

TEST(ReferenceBodySource, OneConnectedBody)
{
  // Current must flow from a hand to a foot: the tissue voxels form one face-connected piece
  // (the arms hang from the shoulders, not beside the trunk).
  vtkNew<vtkReferenceBodySource> source;
  source->SetSpacing(4.0);
  vtkNew<vtkImageConnectivityFilter> pieces;
  pieces->SetInputConnection(source->GetOutputPort());
  pieces->SetScalarRange(1, 255);
  pieces->SetExtractionModeToAllRegions();
  pieces->Update();
  std::cout << "measured: " << pieces->GetNumberOfExtractedRegions()
            << " connected piece(s) of tissue at 4 mm\n";
  EXPECT_EQ(pieces->GetNumberOfExtractedRegions(), 1);
}

TEST(ReferenceBodySource, MeshedAtTwoMillimetresEveryMaterialKeepsItsVolume)
{
  // The test: the default body (2 mm voxels) through the mesher, every material within
  // 3% of its voxel volume. Facets 1 mm from the labels (half a voxel) for the layers two
  // voxels thick (cortical bone, marrow); the vessels' surfaces finer still through the size
  // table (facets 2 mm, 0.5 mm from the labels), as the paper sized its vessels.
  vtkNew<vtkReferenceBodySource> source;
  vtkNew<vtkTable> sizes;
  vtkNew<vtkIntArray> label;
  vtkNew<vtkDoubleArray> cell, facet, distance;
  label->SetName("Label");
  cell->SetName("CellSize");
  facet->SetName("FacetSize");
  distance->SetName("FacetDistance");
  for (int l = 1; l < 19; ++l)
  {
    label->InsertNextValue(l);
    cell->InsertNextValue(8.0);
    facet->InsertNextValue(l == 10 ? 2.0 : 0.0); // 10: Blood; 0: the global criteria
    distance->InsertNextValue(l == 10 ? 0.5 : 0.0);
  }
  sizes->AddColumn(label);
  sizes->AddColumn(cell);
  sizes->AddColumn(facet);
  sizes->AddColumn(distance);
  vtkNew<vtkLabelImageTetrahedralMesher> mesher;
  mesher->SetInputConnection(source->GetOutputPort());
  mesher->SetInputData(1, sizes);
  mesher->SetFacetDistance(1.0);
  mesher->PerturbOff(); // volumes are checked, not angles: no wall-clock limit needed
  ASSERT_TRUE(mesher->GetExecutive()->Update());
  source->Update();
  vtkImageData* image = source->GetOutput();
  std::map<int, double> voxels, meshed;
  vtkDataArray* labels = image->GetPointData()->GetScalars();
  for (vtkIdType p = 0; p < labels->GetNumberOfTuples(); ++p)
    if (labels->GetTuple1(p) > 0)
      voxels[int(labels->GetTuple1(p))] += 8.0;
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  vtkDataArray* material = mesh->GetCellData()->GetArray("Material");
  ASSERT_NE(material, nullptr);
  vtkIdType inverted = 0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    double x[4][3];
    vtkIdType npts;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, npts, ids);
    for (int i = 0; i < 4; ++i)
      mesh->GetPoint(ids[i], x[i]);
    const double v = vtkTetra::ComputeVolume(x[0], x[1], x[2], x[3]);
    inverted += v <= 0.0;
    meshed[int(material->GetTuple1(c))] += std::abs(v);
  }
  auto* names =
    vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("TissueNames"));
  std::cout << "measured: body mesh " << mesh->GetNumberOfPoints() << " points, "
            << mesh->GetNumberOfCells() << " tets, " << meshed.size() << " materials\n";
  EXPECT_EQ(inverted, 0);
  EXPECT_GE(meshed.size(), 15u);
  for (const auto& [l, v] : voxels)
  {
    const double error = meshed[l] / v - 1.0;
    std::cout << "  " << l << " " << names->GetValue(l) << ": " << 100.0 * error << "%\n";
    EXPECT_LE(std::abs(error), 0.03) << names->GetValue(l);
  }
}

TEST(ReferenceBodySource, HeightAndGirthScale)
{
  vtkNew<vtkReferenceBodySource> source;
  source->SetSpacing(4.0);
  source->Update();
  auto whole = [](vtkImageData* image)
  {
    double total = 0.0;
    for (const auto& [name, mL] : VolumesByName(image))
      total += mL;
    return total;
  };
  const double base = whole(source->GetOutput());
  double bounds[6];
  source->SetHeight(1600.0);
  source->SetGirthScale(1.2);
  source->Update();
  source->GetOutput()->GetBounds(bounds);
  EXPECT_NEAR(bounds[5] - bounds[4], 1600.0 + 4 * 4.0, 4.0);
  // Widths are fractions of the stature times GirthScale, so volumes scale as H^3 G^2:
  // (1600 / 1750)^3 1.2^2 = 1.100.
  const double scaled = whole(source->GetOutput());
  std::cout << "measured: body volume ratio " << scaled / base << " (H^3 G^2 = 1.100)\n";
  EXPECT_NEAR(scaled / base, 1.100, 0.03);
}

TEST(ReferenceBodySource, BadSettingsAreAnError)
{
  vtkNew<vtkReferenceBodySource> source;
  source->SetSpacing(0.0);
  EXPECT_EQ(source->GetExecutive()->Update(), 0);
  source->SetSpacing(200.0);
  EXPECT_EQ(source->GetExecutive()->Update(), 0);
  source->SetSpacing(2.0);
  source->SetHeight(-1.0);
  EXPECT_EQ(source->GetExecutive()->Update(), 0);
}

// vtkVesselSegmentation on VMTK's carotid image with seeds in the common, internal and external
// carotid: the surface within 1 voxel (mean symmetric distance) of VMTK's level-set surface, and
// the same three branches (its Voronoi centerlines give VMTK's graph); bad input.
#include "vtkCenterlineGraphBuilder.h"
#include "vtkVesselSegmentation.h"
#include "vtkVoronoiCenterlines.h"

#include "vtkCellLocator.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkMassProperties.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataReader.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <string>

namespace
{
const std::string Data = PAMTK_TEST_DATA_DIR;

/// Mean distance from the points of a to the surface b.
double MeanDistance(vtkPolyData* a, vtkPolyData* b)
{
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(b);
  locator->BuildLocator();
  double sum = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], closest[3], d2;
    vtkIdType cell;
    int sub;
    a->GetPoint(i, p);
    locator->FindClosestPoint(p, closest, cell, sub, d2);
    sum += std::sqrt(d2);
  }
  return sum / a->GetNumberOfPoints();
}

/// The carotid image in VMTK's frame (RAS: the MetaImage's direction diag(-1, -1, 1) read as
/// identity with the origin's x and y negated).
vtkSmartPointer<vtkImageData> CarotidImage()
{
  vtkNew<vtkMetaImageReader> reader;
  reader->SetFileName(PAMTK_SOURCE_DIR "/Wrapping/Python/pamtk/data/carotid.mha");
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->ShallowCopy(reader->GetOutput());
  const double* o = reader->GetOutput()->GetOrigin();
  image->SetOrigin(-o[0], -o[1], o[2]);
  return image;
}
}

TEST(VesselSegmentation, CarotidMatchesVmtksSurfaceWithTheSameBranches)
{
  auto image = CarotidImage();
  vtkNew<vtkVesselSegmentation> segmentation;
  segmentation->SetInputData(image);
  // Common, internal and external carotid (points of VMTK's centerlines near the ends).
  segmentation->AddSeed(222.1, 175.9, 21.7);
  segmentation->AddSeed(234.4, 101.3, 29.0);
  segmentation->AddSeed(210.2, 103.0, 31.7);
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(segmentation->GetExecutive()->Update());
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  vtkPolyData* ours = segmentation->GetOutput();
  vtkNew<vtkXMLPolyDataReader> vmtkReader;
  vmtkReader->SetFileName((Data + "/surfaces/aorta-surface.vtp").c_str());
  vmtkReader->Update();
  vtkPolyData* vmtk = vmtkReader->GetOutput();
  const double ab = MeanDistance(ours, vmtk), ba = MeanDistance(vmtk, ours);
  const double symmetric = 0.5 * (ab + ba), voxel = image->GetSpacing()[0];
  vtkNew<vtkMassProperties> mass, vmtkMass;
  mass->SetInputData(ours);
  mass->Update();
  vmtkMass->SetInputData(vmtk);
  vmtkMass->Update();
  vtkFieldData* fd = ours->GetFieldData();
  std::cout << "measured: mean symmetric distance " << symmetric << " mm (" << ab << ", " << ba
            << "; voxel " << voxel << " mm), volume " << mass->GetVolume() << " mm^3 (VMTK "
            << vmtkMass->GetVolume() << "), window [" << fd->GetArray("WindowLower")->GetTuple1(0)
            << ", " << fd->GetArray("WindowUpper")->GetTuple1(0) << "], "
            << fd->GetArray("LevelSetIterations")->GetTuple1(0) << " level-set iterations, "
            << seconds << " s\n";
  EXPECT_LE(symmetric, voxel);

  // The same three branches: centerlines between the surface points nearest the seeds.
  vtkNew<vtkVoronoiCenterlines> centerlines;
  centerlines->SetInputData(ours);
  centerlines->SetSeedSelection(vtkVoronoiCenterlines::POINT_IDS);
  centerlines->SetSourceSeedId(ours->FindPoint(221.0, 177.8, 21.0));
  centerlines->AddTargetSeedId(ours->FindPoint(235.2, 101.6, 29.0));
  centerlines->AddTargetSeedId(ours->FindPoint(210.1, 102.9, 30.7));
  vtkNew<vtkCenterlineGraphBuilder> graph;
  graph->SetInputConnection(centerlines->GetOutputPort());
  ASSERT_TRUE(graph->GetExecutive()->Update());
  EXPECT_EQ(graph->GetOutput(0)->GetNumberOfCells(), 3);
  EXPECT_EQ(graph->GetOutput(1)->GetNumberOfPoints(), 4);
  vtkImageData* levelSet = vtkImageData::SafeDownCast(segmentation->GetOutputDataObject(1));
  ASSERT_NE(levelSet->GetPointData()->GetArray("LevelSet"), nullptr);
}

TEST(VesselSegmentation, BadInputIsAnError)
{
  auto image = CarotidImage();
  vtkNew<vtkVesselSegmentation> segmentation;
  segmentation->SetInputData(image);
  EXPECT_EQ(segmentation->GetExecutive()->Update(), 0); // no seed
  segmentation->AddSeed(0.0, 0.0, -500.0);              // outside the image
  EXPECT_EQ(segmentation->GetExecutive()->Update(), 0);
  segmentation->RemoveAllSeeds();
  segmentation->AddSeed(222.1, 175.9, 21.7);
  segmentation->SetLower(1e6); // a window the seed is not in
  segmentation->SetUpper(2e6);
  EXPECT_EQ(segmentation->GetExecutive()->Update(), 0);
  vtkNew<vtkImageData> empty;
  segmentation->SetInputData(empty);
  EXPECT_EQ(segmentation->GetExecutive()->Update(), 0);
}

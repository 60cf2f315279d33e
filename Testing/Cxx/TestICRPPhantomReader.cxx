// vtkICRPPhantomReader on the shared copy of the ICRP 110 phantoms: the published grid in LPS,
// organ ids with their names and tissues, merged tissue labels (volumes kept, same labels for AM
// and AF), a slice file as FileName (ParaView's way), and bad settings and files.
#include "ErrorCapture.h"
#include "vtkICRPPhantomReader.h"

#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

namespace
{
const std::string Icrp = PAMTK_ICRP_DIR;

std::map<std::string, std::size_t> VoxelsPerTissue(vtkImageData* image)
{
  auto* labels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  auto* names =
    vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("TissueNames"));
  std::vector<std::size_t> perLabel(256, 0);
  const unsigned char* v = labels->GetPointer(0);
  for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i)
    ++perLabel[v[i]];
  std::map<std::string, std::size_t> count;
  for (int l = 0; l < 256; ++l)
    if (perLabel[std::size_t(l)])
      count[names->GetValue(l)] += perLabel[std::size_t(l)];
  return count;
}
}

TEST(ICRPPhantomReader, OrganIdsOnThePublishedGrid)
{
  vtkNew<vtkICRPPhantomReader> reader;
  reader->SetDirectoryName((Icrp + "/AM").c_str());
  ASSERT_TRUE(reader->GetExecutive()->Update());
  vtkImageData* am = reader->GetOutput();
  int dims[3];
  am->GetDimensions(dims);
  EXPECT_EQ(dims[0], 254);
  EXPECT_EQ(dims[1], 127);
  EXPECT_EQ(dims[2], 222);
  EXPECT_DOUBLE_EQ(am->GetSpacing()[0], 2.137);
  EXPECT_DOUBLE_EQ(am->GetSpacing()[2], 8.0);
  EXPECT_DOUBLE_EQ(am->GetOrigin()[2], 4.0); // the box starts at 0
  auto* ids = vtkUnsignedCharArray::SafeDownCast(am->GetPointData()->GetScalars());
  ASSERT_NE(ids, nullptr);
  EXPECT_STREQ(ids->GetName(), "OrganId");
  auto* organs = vtkStringArray::SafeDownCast(am->GetFieldData()->GetAbstractArray("OrganNames"));
  auto* tissues = vtkStringArray::SafeDownCast(am->GetFieldData()->GetAbstractArray("TissueNames"));
  ASSERT_NE(organs, nullptr);
  ASSERT_NE(tissues, nullptr);
  EXPECT_EQ(organs->GetValue(61), "Brain");
  EXPECT_EQ(tissues->GetValue(61), "Brain (Grey Matter)");
  EXPECT_EQ(tissues->GetValue(95), "Liver");
  EXPECT_EQ(tissues->GetValue(140), "Background");
  EXPECT_EQ(tissues->GetNumberOfValues(), 142);
  auto* phantom = vtkStringArray::SafeDownCast(am->GetFieldData()->GetAbstractArray("Phantom"));
  EXPECT_EQ(phantom->GetValue(0), "AM");
  // LPS: the right arm (columns from the body's right) is at small x; the head at large z.
  double brain[3] = { 0, 0, 0 }, n = 0;
  for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
    if (ids->GetValue(i) == 61)
    {
      double p[3];
      am->GetPoint(i, p);
      for (int d = 0; d < 3; ++d)
        brain[d] += p[d];
      ++n;
    }
  std::cout << "measured: AM brain centroid (" << brain[0] / n << ", " << brain[1] / n << ", "
            << brain[2] / n << ") mm\n";
  EXPECT_GT(brain[2] / n, 1600.0);
  // Output 1: the 22 landmarks, named as the reference body's.
  vtkPolyData* landmarks = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(1));
  ASSERT_NE(landmarks, nullptr);
  ASSERT_EQ(landmarks->GetNumberOfPoints(), 22);
  auto* names = vtkStringArray::SafeDownCast(landmarks->GetPointData()->GetAbstractArray("Name"));
  ASSERT_NE(names, nullptr);
  bool found = false;
  for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
    found = found || names->GetValue(i) == "RightHandDorsum";
  EXPECT_TRUE(found);
}

TEST(ICRPPhantomReader, MergedTissuesKeepVolumesAndLabels)
{
  vtkNew<vtkICRPPhantomReader> organs, merged, female;
  organs->SetDirectoryName((Icrp + "/AF").c_str());
  merged->SetDirectoryName((Icrp + "/AF").c_str());
  merged->MergeTissuesOn();
  female->SetFileName((Icrp + "/AF/AF_slice1.g4dat").c_str()); // a slice file: its folder
  female->MergeTissuesOn();
  ASSERT_TRUE(organs->GetExecutive()->Update());
  ASSERT_TRUE(merged->GetExecutive()->Update());
  ASSERT_TRUE(female->GetExecutive()->Update());
  EXPECT_STREQ(merged->GetOutput()->GetPointData()->GetScalars()->GetName(), "Tissue");
  // The same tissue volumes whether organs are merged or not.
  EXPECT_EQ(VoxelsPerTissue(organs->GetOutput()), VoxelsPerTissue(merged->GetOutput()));
  EXPECT_EQ(VoxelsPerTissue(merged->GetOutput()), VoxelsPerTissue(female->GetOutput()));
  const auto count = VoxelsPerTissue(merged->GetOutput());
  std::cout << "measured: AF " << count.size() << " tissues; muscle " << count.at("Muscle")
            << " voxels, fat " << count.at("Fat (Not Infiltrated)") << "\n";
  // The same label per tissue in AM and AF.
  vtkNew<vtkICRPPhantomReader> male;
  male->SetDirectoryName((Icrp + "/AM").c_str());
  male->MergeTissuesOn();
  ASSERT_TRUE(male->GetExecutive()->Update());
  auto names = [](vtkImageData* image)
  { return vtkStringArray::SafeDownCast(image->GetFieldData()->GetAbstractArray("TissueNames")); };
  ASSERT_EQ(
    names(male->GetOutput())->GetNumberOfValues(), names(merged->GetOutput())->GetNumberOfValues());
  for (vtkIdType l = 0; l < names(male->GetOutput())->GetNumberOfValues(); ++l)
    EXPECT_EQ(names(male->GetOutput())->GetValue(l), names(merged->GetOutput())->GetValue(l));
  EXPECT_EQ(names(male->GetOutput())->GetValue(0), "Background");
}

TEST(ICRPPhantomReader, RemoveSkinLeavesTheTissueUnderIt)
{
  vtkNew<vtkICRPPhantomReader> with, without;
  with->SetDirectoryName((Icrp + "/AM").c_str());
  with->MergeTissuesOn();
  without->SetDirectoryName((Icrp + "/AM").c_str());
  without->MergeTissuesOn();
  without->RemoveSkinOn();
  ASSERT_TRUE(with->GetExecutive()->Update());
  ASSERT_TRUE(without->GetExecutive()->Update());
  auto a = VoxelsPerTissue(with->GetOutput()), b = VoxelsPerTissue(without->GetOutput());
  EXPECT_EQ(b.count("Skin (Dry)"), 0u);
  auto* removed = without->GetOutput()->GetFieldData()->GetArray("RemovedSkinVoxels");
  ASSERT_NE(removed, nullptr);
  EXPECT_EQ(std::size_t(removed->GetTuple1(0)), a.at("Skin (Dry)"));
  EXPECT_EQ(b.at("Background"), a.at("Background") + a.at("Skin (Dry)"));
  for (const auto& [tissue, n] : b)
    if (tissue != "Background")
    {
      EXPECT_EQ(n, a.at(tissue)) << tissue;
    }
  // The landmarks are those of the phantom with its skin.
  auto* l0 = vtkPolyData::SafeDownCast(with->GetOutputDataObject(1));
  auto* l1 = vtkPolyData::SafeDownCast(without->GetOutputDataObject(1));
  ASSERT_EQ(l1->GetNumberOfPoints(), 22);
  for (vtkIdType p = 0; p < l0->GetNumberOfPoints(); ++p)
    for (int d = 0; d < 3; ++d)
      EXPECT_EQ(l0->GetPoint(p)[d], l1->GetPoint(p)[d]);
}

TEST(ICRPPhantomReader, BadSettingsAndFilesAreErrors)
{
  auto expectError = [](vtkICRPPhantomReader* reader, const std::string& words)
  {
    auto errors = pamtk::testing::ErrorCapture::On(reader);
    EXPECT_FALSE(reader->GetExecutive()->Update()) << words;
    EXPECT_TRUE(errors->ErrorContains(words)) << errors->Errors;
  };
  vtkNew<vtkICRPPhantomReader> none;
  expectError(none, "No DirectoryName or FileName");
  vtkNew<vtkICRPPhantomReader> both;
  both->SetDirectoryName((Icrp + "/AM").c_str());
  both->SetFileName("AM.dat");
  expectError(both, "Both DirectoryName and FileName are set");
  vtkNew<vtkICRPPhantomReader> empty;
  const std::string folder = PAMTK_TEST_OUTPUT_DIR "/icrp-reader-empty";
  std::filesystem::create_directories(folder);
  empty->SetDirectoryName(folder.c_str());
  expectError(empty, "No AM_slice1.g4dat or AF_slice1.g4dat");
  vtkNew<vtkICRPPhantomReader> unnamed;
  unnamed->SetFileName((folder + "/phantom.dat").c_str());
  expectError(unnamed, "Cannot tell AM from AF");
  vtkNew<vtkICRPPhantomReader> truncated;
  std::ofstream(folder + "/AM.dat") << "0 0 0 0\n";
  truncated->SetFileName((folder + "/AM.dat").c_str());
  truncated->SetOrganFileName((Icrp + "/P110_data_V1.2/AM/AM_organs.dat").c_str());
  expectError(truncated, "is truncated: it holds 4 organ ids");
  vtkNew<vtkICRPPhantomReader> noOrgans;
  noOrgans->SetFileName((folder + "/AM.dat").c_str());
  expectError(noOrgans, "No AM_organs.dat beside");
  // AM read with AF's organ table is fine (the same ids); a table that maps too little is not.
  vtkNew<vtkICRPPhantomReader> unmapped;
  std::ofstream(folder + "/few.tsv") << "OrganId\tTissue\n0\tBackground\n107\tMuscle\n";
  unmapped->SetDirectoryName((Icrp + "/AM").c_str());
  unmapped->SetOrganTissueFileName((folder + "/few.tsv").c_str());
  expectError(unmapped, "maps no tissue to organ id(s) 1 (Adrenal, left)");
  vtkNew<vtkICRPPhantomReader> unknownOrgan;
  std::ofstream(folder + "/organs.dat") << "header\n107 Muscle, trunk 29 1.050\n";
  unknownOrgan->SetDirectoryName((Icrp + "/AM").c_str());
  unknownOrgan->SetOrganFileName((folder + "/organs.dat").c_str());
  expectError(unknownOrgan, "Organ id 1 (");
  vtkNew<vtkICRPPhantomReader> wrongPhantom;
  wrongPhantom->SetDirectoryName((Icrp + "/AM").c_str());
  wrongPhantom->SetPhantom("XX");
  expectError(wrongPhantom, "Phantom 'XX' is neither AM nor AF");
}

// Anatomy core: the ICRP 110 phantoms read from the shared copy (both layouts agree, organ volumes
// against the copy's README, every organ mapped to a tissue), the shipped organ -> tissue table
// (every id 0..141, only Gabriel et al.'s tissues), and bad files (missing slice, wrong counts,
// truncated array, neither phantom's dimensions, malformed tables).
#include "ICRPPhantom.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <set>

using namespace pamtk::anatomy;

namespace
{
const std::string Icrp = PAMTK_ICRP_DIR;
const std::string Scratch = PAMTK_TEST_OUTPUT_DIR "/anatomy";

void ExpectError(const std::function<void()>& f, const std::string& words)
{
  try
  {
    f();
    ADD_FAILURE() << "no error; expected one with '" << words << "'";
  }
  catch (const std::exception& e)
  {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

std::string Folder(const std::string& name)
{
  const std::string path = Scratch + "/" + name;
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
  return path;
}

/// A slice file: the header, then `count` ids (all `id`).
void WriteSlice(const std::string& path, const std::string& header, std::size_t count, int id = 0)
{
  std::ofstream out(path);
  out << header << "\n";
  for (std::size_t i = 0; i < count; ++i)
    out << id << (i % 5 == 4 ? '\n' : ' ');
}

double OrganVolumeCm3(const ICRPPhantom& p, int id)
{
  std::size_t n = 0;
  for (std::uint8_t v : p.Organs)
    n += v == id;
  return n * p.Geometry.Spacing[0] * p.Geometry.Spacing[1] * p.Geometry.Spacing[2] / 1000.0;
}
}

TEST(ICRPPhantom, BothLayoutsOfTheSharedCopyAgree)
{
  for (const char* name : { "AM", "AF" })
  {
    const auto start = std::chrono::steady_clock::now();
    const ICRPPhantom slices = ReadSlices(Icrp + "/" + name);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const ICRPGeometry published = PublishedGeometry(name);
    EXPECT_EQ(slices.Geometry.Name, name);
    EXPECT_EQ(slices.Geometry.Dimensions, published.Dimensions);
    ASSERT_EQ(slices.Organs.size(), published.Count());
    std::set<int> ids(slices.Organs.begin(), slices.Organs.end());
    std::cout << "measured: " << name << " " << slices.Organs.size() << " voxels, " << ids.size()
              << " distinct ids (0 included), read from the slices in " << seconds << " s\n";
    EXPECT_EQ(*ids.rbegin(), EndSlicesSkinId);
    // Every id in the data is in the organ table or is 0 / 141, and every one is mapped.
    const std::string table = FindOrganTable(Icrp + "/" + name, true, name);
    ASSERT_FALSE(table.empty());
    const std::vector<ICRPOrgan> organs = ReadOrganTable(table);
    EXPECT_EQ(organs.size(), 140u);
    std::set<int> listed{ 0, EndSlicesSkinId };
    for (const ICRPOrgan& o : organs)
      listed.insert(o.Id);
    for (int id : ids)
      EXPECT_TRUE(listed.count(id)) << "organ id " << id << " is not in " << table;
    EXPECT_TRUE(UnmappedOrgans(slices, ShippedOrganTissues()).empty());
    // The single-file layout, written from the slices and read back.
    std::filesystem::create_directories(Scratch);
    const std::string array = Scratch + "/" + name + ".dat";
    WriteArray(slices, array);
    const ICRPPhantom back = ReadArray(array, published);
    EXPECT_EQ(back.Organs, slices.Organs);
    EXPECT_EQ(PhantomOfFileName(array), name);
    std::filesystem::remove(array);
  }
}

TEST(ICRPPhantom, OrganVolumesOfAM)
{
  // The shared copy's README: AM brain 1381 cm^3, liver 1714 cm^3, height 1776 mm.
  const ICRPPhantom am = ReadSlices(Icrp + "/AM", "AM");
  const std::vector<ICRPOrgan> organs = ReadOrganTable(FindOrganTable(Icrp + "/AM", true, "AM"));
  EXPECT_EQ(organs[60].Id, 61);
  EXPECT_EQ(organs[60].Name, "Brain");
  EXPECT_EQ(organs[94].Name, "Liver");
  EXPECT_NEAR(organs[94].Density, 1.05, 1e-12);
  const double brain = OrganVolumeCm3(am, 61), liver = OrganVolumeCm3(am, 95);
  std::cout << "measured: AM brain " << brain << " cm^3, liver " << liver << " cm^3, height "
            << am.Geometry.Dimensions[2] * am.Geometry.Spacing[2] << " mm\n";
  EXPECT_NEAR(brain, 1381.0, 1.0);
  EXPECT_NEAR(liver, 1714.0, 1.0);
  EXPECT_DOUBLE_EQ(am.Geometry.Dimensions[2] * am.Geometry.Spacing[2], 1776.0);
}

TEST(ICRPPhantom, LandmarksOnTheBonesAndTheSkin)
{
  for (const char* name : { "AM", "AF" })
  {
    const ICRPPhantom p = ReadSlices(Icrp + "/" + name);
    const std::vector<ICRPLandmark> landmarks = FindLandmarks(p);
    ASSERT_EQ(landmarks.size(), 22u);
    std::map<std::string, std::array<double, 3>> at;
    for (const ICRPLandmark& l : landmarks)
      at[l.Name] = l.Position;
    const ICRPGeometry& g = p.Geometry;
    const auto organ = [&](const std::array<double, 3>& x)
    {
      const int i = int(x[0] / g.Spacing[0]), j = int(x[1] / g.Spacing[1]),
                k = int(x[2] / g.Spacing[2]);
      return int(p.Organs[(std::size_t(k) * g.Dimensions[1] + j) * g.Dimensions[0] + i]);
    };
    for (const char* side : { "Right", "Left" })
    {
      const std::string s = side;
      std::cout << "measured: " << name << " " << s << "Hand (" << at[s + "Hand"][0] << ", "
                << at[s + "Hand"][1] << ", " << at[s + "Hand"][2] << "), " << s << "Ankle ("
                << at[s + "Ankle"][0] << ", " << at[s + "Ankle"][1] << ", " << at[s + "Ankle"][2]
                << ") mm\n";
      // Hands below wrists, feet below ankles (the right side at smaller x: checked below).
      EXPECT_LT(at[s + "Hand"][2], at[s + "Wrist"][2]);
      EXPECT_LT(at[s + "Foot"][2], at[s + "Ankle"][2]);
      EXPECT_LT(at[s + "Foot"][1], at[s + "Ankle"][1]); // the mid-foot is anterior
      // The limb axes' joints, top to bottom: shoulder above wrist, hip above knee above ankle,
      // each inside its bone (the shoulder's and hip's centroids of a rounded head).
      EXPECT_GT(at[s + "Shoulder"][2], at[s + "Wrist"][2] + 400.0);
      EXPECT_GT(at["HipJoint" + s][2], at[s + "Knee"][2] + 300.0);
      EXPECT_GT(at[s + "Knee"][2], at[s + "Ankle"][2] + 300.0);
      EXPECT_TRUE(organ(at[s + "Knee"]) >= 31 && organ(at[s + "Knee"]) <= 33)
        << organ(at[s + "Knee"]);
      // The electrode points are on the surface: a limb's voxel with the outside (0) next to it
      // in the direction of the walk; the hand's and wrist's are the arm's skin (124).
      const auto onSurface = [&](const std::string& landmark, int dj, int dk)
      {
        auto x = at[landmark];
        const int before = organ(x);
        x[1] += dj * g.Spacing[1];
        x[2] += dk * g.Spacing[2];
        std::cout << "  " << landmark << ": organ " << before << ", beyond it " << organ(x) << "\n";
        return before != 0 && organ(x) == 0;
      };
      EXPECT_TRUE(onSurface(s + "HandDorsum", 1, 0));
      EXPECT_TRUE(onSurface(s + "WristDorsum", 1, 0));
      EXPECT_TRUE(onSurface(s + "FootDorsum", 0, 1));
      EXPECT_TRUE(onSurface(s + "AnkleFront", -1, 0));
      EXPECT_EQ(organ(at[s + "HandDorsum"]), 124);
      EXPECT_EQ(organ(at[s + "WristDorsum"]), 124);
      EXPECT_GT(at[s + "HandDorsum"][1], at[s + "Hand"][1]);
      EXPECT_LT(at[s + "AnkleFront"][1], at[s + "Ankle"][1]);
    }
    EXPECT_LT(at["RightHand"][0], at["LeftHand"][0]);
    EXPECT_LT(at["RightFoot"][0], at["LeftFoot"][0]);
  }
}

TEST(ICRPPhantom, TheShippedTissueTableMapsEveryIdToAGabrielTissue)
{
  const OrganTissues& table = ShippedOrganTissues();
  std::ifstream gabriel(PAMTK_SOURCE_DIR "/Filters/Bioimpedance/Data/gabriel1996_colecole.tsv");
  std::set<std::string> tissues{ "Background" };
  std::string line;
  while (std::getline(gabriel, line))
    if (!line.empty() && line[0] != '#')
      tissues.insert(line.substr(0, line.find('\t')));
  for (int id = 0; id <= EndSlicesSkinId; ++id)
  {
    ASSERT_TRUE(table.count(id)) << "organ id " << id << " unmapped";
    EXPECT_TRUE(tissues.count(table.at(id))) << id << ": '" << table.at(id) << "'";
  }
  EXPECT_EQ(table.at(0), "Background");
  EXPECT_EQ(table.at(140), "Background"); // air inside the body
  EXPECT_EQ(table.at(107), "Muscle");
  EXPECT_EQ(table.at(EndSlicesSkinId), "Skin (Dry)");
}

TEST(ICRPPhantom, BadFilesAreErrorsNamingTheProblem)
{
  const std::size_t am = 254 * 127;
  std::string d = Folder("missing-slice");
  WriteSlice(d + "/AM_slice1.g4dat", "254\n127\n222", am);
  ExpectError([&] { ReadSlices(d); }, "AM_slice2.g4dat is missing: slice 2 of 222");
  d = Folder("short-slice");
  WriteSlice(d + "/AM_slice1.g4dat", "254\n127\n222", am - 7);
  ExpectError([&] { ReadSlices(d); }, "has 32,251 organ ids, expected 32,258 (254 x 127)");
  d = Folder("neither");
  WriteSlice(d + "/AM_slice1.g4dat", "10\n10\n10", 100);
  ExpectError([&] { ReadSlices(d); }, "are neither AM's");
  d = Folder("not-a-number");
  WriteSlice(d + "/AM_slice1.g4dat", "254\n127\n222\n0 0 x7 0", 0);
  ExpectError([&] { ReadSlices(d); }, "'x7' is not an organ id");
  d = Folder("big-id");
  WriteSlice(d + "/AM_slice1.g4dat", "254\n127\n222\n0 300", 0);
  ExpectError([&] { ReadSlices(d); }, "'300' is not an organ id");
  ExpectError([&] { ReadSlices(Folder("empty")); }, "no AM_slice1.g4dat or AF_slice1.g4dat");

  d = Folder("array");
  WriteSlice(d + "/AM.dat", "", 1000);
  ExpectError([&] { ReadArray(d + "/AM.dat", PublishedGeometry("AM")); },
    "is truncated: it holds 1,000 organ ids of AM's 7,161,276");
  ExpectError([&] { ReadArray(d + "/none.dat", PublishedGeometry("AM")); }, "cannot open");
  ExpectError([] { PublishedGeometry("XY"); }, "unknown ICRP 110 phantom 'XY'");

  std::ofstream(d + "/organs.dat") << "header\n\n1 Adrenal, left 43\n";
  ExpectError([&] { ReadOrganTable(d + "/organs.dat"); },
    "line 3: the last two columns (medium, density) are not numbers");
  std::ofstream(d + "/organs1.dat") << "7 Trachea\n";
  ExpectError(
    [&] { ReadOrganTable(d + "/organs1.dat"); }, "line 1: expected 'id name medium density'");
  std::ofstream(d + "/organs2.dat") << "1 Adrenal 43 1.03\n1 Again 43 1.03\n";
  ExpectError([&] { ReadOrganTable(d + "/organs2.dat"); }, "organ id 1 is listed twice");
  std::ofstream(d + "/tissues.tsv") << "Id\tTissue\n";
  ExpectError([&] { ReadOrganTissues(d + "/tissues.tsv"); }, "must start with OrganId<TAB>Tissue");
  std::ofstream(d + "/tissues2.tsv") << "OrganId\tTissue\n1\tMuscle\n1\tFat\n";
  ExpectError([&] { ReadOrganTissues(d + "/tissues2.tsv"); }, "organ id 1 is mapped twice");
  std::ofstream(d + "/tissues3.tsv") << "OrganId\tTissue\nmuscle\tMuscle\n";
  ExpectError([&] { ReadOrganTissues(d + "/tissues3.tsv"); }, "line 2: expected 'organ id");
}

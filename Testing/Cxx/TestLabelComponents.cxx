// Known answers of the label-image components and the absorption of small ones.
#include "LabelComponents.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace pamtk::meshing;

namespace
{
LabelImage Filled(int nx, int ny, int nz, std::uint8_t label)
{
  LabelImage image;
  image.Dimensions = { nx, ny, nz };
  image.Labels.assign(std::size_t(nx) * ny * nz, label);
  return image;
}
}

TEST(LabelComponents, CornersEdgesAndFacesConnect)
{
  // A diagonal staircase of label 1 touching only at corners, an edge pair, and one voxel apart.
  LabelImage image = Filled(8, 8, 8, 0);
  for (int i = 0; i < 4; ++i)
    image.Labels[image.Index(i, i, i)] = 1; // corners: one component
  image.Labels[image.Index(6, 0, 0)] = 1;   // alone
  image.Labels[image.Index(6, 2, 0)] = 2;   // an edge pair of label 2
  image.Labels[image.Index(7, 3, 0)] = 2;
  const LabelComponentMap map = FindLabelComponents(image);
  ASSERT_EQ(map.Sizes.size(), 4u); // background, the staircase, the lone voxel, the pair
  EXPECT_EQ(map.Component[image.Index(0, 0, 0)], map.Component[image.Index(3, 3, 3)]);
  EXPECT_NE(map.Component[image.Index(0, 0, 0)], map.Component[image.Index(6, 0, 0)]);
  EXPECT_EQ(map.Component[image.Index(6, 2, 0)], map.Component[image.Index(7, 3, 0)]);
  EXPECT_EQ(map.Sizes[map.Component[image.Index(2, 2, 2)]], 4);
  EXPECT_EQ(map.Labels[map.Component[image.Index(7, 3, 0)]], 2);
  EXPECT_EQ(map.Sizes[map.Component[image.Index(0, 7, 7)]], 8 * 8 * 8 - 7);
}

TEST(LabelComponents, SmallComponentsJoinTheTissueAroundThem)
{
  // Label 1 fills x < 6, label 2 x >= 6 of a 12 x 6 x 6 box.
  LabelImage image = Filled(12, 6, 6, 1);
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 6; i < 12; ++i)
        image.Labels[image.Index(i, j, k)] = 2;
  // Inside label 1: a single voxel of 3 touching a pair of 4 (a cluster of fragments).
  image.Labels[image.Index(2, 2, 2)] = 3;
  image.Labels[image.Index(2, 3, 2)] = 4;
  image.Labels[image.Index(2, 4, 2)] = 4;
  // On the interface, a 1 x 2 x 1 bar of 5 at x = 5: its 2 faces towards +x touch label 2, its
  // other 8 outer faces label 1.
  image.Labels[image.Index(5, 1, 1)] = 5;
  image.Labels[image.Index(5, 2, 1)] = 5;
  const AbsorptionReport report = AbsorbSmallComponents(image, 3);
  EXPECT_EQ(report.Components, 5);
  EXPECT_EQ(report.AbsorbedComponents, 3);
  EXPECT_EQ(report.AbsorbedVoxels, 5);
  EXPECT_EQ(report.RemainingComponents, 2);
  EXPECT_EQ(report.Passes, 1);
  EXPECT_EQ(image.Labels[image.Index(2, 2, 2)], 1); // the cluster joins label 1, not 4
  EXPECT_EQ(image.Labels[image.Index(2, 3, 2)], 1);
  EXPECT_EQ(image.Labels[image.Index(5, 1, 1)], 1); // 8 faces with 1, 2 with 2
  EXPECT_EQ(std::count(image.Labels.begin(), image.Labels.end(), 1), 6 * 6 * 6);
  EXPECT_EQ(std::count(image.Labels.begin(), image.Labels.end(), 2), 6 * 6 * 6);
}

TEST(LabelComponents, ComponentsAtTheLimitStay)
{
  LabelImage image = Filled(10, 10, 10, 1);
  for (int i = 2; i < 5; ++i)
    image.Labels[image.Index(i, 5, 5)] = 2; // 3 voxels
  LabelImage kept = image;
  const AbsorptionReport stays = AbsorbSmallComponents(kept, 3);
  EXPECT_EQ(stays.AbsorbedComponents, 0);
  EXPECT_EQ(kept.Labels, image.Labels);
  const AbsorptionReport goes = AbsorbSmallComponents(image, 4);
  EXPECT_EQ(goes.AbsorbedVoxels, 3);
  EXPECT_EQ(std::count(image.Labels.begin(), image.Labels.end(), 2), 0);
  // <= 1 does nothing.
  EXPECT_EQ(AbsorbSmallComponents(image, 1).AbsorbedComponents, 0);
}

TEST(LabelComponents, AnImageOfOnlySmallComponentsIsLeftAlone)
{
  // Two voxels of different labels: each is small, neither can absorb the other.
  LabelImage image = Filled(2, 1, 1, 1);
  image.Labels[1] = 2;
  const AbsorptionReport report = AbsorbSmallComponents(image, 5);
  EXPECT_EQ(report.AbsorbedComponents, 0);
  EXPECT_EQ(report.RemainingComponents, 2);
  EXPECT_EQ(report.SmallComponentsLeft, 2);
  EXPECT_EQ(image.Labels[0], 1);
  EXPECT_EQ(image.Labels[1], 2);
}

TEST(LabelComponents, MismatchedSizeIsAnError)
{
  LabelImage image = Filled(4, 4, 4, 1);
  image.Labels.pop_back();
  EXPECT_THROW(FindLabelComponents(image), std::invalid_argument);
}

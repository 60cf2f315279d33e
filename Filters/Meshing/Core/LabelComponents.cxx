#include "LabelComponents.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace pamtk::meshing
{
namespace
{
/// Union-find with path halving over voxel indices.
struct DisjointSets
{
  std::vector<std::int32_t> Parent;
  explicit DisjointSets(std::size_t n)
    : Parent(n)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), 0);
  }
  std::int32_t Find(std::int32_t v)
  {
    while (this->Parent[v] != v)
    {
      this->Parent[v] = this->Parent[this->Parent[v]];
      v = this->Parent[v];
    }
    return v;
  }
  void Unite(std::int32_t a, std::int32_t b)
  {
    a = this->Find(a);
    b = this->Find(b);
    if (a != b)
      this->Parent[std::max(a, b)] = std::min(a, b);
  }
};

/// Calls f(v, w) for every pair of face neighbours v < w.
template <class F>
void ForEachFace(const LabelImage& image, F&& f)
{
  const auto& d = image.Dimensions;
  const std::size_t sx = 1, sy = std::size_t(d[0]), sz = std::size_t(d[0]) * d[1];
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
      {
        const std::size_t v = image.Index(i, j, k);
        if (i + 1 < d[0])
          f(v, v + sx);
        if (j + 1 < d[1])
          f(v, v + sy);
        if (k + 1 < d[2])
          f(v, v + sz);
      }
}

/// Calls f(v, w) for every pair of voxels v < w that share a face, an edge or a corner.
template <class F>
void ForEachTouching(const LabelImage& image, F&& f)
{
  const auto& d = image.Dimensions;
  // The 13 of the 26 neighbours that come later in the raster order.
  static constexpr int offsets[13][3] = { { 1, 0, 0 }, { -1, 1, 0 }, { 0, 1, 0 }, { 1, 1, 0 },
    { -1, -1, 1 }, { 0, -1, 1 }, { 1, -1, 1 }, { -1, 0, 1 }, { 0, 0, 1 }, { 1, 0, 1 }, { -1, 1, 1 },
    { 0, 1, 1 }, { 1, 1, 1 } };
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
      {
        const std::size_t v = image.Index(i, j, k);
        for (const auto& o : offsets)
        {
          const int a = i + o[0], b = j + o[1], c = k + o[2];
          if (a >= 0 && a < d[0] && b >= 0 && b < d[1] && c < d[2])
            f(v, image.Index(a, b, c));
        }
      }
}
}

LabelComponentMap FindLabelComponents(const LabelImage& image)
{
  const std::size_t n = image.Labels.size();
  if (n != std::size_t(image.Dimensions[0]) * image.Dimensions[1] * image.Dimensions[2])
    throw std::invalid_argument("the label image's size does not match its dimensions");
  if (n >= std::size_t(INT32_MAX))
    throw std::invalid_argument("the label image has more than 2^31 voxels");
  DisjointSets sets(n);
  ForEachTouching(image,
    [&](std::size_t v, std::size_t w)
    {
      if (image.Labels[v] == image.Labels[w])
        sets.Unite(std::int32_t(v), std::int32_t(w));
    });
  LabelComponentMap map;
  map.Component.resize(n);
  // Roots are the smallest voxel of their set, so a raster scan meets each root first.
  for (std::size_t v = 0; v < n; ++v)
  {
    const std::int32_t root = sets.Find(std::int32_t(v));
    if (root == std::int32_t(v))
    {
      map.Component[v] = std::int32_t(map.Sizes.size());
      map.Sizes.push_back(0);
      map.Labels.push_back(image.Labels[v]);
    }
    else
      map.Component[v] = map.Component[root];
    ++map.Sizes[map.Component[v]];
  }
  return map;
}

AbsorptionReport AbsorbSmallComponents(LabelImage& image, std::int64_t minimumVoxels)
{
  AbsorptionReport report;
  report.VoxelsBefore.assign(256, 0);
  for (std::uint8_t l : image.Labels)
    ++report.VoxelsBefore[l];
  for (;;)
  {
    const LabelComponentMap map = FindLabelComponents(image);
    if (report.Passes == 0)
      report.Components = std::int64_t(map.Sizes.size());
    report.RemainingComponents = std::int64_t(map.Sizes.size());
    // Dense numbering of the small components.
    std::vector<std::int32_t> small(map.Sizes.size(), -1);
    std::int32_t smallCount = 0;
    for (std::size_t c = 0; c < map.Sizes.size(); ++c)
      if (map.Sizes[c] < minimumVoxels && map.Sizes.size() > 1)
        small[c] = smallCount++;
    if (smallCount == 0)
      break;
    // Shared faces of each small component with components that stay, by their label.
    std::vector<std::int32_t> votes(std::size_t(smallCount) * 256, 0);
    ForEachFace(image,
      [&](std::size_t v, std::size_t w)
      {
        const std::int32_t a = map.Component[v], b = map.Component[w];
        if (a == b)
          return;
        if (small[a] >= 0 && small[b] < 0)
          ++votes[std::size_t(small[a]) * 256 + map.Labels[b]];
        else if (small[b] >= 0 && small[a] < 0)
          ++votes[std::size_t(small[b]) * 256 + map.Labels[a]];
      });
    std::vector<int> relabel(map.Sizes.size(), -1);
    std::int64_t absorbed = 0;
    for (std::size_t c = 0; c < map.Sizes.size(); ++c)
    {
      if (small[c] < 0)
        continue;
      const std::int32_t* vote = &votes[std::size_t(small[c]) * 256];
      const int best = int(std::max_element(vote, vote + 256) - vote); // first of equals
      if (vote[best] == 0)
        continue; // touches only small components: a later pass
      relabel[c] = best;
      ++absorbed;
    }
    if (absorbed == 0)
    {
      report.SmallComponentsLeft = smallCount; // every component is small: none stays
      break;
    }
    for (std::size_t v = 0; v < image.Labels.size(); ++v)
    {
      const int l = relabel[map.Component[v]];
      if (l >= 0 && image.Labels[v] != l)
      {
        image.Labels[v] = std::uint8_t(l);
        ++report.AbsorbedVoxels;
      }
    }
    report.AbsorbedComponents += absorbed;
    ++report.Passes;
  }
  report.VoxelsAfter.assign(256, 0);
  for (std::uint8_t l : image.Labels)
    ++report.VoxelsAfter[l];
  return report;
}
}

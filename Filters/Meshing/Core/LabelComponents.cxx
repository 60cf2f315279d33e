#include "LabelComponents.h"

#include <algorithm>
#include <climits>
#include <cmath>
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

std::vector<ComponentSeed> ComponentSeeds(const LabelImage& image)
{
  const LabelComponentMap map = FindLabelComponents(image);
  const auto& d = image.Dimensions;
  const std::size_t n = image.Labels.size();
  const std::ptrdiff_t step[3] = { 1, d[0], std::ptrdiff_t(d[0]) * d[1] };
  // Breadth-first depth from the voxels on a label change or on the box.
  std::vector<int> depth(n, -1);
  std::vector<std::size_t> front;
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
      {
        const std::size_t v = image.Index(i, j, k);
        const int ijk[3] = { i, j, k };
        bool border = false;
        for (int a = 0; a < 3 && !border; ++a)
          border = ijk[a] == 0 || ijk[a] == d[a] - 1 ||
            image.Labels[v - step[a]] != image.Labels[v] ||
            image.Labels[v + step[a]] != image.Labels[v];
        if (border)
        {
          depth[v] = 0;
          front.push_back(v);
        }
      }
  for (std::size_t head = 0; head < front.size(); ++head)
  {
    const std::size_t v = front[head];
    const int ijk[3] = { int(v % std::size_t(d[0])),
      int((v / std::size_t(d[0])) % std::size_t(d[1])),
      int(v / (std::size_t(d[0]) * std::size_t(d[1]))) };
    for (int a = 0; a < 3; ++a)
      for (const int sign : { -1, 1 })
      {
        if (ijk[a] + sign < 0 || ijk[a] + sign >= d[a]) // voxels on the box start the front
          continue;
        const std::size_t w = std::size_t(std::ptrdiff_t(v) + sign * step[a]);
        if (depth[w] < 0 && image.Labels[w] == image.Labels[v])
        {
          depth[w] = depth[v] + 1;
          front.push_back(w);
        }
      }
  }
  std::vector<ComponentSeed> seeds(map.Sizes.size());
  std::vector<std::array<int, 6>> box(
    seeds.size(), { INT_MAX, INT_MIN, INT_MAX, INT_MIN, INT_MAX, INT_MIN });
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i)
      {
        const std::size_t v = image.Index(i, j, k);
        ComponentSeed& seed = seeds[map.Component[v]];
        auto& b = box[map.Component[v]];
        b = { std::min(b[0], i), std::max(b[1], i), std::min(b[2], j), std::max(b[3], j),
          std::min(b[4], k), std::max(b[5], k) };
        if (depth[v] > seed.Depth)
        {
          seed.Depth = depth[v];
          seed.Point = { image.Origin[0] + i * image.Spacing[0],
            image.Origin[1] + j * image.Spacing[1], image.Origin[2] + k * image.Spacing[2] };
        }
      }
  for (std::size_t c = 0; c < seeds.size(); ++c)
  {
    double e2 = 0.0;
    for (int a = 0; a < 3; ++a)
      e2 += std::pow((box[c][2 * a + 1] - box[c][2 * a] + 1) * image.Spacing[a], 2);
    seeds[c].Extent = std::sqrt(e2);
  }
  return seeds;
}

AbsorptionReport AbsorbSmallComponents(LabelImage& image, std::int64_t minimumVoxels)
{
  AbsorptionReport report;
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
  return report;
}
}

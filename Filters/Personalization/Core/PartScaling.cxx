#include "PartScaling.h"

#include "BodyParts.h"

#include <algorithm>
#include <stdexcept>

namespace pamtk
{
namespace personalization
{
std::vector<BodyPart> DefaultParts(double bottom, double top)
{
  const double H = top - bottom;
  const auto& borders = DefaultBodyPartBorders;
  std::vector<BodyPart> parts;
  for (std::size_t i = 0; i < std::size_t(DefaultBodyPartCount); ++i)
  {
    BodyPart p;
    p.Name = DefaultBodyPartNames[i];
    p.ReferenceBottom = bottom + borders[i] * H;
    p.ReferenceTop = bottom + borders[i + 1] * H;
    p.PatientHeight = p.ReferenceTop - p.ReferenceBottom;
    parts.push_back(p);
  }
  return parts;
}

PartScaling::PartScaling(std::vector<BodyPart> parts, const VolumeGrid& input,
  std::array<double, 2> axis, double blendLength)
  : BodyParts(std::move(parts))
  , In(input)
  , Axis_(axis)
  , Blend(blendLength)
{
  if (input.Count() == 0)
    throw std::invalid_argument("the reference image is empty");
  if (this->BodyParts.empty())
    throw std::invalid_argument("no body part: give at least one");
  if (!(blendLength >= 0.0))
    throw std::invalid_argument("the blend length must be >= 0");
  double maxX = 0.0, maxY = 0.0;
  for (std::size_t i = 0; i < this->BodyParts.size(); ++i)
  {
    const BodyPart& p = this->BodyParts[i];
    const std::string name =
      "part " + std::to_string(i) + (p.Name.empty() ? "" : " (" + p.Name + ")");
    if (!(p.ReferenceTop > p.ReferenceBottom) || !std::isfinite(p.ReferenceTop) ||
      !std::isfinite(p.ReferenceBottom))
      throw std::invalid_argument(name + ": its reference top must be above its bottom");
    if (i > 0 &&
      std::abs(p.ReferenceBottom - this->BodyParts[i - 1].ReferenceTop) >
        1e-9 * (1.0 + std::abs(p.ReferenceBottom)))
      throw std::invalid_argument(name +
        " must start where the part below ends (parts are "
        "contiguous and in order from the feet up)");
    if (!(p.PatientHeight > 0.0) || !std::isfinite(p.PatientHeight))
      throw std::invalid_argument(name + ": the patient height must be positive");
    if (!(p.WidthX > 0.0) || !(p.WidthY > 0.0) || !std::isfinite(p.WidthX) ||
      !std::isfinite(p.WidthY))
      throw std::invalid_argument(name + ": the width factors must be positive");
    maxX = std::max(maxX, p.WidthX);
    maxY = std::max(maxY, p.WidthY);
  }
  this->Borders.push_back(this->BodyParts.front().ReferenceBottom);
  for (const BodyPart& p : this->BodyParts)
    this->Borders.push_back(this->Borders.back() + p.PatientHeight);
  const double change = (this->Borders.back() - this->BodyParts.back().ReferenceTop);

  this->Grid.Spacing = input.Spacing;
  this->Grid.Origin[2] = input.Origin[2];
  const double inTop = input.Origin[2] + (input.Dimensions[2] - 1) * input.Spacing[2];
  this->Grid.Dimensions[2] =
    std::max(1, int(std::lround((inTop + change - input.Origin[2]) / input.Spacing[2])) + 1);
  for (int d = 0; d < 2; ++d)
  {
    const double factor = d == 0 ? maxX : maxY;
    const double lo = input.Origin[d], hi = lo + (input.Dimensions[d] - 1) * input.Spacing[d];
    const double newLo = axis[d] - std::max(0.0, axis[d] - lo) * std::max(1.0, factor);
    const double newHi = axis[d] + std::max(0.0, hi - axis[d]) * std::max(1.0, factor);
    // Whole voxels beyond the input's box on either side, so the input's grid stays aligned.
    const int below = int(std::ceil((lo - newLo) / input.Spacing[d] - 1e-9));
    const int above = int(std::ceil((newHi - hi) / input.Spacing[d] - 1e-9));
    this->Grid.Origin[d] = lo - below * input.Spacing[d];
    this->Grid.Dimensions[d] = input.Dimensions[d] + below + above;
  }
}

std::array<double, 3> PartScaling::Map(double z) const
{
  const std::size_t n = this->BodyParts.size();
  double zRef;
  if (z < this->Borders.front())
    zRef = z;
  else if (z >= this->Borders.back())
    zRef = z - this->Borders.back() + this->BodyParts.back().ReferenceTop;
  else
  {
    std::size_t i = 0;
    while (z >= this->Borders[i + 1])
      ++i;
    const BodyPart& p = this->BodyParts[i];
    zRef = p.ReferenceBottom +
      (z - this->Borders[i]) * (p.ReferenceTop - p.ReferenceBottom) / p.PatientHeight;
  }
  // Width factors: each part's inside, blended linearly across each border over the blend
  // length (at most half of the shorter neighbour); the outer parts' beyond the body.
  std::size_t i = 0;
  while (i + 1 < n && z >= this->Borders[i + 1])
    ++i;
  double sx = this->BodyParts[i].WidthX, sy = this->BodyParts[i].WidthY;
  for (std::size_t b = 1; b < n; ++b)
  {
    const double half = 0.5 *
      std::min({ this->Blend, 0.5 * this->BodyParts[b - 1].PatientHeight,
        0.5 * this->BodyParts[b].PatientHeight });
    const double zb = this->Borders[b];
    if (half > 0.0 && z > zb - half && z < zb + half)
    {
      const double t = (z - (zb - half)) / (2.0 * half);
      sx = (1.0 - t) * this->BodyParts[b - 1].WidthX + t * this->BodyParts[b].WidthX;
      sy = (1.0 - t) * this->BodyParts[b - 1].WidthY + t * this->BodyParts[b].WidthY;
    }
  }
  return { zRef, sx, sy };
}
}
}

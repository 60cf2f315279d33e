#include "ReferenceBody.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace pamtk::sources
{
const std::vector<std::string>& TissueNames()
{
  static const std::vector<std::string> names = { "Background", "Fat (Not Infiltrated)", "Muscle",
    "Bone (Cortical)", "Bone Marrow (Not Infiltrated)", "Brain (Grey Matter)",
    "Brain (White Matter)", "Cerebro Spinal Fluid", "Lung (Inflated)", "Heart", "Blood", "Liver",
    "Kidney", "Stomach", "Small Intestine", "Colon", "Bladder", "Spleen", "Bone (Cancellous)" };
  return names;
}

namespace
{
using Vec = std::array<double, 3>;

/// Paints solids into the image, each over its bounding box only.
struct Painter
{
  meshing::LabelImage& Image;
  using Inside = std::function<bool(const Vec&)>;
  using Allowed = std::function<bool(std::uint8_t)>;

  void Paint(const Vec& lo, const Vec& hi, const Inside& inside, std::uint8_t label,
    const Allowed& allowed = {})
  {
    int a[3], b[3];
    for (int d = 0; d < 3; ++d)
    {
      a[d] = std::max(0, int(std::floor((lo[d] - this->Image.Origin[d]) / this->Image.Spacing[d])));
      b[d] = std::min(this->Image.Dimensions[d] - 1,
        int(std::ceil((hi[d] - this->Image.Origin[d]) / this->Image.Spacing[d])));
    }
    for (int k = a[2]; k <= b[2]; ++k)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int i = a[0]; i <= b[0]; ++i)
        {
          const Vec p = { this->Image.Origin[0] + i * this->Image.Spacing[0],
            this->Image.Origin[1] + j * this->Image.Spacing[1],
            this->Image.Origin[2] + k * this->Image.Spacing[2] };
          std::uint8_t& v = this->Image.Labels[this->Image.Index(i, j, k)];
          if ((!allowed || allowed(v)) && inside(p))
            v = label;
        }
  }

  void Ellipsoid(const Vec& c, const Vec& r, std::uint8_t label, const Allowed& allowed = {})
  {
    this->Paint(
      { c[0] - r[0], c[1] - r[1], c[2] - r[2] }, { c[0] + r[0], c[1] + r[1], c[2] + r[2] },
      [&](const Vec& p)
      {
        double s = 0.0;
        for (int d = 0; d < 3; ++d)
          s += (p[d] - c[d]) * (p[d] - c[d]) / (r[d] * r[d]);
        return s <= 1.0;
      },
      label, allowed);
  }

  /// A capsule around segment a-b whose radius goes linearly from ra to rb.
  void Capsule(const Vec& a, const Vec& b, double ra, double rb, std::uint8_t label,
    const Allowed& allowed = {})
  {
    if (ra <= 0.0 && rb <= 0.0)
      return;
    const double r = std::max(ra, rb);
    Vec lo, hi, ab;
    for (int d = 0; d < 3; ++d)
    {
      lo[d] = std::min(a[d], b[d]) - r;
      hi[d] = std::max(a[d], b[d]) + r;
      ab[d] = b[d] - a[d];
    }
    const double len2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
    this->Paint(
      lo, hi,
      [&](const Vec& p)
      {
        double t = 0.0;
        for (int d = 0; d < 3; ++d)
          t += (p[d] - a[d]) * ab[d];
        t = len2 > 0.0 ? std::clamp(t / len2, 0.0, 1.0) : 0.0;
        double dist2 = 0.0;
        for (int d = 0; d < 3; ++d)
        {
          const double q = p[d] - (a[d] + t * ab[d]);
          dist2 += q * q;
        }
        const double rt = ra + (rb - ra) * t;
        return rt > 0.0 && dist2 <= rt * rt;
      },
      label, allowed);
  }
};

/// The trunk: elliptic sections (z, half-width, half-depth, centre y) interpolated in z.
struct Trunk
{
  std::vector<std::array<double, 4>> Sections; // increasing z
  bool At(double z, double inset, double& ax, double& ay, double& yc) const
  {
    if (z < this->Sections.front()[0] || z > this->Sections.back()[0])
      return false;
    std::size_t s = 1;
    while (s + 1 < this->Sections.size() && this->Sections[s][0] < z)
      ++s;
    const auto& p = this->Sections[s - 1];
    const auto& q = this->Sections[s];
    const double w = q[0] > p[0] ? (z - p[0]) / (q[0] - p[0]) : 0.0;
    ax = p[1] + w * (q[1] - p[1]) - inset;
    ay = p[2] + w * (q[2] - p[2]) - inset;
    yc = p[3] + w * (q[3] - p[3]);
    return ax > 0.0 && ay > 0.0;
  }
  /// Inside the section at z shrunk by inset, and between the bottom and top shrunk by inset.
  bool Inside(const Vec& p, double inset) const
  {
    if (p[2] < this->Sections.front()[0] + inset || p[2] > this->Sections.back()[0] - inset)
      return false;
    double ax, ay, yc;
    if (!this->At(p[2], inset, ax, ay, yc))
      return false;
    const double x = p[0] / ax, y = (p[1] - yc) / ay;
    return x * x + y * y <= 1.0;
  }
  /// Inside the band between the section shrunk by `outer` and by `inner` (outer < inner).
  bool InBand(const Vec& p, double outer, double inner) const
  {
    return this->Inside(p, outer) && !this->Inside(p, inner);
  }
};
}

meshing::LabelImage ReferenceBodyGrid(const BodyOptions& o)
{
  if (!(o.Height > 0.0) || !std::isfinite(o.Height) || !(o.GirthScale > 0.0) ||
    !std::isfinite(o.GirthScale) || !(o.Spacing > 0.0) || !std::isfinite(o.Spacing))
    throw std::invalid_argument(
      "the reference body needs a positive, finite Height, GirthScale and Spacing");
  if (o.Height / o.Spacing < 20.0)
    throw std::invalid_argument("the spacing leaves fewer than 20 voxels over the height: make "
                                "it smaller than Height / 20");
  const double H = o.Height, G = o.GirthScale;
  // The body's box (arms, toes, heels, trunk depth: see MakeReferenceBody) and a margin.
  const double m = 2.0 * o.Spacing;
  const Vec lo = { -0.175 * H * G - m, std::min(-0.117 * H - 0.025 * H * G, -0.085 * H * G) - m,
    -m };
  const Vec hi = { 0.175 * H * G + m, std::max(0.035 * H + 0.025 * H * G, 0.085 * H * G) + m,
    H + m };
  meshing::LabelImage im;
  double voxels = 1.0;
  for (int d = 0; d < 3; ++d)
  {
    im.Spacing[d] = o.Spacing;
    im.Origin[d] = lo[d];
    im.Dimensions[d] = int(std::ceil((hi[d] - lo[d]) / o.Spacing)) + 1;
    voxels *= im.Dimensions[d];
  }
  if (voxels > 2147483647.0)
    throw std::invalid_argument("the reference body would have more than 2^31 voxels: "
                                "increase the spacing");
  return im;
}

ReferenceBody MakeReferenceBody(const BodyOptions& o)
{
  ReferenceBody body;
  body.Image = ReferenceBodyGrid(o);
  meshing::LabelImage& im = body.Image;
  im.Labels.assign(std::size_t(im.Dimensions[0]) * im.Dimensions[1] * im.Dimensions[2], Background);
  const double H = o.Height, G = o.GirthScale;
  auto L = [&](double f) { return f * H; };     // along the body, and lengths
  auto W = [&](double f) { return f * H * G; }; // transverse sizes and lateral positions
  const double fatTrunk = 15.0 * G, fatLimb = 8.0 * G, fatHead = 4.0 * G;
  Painter paint{ im };

  // The trunk: crotch to the base of the neck (z, half-width, half-depth, centre y).
  Trunk trunk;
  trunk.Sections = { { L(0.470), W(0.080), W(0.055), 0.0 }, { L(0.500), W(0.098), W(0.063), 0.0 },
    { L(0.530), W(0.100), W(0.066), 0.0 }, { L(0.580), W(0.090), W(0.060), 0.0 },
    { L(0.620), W(0.080), W(0.058), 0.0 }, { L(0.720), W(0.087), W(0.068), 0.0 },
    { L(0.790), W(0.092), W(0.064), 0.0 }, { L(0.815), W(0.080), W(0.055), 0.0 },
    { L(0.835), W(0.045), W(0.040), 0.0 } };
  const Vec trunkLo = { -W(0.11), -W(0.08), L(0.46) }, trunkHi = { W(0.11), W(0.08), L(0.84) };

  // Limb axes (right side x < 0), with outer radii at both ends.
  struct Segment
  {
    Vec A, B;
    double RA, RB;
  };
  std::vector<Segment> limbs;
  std::vector<Segment> shoulders; // trunk to upper arm (the deltoid's bulk): one body
  for (double side : { -1.0, 1.0 })
  {
    const Vec hip = { side * W(0.050), 0.0, L(0.530) }, knee = { side * W(0.050), 0.0, L(0.285) },
              ankle = { side * W(0.050), 0.0, L(0.039) };
    const Vec heel = { side * W(0.050), L(0.030), L(0.022) },
              toe = { side * W(0.052), -L(0.110), L(0.015) };
    const Vec shoulder = { side * W(0.125), 0.0, L(0.800) },
              elbow = { side * W(0.135), 0.0, L(0.630) },
              wrist = { side * W(0.140), 0.0, L(0.485) },
              fingers = { side * W(0.140), 0.0, L(0.395) };
    limbs.push_back({ hip, knee, W(0.052), W(0.032) });       // thigh
    limbs.push_back({ knee, ankle, W(0.034), W(0.019) });     // shank
    limbs.push_back({ heel, toe, W(0.021), W(0.016) });       // foot
    limbs.push_back({ shoulder, elbow, W(0.027), W(0.021) }); // upper arm
    limbs.push_back({ elbow, wrist, W(0.022), W(0.015) });    // forearm
    limbs.push_back({ wrist, fingers, W(0.016), W(0.012) });  // hand
    shoulders.push_back({ { side * W(0.075), 0.0, L(0.795) }, shoulder, W(0.032), W(0.027) });
    const char* s = side < 0.0 ? "Right" : "Left";
    body.Landmarks.push_back(
      { std::string(s) + "Hand", { side * W(0.140), 0.0, 0.5 * (wrist[2] + fingers[2]) } });
    body.Landmarks.push_back({ std::string(s) + "Wrist", wrist });
    body.Landmarks.push_back({ std::string(s) + "Foot", { side * W(0.051), -L(0.040), L(0.018) } });
    body.Landmarks.push_back({ std::string(s) + "Ankle", ankle });
    body.Landmarks.push_back({ std::string(s) + "Knee", knee });
    body.Landmarks.push_back({ "HipJoint" + std::string(s), hip });
    body.Landmarks.push_back({ std::string(s) + "Shoulder", shoulder });
    // Points on the body's surface for electrodes (the hand's and wrist's backs face posterior
    // in the anatomical position): mid-hand, wrist, mid-foot instep, shin above the ankle.
    body.Landmarks.push_back({ std::string(s) + "HandDorsum",
      { side * W(0.140), W(0.014), 0.5 * (wrist[2] + fingers[2]) } });
    body.Landmarks.push_back({ std::string(s) + "WristDorsum", { wrist[0], W(0.016), wrist[2] } });
    body.Landmarks.push_back(
      { std::string(s) + "FootDorsum", { side * W(0.051), -L(0.040), L(0.0185) + W(0.0185) } });
    body.Landmarks.push_back(
      { std::string(s) + "AnkleFront", { side * W(0.050), -W(0.0197), L(0.050) } });
  }
  const Vec neckA = { 0.0, W(0.005), L(0.815) }, neckB = { 0.0, W(0.005), L(0.885) };
  const double neckR = W(0.034);
  const Vec head = { 0.0, W(0.005), L(0.935) }, headR = { W(0.046), W(0.057), L(0.066) };
  body.Landmarks.push_back({ "Vertex", { 0.0, W(0.005), L(1.0) } });
  body.Landmarks.push_back({ "Navel", { 0.0, -W(0.058), L(0.600) } });

  // 1. Fat: the whole body; 2. muscle: the body shrunk by the fat thickness.
  for (auto [label, inset, insetLimb, insetHead] :
    { std::tuple{ Fat, 0.0, 0.0, 0.0 }, std::tuple{ Muscle, fatTrunk, fatLimb, fatHead } })
  {
    paint.Paint(
      trunkLo, trunkHi, [&](const Vec& p) { return trunk.Inside(p, inset); }, label);
    for (const auto* segments : { &limbs, &shoulders })
      for (const Segment& s : *segments)
        paint.Capsule(s.A, s.B, s.RA - insetLimb, s.RB - insetLimb, label);
    paint.Capsule(neckA, neckB, neckR - insetLimb, neckR - insetLimb, label);
    paint.Ellipsoid(
      head, { headR[0] - insetHead, headR[1] - insetHead, headR[2] - insetHead }, label);
  }

  // 3. Organs, in the trunk's muscle.
  auto inTrunk = [](std::uint8_t v) { return v == Muscle; };
  for (double side : { -1.0, 1.0 })
  {
    paint.Ellipsoid(
      { side * W(0.045), W(0.006), L(0.735) }, { W(0.034), W(0.050), L(0.062) }, Lung, inTrunk);
    paint.Ellipsoid(
      { side * W(0.040), W(0.036), L(0.615) }, { W(0.016), W(0.012), L(0.030) }, Kidney, inTrunk);
  }
  paint.Ellipsoid({ W(0.012), -W(0.022), L(0.700) }, { W(0.034), W(0.030), L(0.040) }, Heart,
    [](std::uint8_t v) { return v == Muscle || v == Lung; });
  paint.Ellipsoid({ W(0.012), -W(0.022), L(0.702) }, { W(0.020), W(0.017), L(0.024) }, Blood,
    [](std::uint8_t v) { return v == Heart; });
  paint.Ellipsoid(
    { -W(0.035), -W(0.004), L(0.647) }, { W(0.055), W(0.044), L(0.034) }, Liver, inTrunk);
  paint.Ellipsoid(
    { W(0.036), -W(0.022), L(0.652) }, { W(0.030), W(0.024), L(0.032) }, Stomach, inTrunk);
  paint.Ellipsoid(
    { W(0.062), W(0.025), L(0.657) }, { W(0.014), W(0.024), L(0.024) }, Spleen, inTrunk);
  // The colon frames the small intestine: ascending (right), transverse, descending (left).
  const double colonR = W(0.014);
  paint.Capsule({ -W(0.058), -W(0.015), L(0.545) }, { -W(0.058), -W(0.015), L(0.612) }, colonR,
    colonR, Colon, inTrunk);
  paint.Capsule({ -W(0.058), -W(0.015), L(0.612) }, { W(0.058), -W(0.015), L(0.612) }, colonR,
    colonR, Colon, inTrunk);
  paint.Capsule({ W(0.058), -W(0.015), L(0.612) }, { W(0.058), -W(0.015), L(0.545) }, colonR,
    colonR, Colon, inTrunk);
  paint.Ellipsoid(
    { 0.0, -W(0.020), L(0.575) }, { W(0.042), W(0.032), L(0.030) }, SmallIntestine, inTrunk);
  paint.Ellipsoid({ 0.0, -W(0.032), L(0.512) }, { W(0.024), W(0.019), L(0.018) }, Bladder, inTrunk);

  // 4. Bones: limbs (cortical around marrow), spine, ribs, pelvis, skull.
  auto soft = [](std::uint8_t v) { return v != Background && v != Fat; };
  auto longBone = [&](const Vec& a, const Vec& b, double r)
  {
    paint.Capsule(a, b, r, r, CorticalBone, soft);
    paint.Capsule(
      a, b, r - 3.5 * G, r - 3.5 * G, Marrow, [](std::uint8_t v) { return v == CorticalBone; });
  };
  for (std::size_t s = 0; s < limbs.size(); s += 6)
  {
    const Segment &thigh = limbs[s], &shank = limbs[s + 1], &upper = limbs[s + 3],
                  &fore = limbs[s + 4];
    const double side = thigh.A[0] < 0.0 ? -1.0 : 1.0;
    auto shrink = [](const Vec& a, const Vec& b, double f)
    {
      Vec c;
      for (int d = 0; d < 3; ++d)
        c[d] = a[d] + f * (b[d] - a[d]);
      return c;
    };
    longBone(shrink(thigh.A, thigh.B, 0.02), shrink(thigh.A, thigh.B, 0.97), W(0.0085)); // femur
    longBone(shrink(shank.A, shank.B, 0.03), shrink(shank.A, shank.B, 0.95), W(0.0070)); // tibia
    const Vec fib = { side * W(0.013), W(0.006), 0.0 };
    Vec fa = shrink(shank.A, shank.B, 0.08), fb = shrink(shank.A, shank.B, 0.93);
    for (int d = 0; d < 3; ++d)
    {
      fa[d] += fib[d];
      fb[d] += fib[d];
    }
    longBone(fa, fb, W(0.0040));                                                         // fibula
    longBone(shrink(upper.A, upper.B, 0.05), shrink(upper.A, upper.B, 0.96), W(0.0068)); // humerus
    for (double off : { -1.0, 1.0 }) // radius and ulna
    {
      Vec ra = shrink(fore.A, fore.B, 0.04), rb = shrink(fore.A, fore.B, 0.95);
      ra[1] += off * W(0.0065);
      rb[1] += off * W(0.0065);
      longBone(ra, rb, W(0.0042));
    }
  }
  // Spine: a column of vertebral bodies (cancellous in a cortical shell) in front of the back.
  const double spineY = W(0.040), spineR = W(0.016);
  paint.Capsule(
    { 0.0, spineY, L(0.505) }, { 0.0, spineY, L(0.875) }, spineR, spineR, CorticalBone, soft);
  paint.Capsule({ 0.0, spineY, L(0.505) }, { 0.0, spineY, L(0.875) }, spineR - 3.0 * G,
    spineR - 3.0 * G, CancellousBone, [](std::uint8_t v) { return v == CorticalBone; });
  // Ribs: 10 elliptic hoops 4 mm thick, 12 mm under the trunk's muscle surface, open in front.
  for (int r = 0; r < 10; ++r)
  {
    const double z = L(0.650) + r * (L(0.790) - L(0.650)) / 9.0, half = 2.5 * G;
    paint.Paint(
      { -W(0.1), -W(0.08), z - half }, { W(0.1), W(0.08), z + half },
      [&](const Vec& p)
      { return p[1] > -W(0.040) && trunk.InBand(p, fatTrunk + 12.0 * G, fatTrunk + 18.0 * G); },
      CorticalBone, [](std::uint8_t v) { return v == Muscle || v == Lung || v == Liver; });
  }
  // Pelvis: a bony band (cortical, marrow inside) below the iliac crest, open in front except
  // the pubic symphysis.
  paint.Paint(
    { -W(0.1), -W(0.08), L(0.505) }, { W(0.1), W(0.08), L(0.585) },
    [&](const Vec& p)
    {
      const bool front = p[1] < -W(0.030) && std::abs(p[0]) > W(0.012);
      return !front && trunk.InBand(p, fatTrunk + 8.0 * G, fatTrunk + 24.0 * G);
    },
    CorticalBone, soft);
  paint.Paint(
    { -W(0.1), -W(0.08), L(0.505) + 3.0 * G }, { W(0.1), W(0.08), L(0.585) - 3.0 * G },
    [&](const Vec& p) { return trunk.InBand(p, fatTrunk + 11.0 * G, fatTrunk + 21.0 * G); }, Marrow,
    [](std::uint8_t v) { return v == CorticalBone; });
  // The cranium in the upper head: a skull 7 mm thick, 4 mm of CSF, grey matter, white matter
  // (brain about 1.5 L at 1.75 m; ICRP 89's reference adult male brain is 1.45 kg).
  const Vec cranium = { 0.0, W(0.008), L(0.950) };
  const Vec s1 = { W(0.043), W(0.054), L(0.047) };
  paint.Ellipsoid(cranium, s1, CorticalBone, soft);
  const Vec s2 = { s1[0] - 7.0 * G, s1[1] - 7.0 * G, s1[2] - 7.0 * G };
  paint.Ellipsoid(cranium, s2, CerebrospinalFluid, soft);
  const Vec s3 = { s2[0] - 4.0 * G, s2[1] - 4.0 * G, s2[2] - 4.0 * G };
  paint.Ellipsoid(cranium, s3, GreyMatter, soft);
  paint.Ellipsoid(cranium, { 0.75 * s3[0], 0.75 * s3[1], 0.75 * s3[2] }, WhiteMatter, soft);

  // 5. Major arteries and veins: tubes of blood through soft tissue (not through bone).
  auto vessel = [&](const Vec& a, const Vec& b, double r)
  {
    paint.Capsule(a, b, r, r, Blood,
      [](std::uint8_t v)
      { return v != Background && v != CorticalBone && v != Marrow && v != CancellousBone; });
  };
  const double aortaY = spineY - spineR - W(0.014);
  const Vec root = { W(0.008), -W(0.010), L(0.715) }, arch = { W(0.004), W(0.002), L(0.772) },
            descend = { W(0.012), aortaY, L(0.745) }, bifurcation = { W(0.004), aortaY, L(0.575) };
  vessel(root, arch, W(0.0070));
  vessel(arch, descend, W(0.0065));
  vessel(descend, bifurcation, W(0.0055));
  const Vec cavaLow = { -W(0.016), aortaY, L(0.575) },
            cavaHeart = { -W(0.012), -W(0.012), L(0.690) },
            cavaTop = { -W(0.014), -W(0.004), L(0.780) };
  vessel(cavaLow, cavaHeart, W(0.0065));
  vessel(cavaHeart, cavaTop, W(0.0055));
  for (double side : { -1.0, 1.0 })
  {
    const Vec groin = { side * W(0.048), -W(0.020), L(0.520) },
              knee = { side * W(0.045), W(0.012), L(0.300) };
    vessel(bifurcation, groin, W(0.0030)); // iliac artery
    vessel(groin, knee, W(0.0025));        // femoral artery
    const Vec vgroin = { side * W(0.036), -W(0.018), L(0.520) },
              vknee = { side * W(0.036), W(0.014), L(0.300) };
    vessel(cavaLow, vgroin, W(0.0034)); // iliac vein
    vessel(vgroin, vknee, W(0.0028));   // femoral vein
    const Vec armpit = { side * W(0.118), -W(0.004), L(0.780) },
              elbow = { side * W(0.133), -W(0.010), L(0.640) };
    vessel(arch, armpit, W(0.0025));  // subclavian and axillary
    vessel(armpit, elbow, W(0.0018)); // brachial artery
    const Vec varmpit = { side * W(0.116), W(0.006), L(0.782) },
              velbow = { side * W(0.131), W(0.004), L(0.640) };
    vessel(cavaTop, varmpit, W(0.0028)); // subclavian vein
    vessel(varmpit, velbow, W(0.0020));  // brachial vein
  }
  return body;
}
}

// pamtk's reference body: a labeled voxel image of a standing adult built from simple solids
// (ellipsoids, elliptic trunk sections, tapered capsules) placed by published anthropometry.
// Plain C++, no VTK types. Millimetres; LPS axes: x to the subject's left, y posterior, z up
// (the soles at z = 0, the vertex at z = Height).
//
// Proportions: segment heights and widths as fractions of the stature H from Drillis, Contini
// and Bluestein (1964), "Body segment parameters", Artificial Limbs 8:44-66, as reproduced in
// Winter (2009), Biomechanics and Motor Control of Human Movement, 4th ed., Fig. 4.1 (vertex 1,
// chin 0.870, shoulder 0.818, chest 0.720, elbow 0.630, hip 0.530, wrist 0.485, fingertip 0.377,
// knee 0.285, ankle 0.039; shoulder width 0.259, hip width 0.191, chest width 0.174, foot
// length 0.152, foot width 0.055). Girths and depths (neck, chest, waist, arm, thigh, calf) from
// the means of the 2012 US Army anthropometric survey (Gordon et al. 2014, ANSUR II, NATICK/
// TR-15/007), scaled to H; fat 15 mm on the trunk, 8 mm on the limbs, 4 mm on the head. Organ
// positions and sizes are schematic (textbook anatomy), not a segmentation.
#ifndef pamtk_ReferenceBody_h
#define pamtk_ReferenceBody_h

#include "LabelImageMesher.h" // pamtk::meshing::LabelImage

#include "Landmark.h"

#include <array>
#include <string>
#include <vector>

namespace pamtk::sources
{
/// The tissues of the reference body: label -> name of the Gabriel et al. 1996 table.
enum Tissue : std::uint8_t
{
  Background = 0,
  Fat = 1,
  Muscle = 2,
  CorticalBone = 3,
  Marrow = 4,
  GreyMatter = 5,
  WhiteMatter = 6,
  CerebrospinalFluid = 7,
  Lung = 8,
  Heart = 9,
  Blood = 10,
  Liver = 11,
  Kidney = 12,
  Stomach = 13,
  SmallIntestine = 14,
  Colon = 15,
  Bladder = 16,
  Spleen = 17,
  CancellousBone = 18,
  NumberOfTissues = 19
};

/// Names from ../Bioimpedance/Data/gabriel1996_colecole.tsv, indexed by label (0: "Background").
const std::vector<std::string>& TissueNames();

struct BodyOptions
{
  double Height = 1750.0;  ///< stature [mm]
  double GirthScale = 1.0; ///< multiplies every transverse size (width, depth, radius)
  double Spacing = 2.0;    ///< voxel size [mm]
};

/// A named point of the body [mm] (for electrodes and control planes).
using Landmark = pamtk::Landmark;

struct ReferenceBody
{
  meshing::LabelImage Image;
  /// Inside the body (axes, joints): "RightHand", "RightWrist", "RightFoot", "RightAnkle",
  /// "RightKnee", "HipJointRight", "RightShoulder", the left ones, "Vertex", "Navel"; on its
  /// surface, for electrodes: "RightHandDorsum", "RightWristDorsum", "RightFootDorsum",
  /// "RightAnkleFront" and the left ones.
  std::vector<Landmark> Landmarks;
};

/// The voxel grid of the body (Dimensions, Spacing, Origin; no labels). Throws
/// std::invalid_argument for a non-positive or non-finite size, or a spacing that would leave
/// fewer than 20 voxels over the height or more than 2^31 voxels.
meshing::LabelImage ReferenceBodyGrid(const BodyOptions& options);

/// The body on ReferenceBodyGrid(options), with its landmarks. Throws as ReferenceBodyGrid.
ReferenceBody MakeReferenceBody(const BodyOptions& options);
}

#endif

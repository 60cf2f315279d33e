// The conversion layer between VTK's tetrahedral grids and the cores' pamtk::TetMesh
// (Common/Core/TetMesh.h), shared by every adapter that reads or writes a tet mesh: the
// checks (linear tets only, finite points, a material per tet), the orientation and the flat-tet
// test are written once, here. As pamtkInputChecks.h, readers return false with the whole message
// in `error` for the adapter's vtkErrorMacro.
#ifndef pamtkTetMeshConversion_h
#define pamtkTetMeshConversion_h

#include "TetMesh.h"
#include "pamtkFiltersModule.h"

#include <string>

class vtkDataSet;
class vtkUnstructuredGrid;

namespace pamtk
{
struct TetReadOptions
{
  /// The cell array of material labels (one component, finite); null: none read.
  const char* MaterialArray = "Material";
  /// Positively orient every tet (swapping its last two points where its volume is negative).
  bool Orient = true;
  /// A flat tet (MeasureTet(...).Flat()) is an error naming it (it has no orientation to trust).
  bool FlatIsError = true;
  /// Points are multiplied by this (e.g. 1e-3: mm -> m).
  double LengthUnit = 1.0;
};

/// Reads `input` into `mesh`: false, naming the problem and its fix, for no cells or points, a
/// cell that is not a linear tet, a non-finite point, a missing or non-finite material array
/// (when MaterialArray is set), or (FlatIsError) a flat tet.
PAMTKFILTERS_EXPORT bool ReadTetMesh(vtkUnstructuredGrid* input, TetMesh& mesh, std::string& error,
  const TetReadOptions& options = {});

/// Writes `mesh` into `output`: double points, VTK_TETRA cells in the mesh's order, the int cell
/// array `materialArray` (the active scalars) when the mesh has materials.
PAMTKFILTERS_EXPORT void WriteTetMesh(
  const TetMesh& mesh, vtkUnstructuredGrid* output, const char* materialArray = "Material");

/// " 'name'" of `label` in the field data TissueNames of `data` (a string array indexed by
/// label), or "" when it has none: for messages that name a material.
PAMTKFILTERS_EXPORT std::string TissueNameSuffix(vtkDataSet* data, int label);
}

#endif

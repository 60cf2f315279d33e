// The whole mesh on every rank from the pieces ParaView's distributed pipeline gives the ranks of
// `mpirun -np N pvbatch`: for adapters whose core needs the whole mesh on each rank (the
// bioimpedance solver's distributed solve partitions it itself). The pieces' cells, ghost cells
// left out, are appended in rank order; their points are merged by the point data's global ids
// when every piece has them, else by identical coordinates (the pieces of one mesh share their
// boundary points exactly); cell and field data follow. Ranks that all hold the same data (a
// source that ignores the piece request) are recognised and not appended.
#ifndef pamtkPieceGathering_h
#define pamtkPieceGathering_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkDataSet;
class vtkInformation;
class vtkMultiProcessController;
class vtkUnstructuredGrid;

namespace pamtk
{
/// The controller of a pipeline split into pieces among several ranks (`outInfo` asks for one
/// of several pieces and the global controller has more than one process), else null.
vtkMultiProcessController* PieceController(vtkInformation* outInfo);

struct GatheredMesh
{
  vtkSmartPointer<vtkUnstructuredGrid> Whole;
  bool Replicated = false;             ///< every rank held the whole mesh already (Whole = it)
  std::vector<vtkIdType> PointOfPiece; ///< this rank's piece's point -> the whole's
  std::vector<vtkIdType> CellOfPiece;  ///< its cell -> the whole's (ghost cells: their owner's)
};

/// Collective on the controller. False, with the whole message in `error`, when the pieces'
/// cell arrays differ (or a piece cell's points do not make one of the whole's cells).
bool GatherPieces(vtkUnstructuredGrid* piece, vtkMultiProcessController* controller,
  GatheredMesh& gathered, std::string& error);

/// `output` (a shallow copy of the piece) gets the point and cell arrays that `whole` has and the
/// piece has not, each tuple from its point or cell in the whole, and `whole`'s field data.
void ScatterToPiece(vtkDataSet* whole, const GatheredMesh& gathered, vtkDataSet* output);
}

#endif

#include "pamtkPieceGathering.h"

#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <unordered_map>

namespace pamtk
{
namespace
{
/// The piece's cells that are its own (no DUPLICATECELL ghost flag), with all its points.
vtkSmartPointer<vtkUnstructuredGrid> OwnCells(vtkUnstructuredGrid* piece, std::vector<char>& own)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  const vtkIdType cells = piece->GetNumberOfCells();
  vtkUnsignedCharArray* ghosts = piece->GetCellGhostArray();
  own.assign(std::size_t(cells), 1);
  for (vtkIdType c = 0; ghosts && c < cells; ++c)
    own[std::size_t(c)] = (ghosts->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL) == 0;
  grid->SetPoints(piece->GetPoints());
  grid->GetPointData()->ShallowCopy(piece->GetPointData());
  grid->GetFieldData()->ShallowCopy(piece->GetFieldData());
  grid->Allocate(cells);
  vtkCellData* from = piece->GetCellData();
  vtkCellData* to = grid->GetCellData();
  to->CopyAllocate(from, cells);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cells; ++c)
    if (own[std::size_t(c)])
    {
      piece->GetCellPoints(c, ids);
      to->CopyData(from, c, grid->InsertNextCell(piece->GetCellType(c), ids));
    }
  if (vtkDataArray* flags = to->GetArray(vtkDataSetAttributes::GhostArrayName()))
    to->RemoveArray(flags->GetName());
  return grid;
}

/// Sizes and sums, to tell whether two ranks hold the same data.
std::array<double, 4> Signature(vtkDataSet* d)
{
  std::array<double, 4> s{ double(d->GetNumberOfPoints()), double(d->GetNumberOfCells()), 0, 0 };
  for (vtkIdType p = 0; p < d->GetNumberOfPoints(); ++p)
  {
    double x[3];
    d->GetPoint(p, x);
    s[2] += x[0] + 2.0 * x[1] + 3.0 * x[2];
  }
  for (vtkIdType c = 0; c < d->GetNumberOfCells(); ++c)
    s[3] += double(d->GetCellType(c)) * double(c % 7 + 1);
  return s;
}

struct CoordinateHash
{
  std::size_t operator()(const std::array<double, 3>& x) const
  {
    std::size_t h = 0;
    for (double v : x)
    {
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      h = h * 1000003u ^ std::hash<std::uint64_t>()(bits);
    }
    return h;
  }
};
}

vtkMultiProcessController* PieceController(vtkInformation* outInfo)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!controller || controller->GetNumberOfProcesses() < 2 || !outInfo ||
    !outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) ||
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) < 2)
    return nullptr;
  return controller;
}

bool GatherPieces(vtkUnstructuredGrid* piece, vtkMultiProcessController* controller,
  GatheredMesh& gathered, std::string& error)
{
  const int rank = controller->GetLocalProcessId(), ranks = controller->GetNumberOfProcesses();
  std::vector<char> own;
  vtkSmartPointer<vtkUnstructuredGrid> mine = OwnCells(piece, own);
  // The same data on every rank: nothing to append.
  const std::array<double, 4> signature = Signature(mine);
  std::array<double, 4> low{}, high{};
  controller->AllReduce(signature.data(), low.data(), 4, vtkCommunicator::MIN_OP);
  controller->AllReduce(signature.data(), high.data(), 4, vtkCommunicator::MAX_OP);
  const vtkIdType np = piece->GetNumberOfPoints(), nc = piece->GetNumberOfCells();
  if (low == high)
  {
    gathered.Whole = piece;
    gathered.Replicated = true;
    gathered.PointOfPiece.resize(std::size_t(np));
    gathered.CellOfPiece.resize(std::size_t(nc));
    for (vtkIdType p = 0; p < np; ++p)
      gathered.PointOfPiece[std::size_t(p)] = p;
    for (vtkIdType c = 0; c < nc; ++c)
      gathered.CellOfPiece[std::size_t(c)] = c;
    return true;
  }
  std::vector<vtkSmartPointer<vtkDataObject>> all;
  controller->AllGather(mine, all);
  std::vector<vtkUnstructuredGrid*> pieces;
  for (auto& object : all)
    pieces.push_back(vtkUnstructuredGrid::SafeDownCast(object));
  if (int(pieces.size()) != ranks ||
    std::any_of(pieces.begin(), pieces.end(), [](vtkUnstructuredGrid* g) { return !g; }))
  {
    error = "The ranks' pieces of the mesh could not be gathered (not all are unstructured "
            "grids): give the filter a vtkUnstructuredGrid on every rank.";
    return false;
  }
  // The first piece with cells gives the arrays every piece must have and the field data.
  vtkUnstructuredGrid* first = pieces[0];
  for (vtkUnstructuredGrid* g : pieces)
    if (g->GetNumberOfCells() > 0)
    {
      first = g;
      break;
    }
  bool byIds = true;
  vtkIdType totalPoints = 0, totalCells = 0;
  for (vtkUnstructuredGrid* g : pieces)
  {
    byIds = byIds && (g->GetNumberOfPoints() == 0 || g->GetPointData()->GetGlobalIds());
    totalPoints += g->GetNumberOfPoints();
    totalCells += g->GetNumberOfCells();
    if (g->GetNumberOfCells() == 0)
      continue;
    vtkCellData* a = g->GetCellData();
    vtkCellData* b = first->GetCellData();
    bool same = a->GetNumberOfArrays() == b->GetNumberOfArrays();
    for (int k = 0; same && k < b->GetNumberOfArrays(); ++k)
    {
      vtkAbstractArray* x = b->GetAbstractArray(k);
      vtkAbstractArray* y = a->GetAbstractArray(x->GetName());
      same = y && y->GetDataType() == x->GetDataType() &&
        y->GetNumberOfComponents() == x->GetNumberOfComponents();
    }
    if (!same)
    {
      error = "The ranks' pieces of the mesh have different cell arrays: give every piece the "
              "same arrays (Material, ElectrodeId, ...).";
      return false;
    }
  }
  auto whole = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->Allocate(totalPoints);
  whole->Allocate(totalCells);
  vtkCellData* to = whole->GetCellData();
  to->CopyAllocate(first->GetCellData(), totalCells);
  whole->GetFieldData()->ShallowCopy(first->GetFieldData());
  std::unordered_map<vtkIdType, vtkIdType> byId;
  std::unordered_map<std::array<double, 3>, vtkIdType, CoordinateHash> byPosition;
  std::vector<vtkIdType> offsets(std::size_t(ranks) + 1, 0);
  std::vector<vtkIdType> map;
  vtkNew<vtkIdList> ids;
  for (int r = 0; r < ranks; ++r)
  {
    vtkUnstructuredGrid* g = pieces[std::size_t(r)];
    vtkDataArray* global = byIds ? g->GetPointData()->GetGlobalIds() : nullptr;
    map.assign(std::size_t(g->GetNumberOfPoints()), -1);
    for (vtkIdType p = 0; p < g->GetNumberOfPoints(); ++p)
    {
      std::array<double, 3> x;
      g->GetPoint(p, x.data());
      vtkIdType& at = global
        ? byId.try_emplace(vtkIdType(global->GetComponent(p, 0)), -1).first->second
        : byPosition.try_emplace(x, -1).first->second;
      if (at < 0)
        at = points->InsertNextPoint(x.data());
      map[std::size_t(p)] = at;
    }
    if (r == rank)
      gathered.PointOfPiece.assign(map.begin(), map.end());
    vtkCellData* from = g->GetCellData();
    for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c)
    {
      g->GetCellPoints(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
        ids->SetId(k, map[std::size_t(ids->GetId(k))]);
      to->CopyData(from, c, whole->InsertNextCell(g->GetCellType(c), ids));
    }
    offsets[std::size_t(r) + 1] = offsets[std::size_t(r)] + g->GetNumberOfCells();
  }
  whole->SetPoints(points);
  // This rank's cells: its own in order; each ghost cell is the whole's cell with its points.
  gathered.CellOfPiece.assign(std::size_t(nc), -1);
  vtkIdType next = offsets[std::size_t(rank)];
  std::map<std::vector<vtkIdType>, vtkIdType> cellOfPoints;
  if (std::find(own.begin(), own.end(), 0) != own.end())
    for (vtkIdType c = 0; c < whole->GetNumberOfCells(); ++c)
    {
      whole->GetCellPoints(c, ids);
      std::vector<vtkIdType> key(ids->begin(), ids->end());
      std::sort(key.begin(), key.end());
      cellOfPoints.emplace(std::move(key), c);
    }
  for (vtkIdType c = 0; c < nc; ++c)
  {
    if (own[std::size_t(c)])
    {
      gathered.CellOfPiece[std::size_t(c)] = next++;
      continue;
    }
    piece->GetCellPoints(c, ids);
    std::vector<vtkIdType> key;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      key.push_back(gathered.PointOfPiece[std::size_t(ids->GetId(k))]);
    std::sort(key.begin(), key.end());
    const auto it = cellOfPoints.find(key);
    if (it == cellOfPoints.end())
    {
      error = "Ghost cell " + std::to_string(c) + " of rank " + std::to_string(rank) +
        "'s piece is no rank's own cell: the pieces do not make one mesh.";
      return false;
    }
    gathered.CellOfPiece[std::size_t(c)] = it->second;
  }
  gathered.Whole = whole;
  return true;
}

void ScatterToPiece(vtkDataSet* whole, const GatheredMesh& gathered, vtkDataSet* output)
{
  auto scatter =
    [](vtkDataSetAttributes* from, vtkDataSetAttributes* to, const std::vector<vtkIdType>& index)
  {
    for (int k = 0; k < from->GetNumberOfArrays(); ++k)
    {
      vtkAbstractArray* source = from->GetAbstractArray(k);
      if (!source->GetName() || to->GetAbstractArray(source->GetName()))
        continue;
      vtkSmartPointer<vtkAbstractArray> piece = vtk::TakeSmartPointer(source->NewInstance());
      piece->SetName(source->GetName());
      piece->SetNumberOfComponents(source->GetNumberOfComponents());
      piece->SetNumberOfTuples(vtkIdType(index.size()));
      for (std::size_t i = 0; i < index.size(); ++i)
        piece->SetTuple(vtkIdType(i), index[i], source);
      to->AddArray(piece);
    }
  };
  scatter(whole->GetPointData(), output->GetPointData(), gathered.PointOfPiece);
  scatter(whole->GetCellData(), output->GetCellData(), gathered.CellOfPiece);
  output->GetFieldData()->ShallowCopy(whole->GetFieldData());
}
}

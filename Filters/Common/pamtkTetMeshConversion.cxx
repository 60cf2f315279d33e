#include "pamtkTetMeshConversion.h"

#include "LargeArrays.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <sstream>

namespace pamtk
{
std::string TissueNameSuffix(vtkDataSet* data, int label)
{
  auto* names = data
    ? vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("TissueNames"))
    : nullptr;
  if (!names || label < 0 || label >= names->GetNumberOfValues() || names->GetValue(label).empty())
    return {};
  return " '" + names->GetValue(label) + "'";
}

bool ReadTetMesh(
  vtkUnstructuredGrid* input, TetMesh& mesh, std::string& error, const TetReadOptions& options)
{
  if (!input || input->GetNumberOfCells() == 0 || !input->GetPoints() ||
    input->GetNumberOfPoints() == 0)
  {
    error = "The input has no cells: give a tetrahedral mesh (e.g. from "
            "vtkLabelImageTetrahedralMesher).";
    return false;
  }
  const vtkIdType nCells = input->GetNumberOfCells();
  const vtkIdType nPoints = input->GetNumberOfPoints();
  vtkDataArray* material = nullptr;
  if (options.MaterialArray)
  {
    material = input->GetCellData()->GetArray(options.MaterialArray);
    if (!material || material->GetNumberOfComponents() != 1)
    {
      error = std::string("The input has no one-component cell data ") + options.MaterialArray +
        ": give each tet its material label.";
      return false;
    }
  }
  AssignLarge(mesh.Points, std::size_t(nPoints));
  // The arrays read directly where their type is known (float or double points, the cell
  // array's 32- or 64-bit offsets and connectivity) instead of a virtual call per point, cell type
  // and cell.
  const auto readPoints = [&](auto get) -> bool
  {
    for (vtkIdType p = 0; p < nPoints; ++p)
    {
      double x[3];
      get(p, x);
      if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
      {
        std::ostringstream m;
        m << "Point " << p << " of the input is not finite (" << x[0] << ", " << x[1] << ", "
          << x[2] << "): remove or repair it.";
        error = m.str();
        return false;
      }
      for (int d = 0; d < 3; ++d)
        mesh.Points[std::size_t(p)][std::size_t(d)] = x[d] * options.LengthUnit;
    }
    return true;
  };
  vtkDataArray* coordinates = input->GetPoints()->GetData();
  const auto fromArray = [](const auto* values)
  {
    return [values](vtkIdType p, double x[3])
    {
      for (int d = 0; d < 3; ++d)
        x[d] = double(values[3 * p + d]);
    };
  };
  bool pointsRead;
  if (auto* doubles = vtkDoubleArray::FastDownCast(coordinates))
    pointsRead = readPoints(fromArray(doubles->GetPointer(0)));
  else if (auto* floats = vtkFloatArray::FastDownCast(coordinates))
    pointsRead = readPoints(fromArray(floats->GetPointer(0)));
  else
    pointsRead = readPoints([&](vtkIdType p, double x[3]) { input->GetPoint(p, x); });
  if (!pointsRead)
    return false;
  AssignLarge(mesh.Tets, std::size_t(nCells));
  AssignLarge(mesh.Materials, material ? std::size_t(nCells) : 0, 0);
  const unsigned char* types = input->GetCellTypesArray()->GetPointer(0);
  vtkCellArray* cellArray = input->GetCells();
  const auto readCells = [&](const auto* offsets, const auto* connectivity) -> bool
  {
    for (vtkIdType c = 0; c < nCells; ++c)
    {
      if (types[c] != VTK_TETRA)
      {
        error = "Cell " + std::to_string(c) + " is not a linear tetrahedron (VTK cell type " +
          std::to_string(int(types[c])) +
          "): give a tetrahedral mesh (vtkDataSetTriangleFilter tetrahedralizes others, or mesh "
          "with vtkLabelImageTetrahedralMesher).";
        return false;
      }
      const vtkIdType n = vtkIdType(offsets[c + 1] - offsets[c]);
      if (n != 4)
      {
        error = "Cell " + std::to_string(c) + " is a tetrahedron of " + std::to_string(n) +
          " points: a broken cell array; write the mesh again (each VTK_TETRA has 4 points).";
        return false;
      }
      const auto* ids = connectivity + offsets[c];
      auto& t = mesh.Tets[std::size_t(c)];
      for (int a = 0; a < 4; ++a)
      {
        if (ids[a] < 0 || ids[a] >= nPoints)
        {
          error = "Cell " + std::to_string(c) + " has the point id " + std::to_string(ids[a]) +
            ", outside the input's " + std::to_string(nPoints) + " points: repair the cell array.";
          return false;
        }
        t[std::size_t(a)] = int(ids[a]);
      }
      if (material)
      {
        const double m = material->GetComponent(c, 0);
        if (!std::isfinite(m))
        {
          error = "Tuple " + std::to_string(c) + " of the array " + options.MaterialArray +
            " is not finite: give every tet a material label.";
          return false;
        }
        mesh.Materials[std::size_t(c)] = int(m);
      }
      if (!options.Orient && !options.FlatIsError)
        continue;
      const TetMeasure measure = MeasureTet(mesh, std::size_t(c));
      if (options.FlatIsError && measure.Flat())
      {
        const double unit = options.LengthUnit;
        std::ostringstream m;
        m << "Cell " << c;
        if (material)
          m << " (" << options.MaterialArray << " " << mesh.Materials[std::size_t(c)]
            << TissueNameSuffix(input, mesh.Materials[std::size_t(c)]) << ")";
        m << " is flat: volume " << measure.SixVolume / 6.0 / (unit * unit * unit)
          << " (input units^3) for a longest edge of " << measure.LongestEdge / unit
          << ", under the relative tolerance 6 V <= " << FlatTetTolerance
          << " x edge^3. Remove or repair flat tets (e.g. re-mesh, or vtkTetrahedralMeshQuality "
             "to find them).";
        error = m.str();
        return false;
      }
      if (options.Orient && measure.SixVolume < 0.0)
        std::swap(t[2], t[3]);
    }
    return true;
  };
  return cellArray->IsStorage64Bit() ? readCells(cellArray->GetOffsetsArray64()->GetPointer(0),
                                         cellArray->GetConnectivityArray64()->GetPointer(0))
                                     : readCells(cellArray->GetOffsetsArray32()->GetPointer(0),
                                         cellArray->GetConnectivityArray32()->GetPointer(0));
}

void WriteTetMesh(const TetMesh& mesh, vtkUnstructuredGrid* output, const char* materialArray)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vtkIdType(mesh.Points.size()));
  for (std::size_t p = 0; p < mesh.Points.size(); ++p)
    points->SetPoint(vtkIdType(p), mesh.Points[p].data());
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(vtkIdType(mesh.Tets.size()), vtkIdType(4 * mesh.Tets.size()));
  for (const auto& t : mesh.Tets)
  {
    const vtkIdType ids[4] = { t[0], t[1], t[2], t[3] };
    cells->InsertNextCell(4, ids);
  }
  output->SetPoints(points);
  output->SetCells(VTK_TETRA, cells);
  if (!mesh.Materials.empty() && materialArray)
  {
    vtkNew<vtkIntArray> material;
    material->SetName(materialArray);
    material->SetNumberOfTuples(vtkIdType(mesh.Materials.size()));
    for (std::size_t t = 0; t < mesh.Materials.size(); ++t)
      material->SetValue(vtkIdType(t), mesh.Materials[t]);
    output->GetCellData()->AddArray(material);
    output->GetCellData()->SetActiveScalars(materialArray);
  }
}
}

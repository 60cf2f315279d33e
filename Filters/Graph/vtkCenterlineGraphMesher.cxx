#include "vtkCenterlineGraphMesher.h"

#include "GraphMesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkCenterlineGraphMesher);

vtkCenterlineGraphMesher::vtkCenterlineGraphMesher()
{
  this->SetRadiusArrayName("MaximumInscribedSphereRadius");
}

vtkCenterlineGraphMesher::~vtkCenterlineGraphMesher()
{
  this->SetRadiusArrayName(nullptr);
}

namespace
{
/// Shortest distance along the mesh from any of the sources (Dijkstra).
std::vector<double> DistanceFromSources(vtkPolyData* mesh, const std::vector<vtkIdType>& sources)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  std::vector<std::vector<std::pair<vtkIdType, double>>> neighbours(n);
  vtkCellArray* lines = mesh->GetLines();
  vtkNew<vtkIdList> ids;
  lines->InitTraversal();
  while (lines->GetNextCell(ids))
  {
    for (vtkIdType i = 1; i < ids->GetNumberOfIds(); ++i)
    {
      double a[3], b[3];
      mesh->GetPoint(ids->GetId(i - 1), a);
      mesh->GetPoint(ids->GetId(i), b);
      const double d = std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      neighbours[ids->GetId(i - 1)].emplace_back(ids->GetId(i), d);
      neighbours[ids->GetId(i)].emplace_back(ids->GetId(i - 1), d);
    }
  }
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, vtkIdType>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (vtkIdType s : sources)
  {
    distance[s] = 0.0;
    queue.emplace(0.0, s);
  }
  while (!queue.empty())
  {
    const auto [d, p] = queue.top();
    queue.pop();
    if (d > distance[p])
      continue;
    for (const auto& [q, w] : neighbours[p])
    {
      if (d + w < distance[q])
      {
        distance[q] = d + w;
        queue.emplace(distance[q], q);
      }
    }
  }
  for (double& d : distance) // points of components without a source
    if (!std::isfinite(d))
      d = -1.0;
  return distance;
}
}

namespace
{
/// A graph edge: its polyline, radii and input point ids, its end points (the nodes).
struct Edge
{
  std::vector<pamtk::Vec3> Points;
  std::vector<double> Radii;
  std::vector<vtkIdType> Ids;
  vtkIdType Start, End;
};

/// The graph's edges (false, with `error`, for an edge of fewer than 2 points or a non-finite
/// point or radius); each end point gets an entry in nodeOfPoint.
bool ReadEdges(vtkPolyData* input, vtkDataArray* radius, std::vector<Edge>& edges,
  std::map<vtkIdType, vtkIdType>& nodeOfPoint, std::string& error)
{
  vtkCellArray* lines = input->GetLines();
  vtkNew<vtkIdList> ids;
  lines->InitTraversal();
  while (lines->GetNextCell(ids))
  {
    const vtkIdType cell = static_cast<vtkIdType>(edges.size());
    if (ids->GetNumberOfIds() < 2)
    {
      error = "Edge " + std::to_string(cell) + " has " + std::to_string(ids->GetNumberOfIds()) +
        " point(s): every graph edge needs at least 2.";
      return false;
    }
    Edge edge;
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      pamtk::Vec3 a;
      input->GetPoint(ids->GetId(i), a.data());
      const double r = radius->GetTuple1(ids->GetId(i));
      if (!std::isfinite(a[0] + a[1] + a[2]) || !std::isfinite(r))
      {
        error = "Edge " + std::to_string(cell) + " has a non-finite point or radius (point id " +
          std::to_string(ids->GetId(i)) + "): clean the graph first.";
        return false;
      }
      edge.Points.push_back(a);
      edge.Radii.push_back(r);
      edge.Ids.push_back(ids->GetId(i));
    }
    edge.Start = ids->GetId(0);
    edge.End = ids->GetId(ids->GetNumberOfIds() - 1);
    nodeOfPoint.emplace(edge.Start, 0);
    nodeOfPoint.emplace(edge.End, 0);
    edges.push_back(std::move(edge));
  }

  return true;
}

/// Point data Abscissa: the distance along the mesh from the nearest inlet (a degree-1 start
/// node; none: node 0).
void WriteAbscissa(const std::vector<Edge>& edges, std::map<vtkIdType, int>& degree,
  std::map<vtkIdType, vtkIdType>& nodeOfPoint, vtkPolyData* output)
{
  std::vector<vtkIdType> inlets;
  for (const Edge& edge : edges)
  {
    if (degree[edge.Start] == 1)
      inlets.push_back(nodeOfPoint[edge.Start]);
  }
  if (inlets.empty())
    inlets.push_back(0);
  const std::vector<double> distance = DistanceFromSources(output, inlets);
  vtkNew<vtkDoubleArray> abscissa;
  abscissa->SetName("Abscissa");
  abscissa->SetNumberOfTuples(static_cast<vtkIdType>(distance.size()));
  for (std::size_t i = 0; i < distance.size(); ++i)
    abscissa->SetValue(static_cast<vtkIdType>(i), distance[i]);
  output->GetPointData()->AddArray(abscissa);
}

}

int vtkCenterlineGraphMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || input->GetNumberOfLines() == 0)
  {
    vtkErrorMacro("The input graph has no edges: connect the graph output (port 0) of "
                  "vtkCenterlineGraphBuilder.");
    return 0;
  }
  vtkDataArray* radius =
    this->RadiusArrayName ? input->GetPointData()->GetArray(this->RadiusArrayName) : nullptr;
  if (!radius || radius->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("The input graph has no one-component point array '"
      << (this->RadiusArrayName ? this->RadiusArrayName : "(null)")
      << "' of radii: set RadiusArrayName to the graph's radius array.");
    return 0;
  }

  // 1. The edges; the end points of the cells are the graph nodes.
  std::vector<Edge> edges;
  std::map<vtkIdType, vtkIdType> nodeOfPoint; // input point id -> output point id
  if (std::string error; !ReadEdges(input, radius, edges, nodeOfPoint, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }

  // The node count the settings ask for, before allocating it (MinimumNodesPerEdge or
  // MaximumSpacing can ask for more nodes than a machine holds).
  double requested = 0.0;
  try
  {
    for (const Edge& edge : edges)
      requested += pamtk::NumberOfSegments(pamtk::PolylineLength(edge.Points), this->MaximumSpacing,
                     this->MinimumNodesPerEdge) +
        1.0;
  }
  catch (const std::invalid_argument& e)
  {
    vtkErrorMacro("Graph mesh: " << e.what() << ".");
    return 0;
  }
  if (!(requested <= pamtk::MaximumSegmentsPerEdge))
  {
    vtkErrorMacro("MaximumSpacing " << this->MaximumSpacing << " and MinimumNodesPerEdge "
                                    << this->MinimumNodesPerEdge << " ask for " << requested
                                    << " nodes in all, more than " << pamtk::MaximumSegmentsPerEdge
                                    << ": raise the spacing or lower the node count.");
    return 0;
  }

  // All input point data (radius included) is carried over: copied at the graph nodes,
  // interpolated linearly in arc length between the input points elsewhere.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkPointData* outPD = output->GetPointData();
  outPD->InterpolateAllocate(input->GetPointData());
  vtkNew<vtkIntArray> nodeIds;
  nodeIds->SetName("NodeId");
  for (auto& [pointId, node] : nodeOfPoint)
  {
    node = points->InsertNextPoint(input->GetPoint(pointId));
    outPD->CopyData(input->GetPointData(), pointId, node);
    nodeIds->InsertNextValue(static_cast<int>(node));
  }

  vtkNew<vtkCellArray> outLines;
  vtkNew<vtkDoubleArray> spacing;
  spacing->SetName("NodeSpacing");
  vtkNew<vtkIntArray> segments;
  segments->SetName("NumberOfSegments");
  std::map<vtkIdType, int> degree;
  try
  {
    for (std::size_t e = 0; e < edges.size(); ++e)
    {
      const Edge& edge = edges[e];
      const pamtk::ResampledEdge mesh = pamtk::ResampleEdge(
        edge.Points, edge.Radii, this->MaximumSpacing, this->MinimumNodesPerEdge);
      const vtkIdType n = static_cast<vtkIdType>(mesh.Points.size());
      outLines->InsertNextCell(n);
      outLines->InsertCellPoint(nodeOfPoint[edge.Start]);
      for (vtkIdType i = 1; i + 1 < n; ++i)
      {
        const vtkIdType id = points->InsertNextPoint(mesh.Points[i].data());
        const int k = mesh.Segments[i];
        outPD->InterpolateEdge(
          input->GetPointData(), id, edge.Ids[k], edge.Ids[k + 1], mesh.Weights[i]);
        outLines->InsertCellPoint(id);
        nodeIds->InsertNextValue(-1);
      }
      outLines->InsertCellPoint(nodeOfPoint[edge.End]);
      spacing->InsertNextValue(mesh.Spacing);
      segments->InsertNextValue(static_cast<int>(n - 1));
      ++degree[edge.Start];
      ++degree[edge.End];
      this->UpdateProgress(0.8 * double(e + 1) / double(edges.size()));
    }
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro("Cannot mesh the graph: " << error.what());
    return 0;
  }

  output->SetPoints(points);
  output->SetLines(outLines);
  output->GetCellData()->ShallowCopy(input->GetCellData());
  output->GetCellData()->AddArray(spacing);
  output->GetCellData()->AddArray(segments);
  output->GetPointData()->AddArray(nodeIds);
  output->GetPointData()->SetActiveScalars(this->RadiusArrayName);

  WriteAbscissa(edges, degree, nodeOfPoint, output);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCenterlineGraphMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumSpacing: " << this->MaximumSpacing << "\n";
  os << indent << "MinimumNodesPerEdge: " << this->MinimumNodesPerEdge << "\n";
  os << indent << "RadiusArrayName: " << (this->RadiusArrayName ? this->RadiusArrayName : "(none)")
     << "\n";
}

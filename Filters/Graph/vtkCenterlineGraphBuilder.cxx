#include "vtkCenterlineGraphBuilder.h"

#include "CenterlineGraph.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkCenterlineGraphBuilder);

vtkCenterlineGraphBuilder::vtkCenterlineGraphBuilder()
{
  this->SetNumberOfOutputPorts(3);
  this->SetRadiusArrayName("MaximumInscribedSphereRadius");
  this->SetCenterlineIdsArrayName("CenterlineIds");
  this->SetTractIdsArrayName("TractIds");
  this->SetGroupIdsArrayName("GroupIds");
  this->SetBlankingArrayName("Blanking");
}

vtkCenterlineGraphBuilder::~vtkCenterlineGraphBuilder()
{
  this->SetRadiusArrayName(nullptr);
  this->SetCenterlineIdsArrayName(nullptr);
  this->SetTractIdsArrayName(nullptr);
  this->SetGroupIdsArrayName(nullptr);
  this->SetBlankingArrayName(nullptr);
}

namespace
{
vtkSmartPointer<vtkIntArray> NewIntArray(const char* name, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}

vtkSmartPointer<vtkDoubleArray> NewDoubleArray(const char* name, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}

void WriteGraph(const pamtk::VascularGraph& graph, const char* radiusName, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> radius;
  radius->SetName(radiusName);
  for (const pamtk::GraphNode& node : graph.Nodes) // node k is point k
  {
    points->InsertNextPoint(node.Position.data());
    radius->InsertNextValue(node.Radius);
  }
  const vtkIdType edges = static_cast<vtkIdType>(graph.Edges.size());
  vtkNew<vtkCellArray> lines;
  auto edgeId = NewIntArray("EdgeId", edges);
  auto startId = NewIntArray("StartNodeId", edges);
  auto endId = NewIntArray("EndNodeId", edges);
  auto length = NewDoubleArray("Length", edges);
  auto meanRadius = NewDoubleArray("MeanRadius", edges);
  for (vtkIdType e = 0; e < edges; ++e)
  {
    const pamtk::GraphEdge& edge = graph.Edges[e];
    const vtkIdType n = static_cast<vtkIdType>(edge.Points.size());
    lines->InsertNextCell(n);
    lines->InsertCellPoint(edge.StartNode);
    for (vtkIdType i = 1; i + 1 < n; ++i)
    {
      lines->InsertCellPoint(points->InsertNextPoint(edge.Points[i].data()));
      radius->InsertNextValue(edge.Radii[i]);
    }
    lines->InsertCellPoint(edge.EndNode);
    edgeId->SetValue(e, static_cast<int>(e));
    startId->SetValue(e, edge.StartNode);
    endId->SetValue(e, edge.EndNode);
    length->SetValue(e, edge.Length());
    meanRadius->SetValue(e, edge.MeanRadius());
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetPointData()->AddArray(radius);
  output->GetPointData()->SetActiveScalars(radiusName);
  for (vtkDataArray* a : { static_cast<vtkDataArray*>(edgeId), static_cast<vtkDataArray*>(startId),
         static_cast<vtkDataArray*>(endId), static_cast<vtkDataArray*>(length),
         static_cast<vtkDataArray*>(meanRadius) })
  {
    output->GetCellData()->AddArray(a);
  }
  auto components = NewIntArray("NumberOfComponents", 1);
  components->SetValue(0, graph.NumberOfComponents);
  auto ignored =
    NewIntArray("IgnoredCenterlines", static_cast<vtkIdType>(graph.IgnoredCenterlines.size()));
  for (std::size_t i = 0; i < graph.IgnoredCenterlines.size(); ++i)
    ignored->SetValue(static_cast<vtkIdType>(i), graph.IgnoredCenterlines[i]);
  output->GetFieldData()->AddArray(components);
  output->GetFieldData()->AddArray(ignored);
}

void WriteNodes(const pamtk::VascularGraph& graph, const char* radiusName, vtkPolyData* output)
{
  const vtkIdType n = static_cast<vtkIdType>(graph.Nodes.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> verts;
  auto nodeId = NewIntArray("NodeId", n);
  auto degree = NewIntArray("Degree", n);
  auto type = NewIntArray("NodeType", n);
  auto radius = NewDoubleArray(radiusName, n);
  for (vtkIdType k = 0; k < n; ++k)
  {
    const pamtk::GraphNode& node = graph.Nodes[k];
    points->SetPoint(k, node.Position.data());
    verts->InsertNextCell(1, &k);
    nodeId->SetValue(k, static_cast<int>(k));
    degree->SetValue(k, node.Degree);
    type->SetValue(k, static_cast<int>(node.Type));
    radius->SetValue(k, node.Radius);
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  for (vtkDataArray* a : { static_cast<vtkDataArray*>(nodeId), static_cast<vtkDataArray*>(degree),
         static_cast<vtkDataArray*>(type), static_cast<vtkDataArray*>(radius) })
  {
    output->GetPointData()->AddArray(a);
  }
}
}

int vtkCenterlineGraphBuilder::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* graphOutput = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* nodesOutput = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* tractsOutput = vtkPolyData::GetData(outputVector, 2);

  // Check the input.
  if (!input || input->GetNumberOfPoints() == 0 || input->GetNumberOfLines() == 0)
  {
    vtkErrorMacro("The input has no centerlines: give vtkPolyData with one polyline per "
                  "inlet-outlet path (e.g. the output of vmtkcenterlines).");
    return 0;
  }
  if (!this->RadiusArrayName)
  {
    vtkErrorMacro("RadiusArrayName is not set: name the point array of radii.");
    return 0;
  }
  vtkDataArray* radiusArray = input->GetPointData()->GetArray(this->RadiusArrayName);
  if (!radiusArray || radiusArray->GetNumberOfComponents() != 1)
  {
    std::string available;
    for (int i = 0; i < input->GetPointData()->GetNumberOfArrays(); ++i)
    {
      const char* name = input->GetPointData()->GetArrayName(i);
      available += std::string(i ? ", " : "") + (name ? name : "(unnamed)");
    }
    vtkErrorMacro("The input has no one-component point array '"
      << this->RadiusArrayName
      << "' of radii (point arrays: " << (available.empty() ? "none" : available)
      << "). Set RadiusArrayName to the maximum inscribed sphere radius array.");
    return 0;
  }

  // Convert the polylines to the core's centerlines, remembering the input point ids.
  std::vector<pamtk::Centerline> centerlines;
  std::vector<std::vector<vtkIdType>> pointIds;
  vtkCellArray* lines = input->GetLines();
  vtkNew<vtkIdList> ids;
  lines->InitTraversal();
  while (lines->GetNextCell(ids))
  {
    pamtk::Centerline line;
    std::vector<vtkIdType> lineIds;
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      const vtkIdType id = ids->GetId(i);
      pamtk::Vec3 a;
      input->GetPoint(id, a.data());
      line.Points.push_back(a);
      line.Radii.push_back(radiusArray->GetTuple1(id));
      lineIds.push_back(id);
    }
    centerlines.push_back(std::move(line));
    pointIds.push_back(std::move(lineIds));
  }

  pamtk::CenterlineGraphOptions options;
  options.RootCenterlineId = this->RootCenterlineId;
  options.MinimumBranchLengthFactor = this->MinimumBranchLengthFactor;
  options.PreserveOpenings = this->PreserveOpenings;
  options.BlankJunctions = this->BlankJunctions;
  pamtk::VascularGraph graph;
  try
  {
    this->UpdateProgress(0.1);
    graph = pamtk::BuildCenterlineGraph(centerlines, options);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Cannot build the vascular graph: " << e.what());
    return 0;
  }
  if (!graph.IgnoredCenterlines.empty())
  {
    vtkWarningMacro(<< graph.IgnoredCenterlines.size()
                    << " centerline(s) with fewer than 2 distinct points were ignored (first: line "
                    << graph.IgnoredCenterlines.front() << ").");
  }
  this->UpdateProgress(0.8);

  WriteGraph(graph, this->RadiusArrayName, graphOutput);
  WriteNodes(graph, this->RadiusArrayName, nodesOutput);

  // Output 2: the tracts, with the input point data copied.
  vtkNew<vtkPoints> tractPoints;
  tractPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> tractLines;
  vtkPointData* outPD = tractsOutput->GetPointData();
  outPD->CopyAllocate(input->GetPointData());
  const vtkIdType tracts = static_cast<vtkIdType>(graph.Tracts.size());
  auto centerlineIds = NewIntArray(this->CenterlineIdsArrayName, tracts);
  auto tractIds = NewIntArray(this->TractIdsArrayName, tracts);
  auto groupIds = NewIntArray(this->GroupIdsArrayName, tracts);
  auto blanking = NewIntArray(this->BlankingArrayName, tracts);
  for (vtkIdType t = 0; t < tracts; ++t)
  {
    const pamtk::CenterlineTract& tract = graph.Tracts[t];
    const std::vector<vtkIdType>& lineIds = pointIds[tract.CenterlineId];
    tractLines->InsertNextCell(tract.LastPoint - tract.FirstPoint + 1);
    for (int i = tract.FirstPoint; i <= tract.LastPoint; ++i)
    {
      const vtkIdType out = tractPoints->InsertNextPoint(input->GetPoint(lineIds[i]));
      outPD->CopyData(input->GetPointData(), lineIds[i], out);
      tractLines->InsertCellPoint(out);
    }
    centerlineIds->SetValue(t, tract.CenterlineId);
    tractIds->SetValue(t, tract.TractId);
    // Blanked groups are numbered after the edges: EdgeCount + junction node id.
    const bool blanked = tract.JunctionId >= 0;
    groupIds->SetValue(
      t, blanked ? static_cast<int>(graph.Edges.size()) + tract.JunctionId : tract.EdgeId);
    blanking->SetValue(t, blanked ? 1 : 0);
  }
  tractsOutput->SetPoints(tractPoints);
  tractsOutput->SetLines(tractLines);
  for (vtkDataArray* a :
    { static_cast<vtkDataArray*>(centerlineIds), static_cast<vtkDataArray*>(tractIds),
      static_cast<vtkDataArray*>(groupIds), static_cast<vtkDataArray*>(blanking) })
  {
    tractsOutput->GetCellData()->AddArray(a);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCenterlineGraphBuilder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RadiusArrayName: " << (this->RadiusArrayName ? this->RadiusArrayName : "(none)")
     << "\n";
  os << indent << "RootCenterlineId: " << this->RootCenterlineId << "\n";
  os << indent << "MinimumBranchLengthFactor: " << this->MinimumBranchLengthFactor << "\n";
  os << indent << "PreserveOpenings: " << this->PreserveOpenings << "\n";
  os << indent << "BlankJunctions: " << this->BlankJunctions << "\n";
  os << indent << "CenterlineIdsArrayName: "
     << (this->CenterlineIdsArrayName ? this->CenterlineIdsArrayName : "(none)") << "\n";
  os << indent
     << "TractIdsArrayName: " << (this->TractIdsArrayName ? this->TractIdsArrayName : "(none)")
     << "\n";
  os << indent
     << "GroupIdsArrayName: " << (this->GroupIdsArrayName ? this->GroupIdsArrayName : "(none)")
     << "\n";
  os << indent
     << "BlankingArrayName: " << (this->BlankingArrayName ? this->BlankingArrayName : "(none)")
     << "\n";
}

// VMTK centerlines -> vascular graph -> 1D mesh in C++.
//   CenterlineGraphExample CENTERLINES.vtp OUTPUT_PREFIX
// Writes OUTPUT_PREFIX_graph.vtp, _nodes.vtp, _mesh.vtp and prints the edges.
#include "vtkCenterlineGraphBuilder.h"
#include "vtkCenterlineGraphMesher.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <iostream>
#include <string>

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0] << " CENTERLINES.vtp OUTPUT_PREFIX\n";
    return 2;
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkCenterlineGraphBuilder> builder;
  builder->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkCenterlineGraphMesher> mesher;
  mesher->SetInputConnection(builder->GetOutputPort(0));
  mesher->SetMaximumSpacing(1.0);
  if (!mesher->GetExecutive()->Update())
  {
    return 1;
  }
  const std::string prefix = argv[2];
  auto write = [](vtkPolyData* data, const std::string& path)
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(data);
    writer->SetFileName(path.c_str());
    return writer->Write() != 0;
  };
  if (!write(builder->GetGraphOutput(), prefix + "_graph.vtp") ||
    !write(builder->GetNodesOutput(), prefix + "_nodes.vtp") ||
    !write(mesher->GetOutput(), prefix + "_mesh.vtp"))
  {
    std::cerr << "cannot write the results with prefix " << prefix << "\n";
    return 1;
  }
  vtkPolyData* graph = builder->GetGraphOutput();
  for (vtkIdType e = 0; e < graph->GetNumberOfCells(); ++e)
  {
    std::cout << "edge " << e << ": " << graph->GetCellData()->GetArray("StartNodeId")->GetTuple1(e)
              << " -> " << graph->GetCellData()->GetArray("EndNodeId")->GetTuple1(e) << ", length "
              << graph->GetCellData()->GetArray("Length")->GetTuple1(e) << " mm, mean radius "
              << graph->GetCellData()->GetArray("MeanRadius")->GetTuple1(e) << " mm\n";
  }
  std::cout << "1D mesh: " << mesher->GetOutput()->GetNumberOfPoints() << " nodes\n";
  return 0;
}

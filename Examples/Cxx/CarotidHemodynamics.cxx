// VMTK centerlines -> vascular graph -> 1D mesh -> 1D blood flow, in C++.
//   CarotidHemodynamicsExample CENTERLINES.vtp OUTPUT.vtp
// Constant inflow of 6 mL/s, Windkessel outlets; prints the mean flow and peak velocity per
// vessel and writes the last cycle's state at t = 0.
#include "vtkCenterlineGraphBuilder.h"
#include "vtkCenterlineGraphMesher.h"
#include "vtkNetworkHemodynamics.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::cerr << "usage: " << argv[0] << " CENTERLINES.vtp OUTPUT.vtp\n";
    return 2;
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(argv[1]);
  vtkNew<vtkCenterlineGraphBuilder> graph;
  graph->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkCenterlineGraphMesher> mesh;
  mesh->SetInputConnection(graph->GetOutputPort(0));
  vtkNew<vtkNetworkHemodynamics> flow;
  flow->SetInputConnection(mesh->GetOutputPort());
  flow->SetInletFlow(6e-6);
  flow->SetOutletModel(vtkNetworkHemodynamics::WINDKESSEL);
  flow->SetWindkesselR1(2e7);
  flow->SetWindkesselR2(2e8);
  flow->SetWindkesselC(1e-9);
  if (!flow->GetExecutive()->Update())
    return 1;
  vtkFieldData* fd = flow->GetOutput()->GetFieldData();
  for (vtkIdType k = 0; k < fd->GetArray("MeanFlow")->GetNumberOfTuples(); ++k)
  {
    std::cout << "vessel " << k << ": mean flow " << 1e6 * fd->GetArray("MeanFlow")->GetTuple1(k)
              << " mL/s, peak velocity " << 100 * fd->GetArray("PeakVelocity")->GetTuple1(k)
              << " cm/s, mean pressure " << fd->GetArray("MeanPressure")->GetTuple1(k) << " Pa\n";
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(flow->GetOutputPort());
  writer->SetFileName(argv[2]);
  return writer->Write() ? 0 : 1;
}

#include "vtkVoronoiCenterlines.h"

#include "pamtkInputChecks.h"

#include "VoronoiCenterlines.h"

#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkVoronoiCenterlines);

namespace pc = pamtk::centerlines;

vtkVoronoiCenterlines::vtkVoronoiCenterlines()
{
  this->SetNumberOfOutputPorts(2);
  this->SetRadiusArrayName("MaximumInscribedSphereRadius");
}

vtkVoronoiCenterlines::~vtkVoronoiCenterlines()
{
  this->SetRadiusArrayName(nullptr);
}

namespace
{
/// The input's polygons as the core's surface: triangles with merged points (an STL repeats each
/// point per triangle), degenerate ones dropped; `surface` keeps the cleaned polydata (seed
/// points are found on it).
pc::Surface CleanSurface(vtkPolyData* input, vtkSmartPointer<vtkPolyData>& surface)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(input);
  triangles->PassLinesOff();
  triangles->PassVertsOff();
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangles->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->Update();
  surface = clean->GetOutput();
  pc::Surface s;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double x[3];
    surface->GetPoint(i, x);
    s.Points.push_back({ x[0], x[1], x[2] });
  }
  vtkCellArray* polys = surface->GetPolys();
  polys->InitTraversal();
  vtkIdType n;
  const vtkIdType* ids;
  while (polys->GetNextCell(n, ids))
    if (n == 3 && ids[0] != ids[1] && ids[1] != ids[2] && ids[0] != ids[2])
      s.Triangles.push_back({ int(ids[0]), int(ids[1]), int(ids[2]) });

  return s;
}

/// The centerlines (one polyline each, the radius array) and the profiles in field data.
void WriteCenterlines(const std::vector<pc::Centerline>& lines,
  const std::vector<pc::Profile>& profiles, const char* radiusName, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkDoubleArray> radius;
  radius->SetName(radiusName);
  for (const pc::Centerline& line : lines)
  {
    cells->InsertNextCell(vtkIdType(line.Points.size()));
    for (std::size_t i = 0; i < line.Points.size(); ++i)
    {
      cells->InsertCellPoint(points->InsertNextPoint(line.Points[i].data()));
      radius->InsertNextValue(line.Radius[i]);
    }
  }
  output->SetPoints(points);
  output->SetLines(cells);
  output->GetPointData()->AddArray(radius);
  output->GetPointData()->SetActiveScalars(radiusName);
  vtkNew<vtkDoubleArray> centres;
  centres->SetName("ProfileCentres");
  centres->SetNumberOfComponents(3);
  vtkNew<vtkDoubleArray> radii;
  radii->SetName("ProfileRadii");
  for (const pc::Profile& p : profiles)
  {
    centres->InsertNextTuple(p.Centre.data());
    radii->InsertNextValue(p.MeanRadius);
  }
  output->GetFieldData()->AddArray(centres);
  output->GetFieldData()->AddArray(radii);
}

/// The internal Voronoi diagram (output 1): its vertices with their radii, its edges.
void WriteDiagram(const pc::VoronoiDiagram& voronoi, const char* radiusName, vtkPolyData* diagram)
{
  vtkNew<vtkPoints> vertices;
  vtkNew<vtkDoubleArray> vertexRadius;
  vertexRadius->SetName(radiusName);
  for (std::size_t v = 0; v < voronoi.Vertices.size(); ++v)
  {
    vertices->InsertNextPoint(voronoi.Vertices[v].data());
    vertexRadius->InsertNextValue(voronoi.Radius[v]);
  }
  vtkNew<vtkCellArray> edges;
  for (const auto& e : voronoi.Edges)
  {
    const vtkIdType pair[2] = { e[0], e[1] };
    edges->InsertNextCell(2, pair);
  }
  diagram->SetPoints(vertices);
  diagram->SetLines(edges);
  diagram->GetPointData()->AddArray(vertexRadius);
}
}

int vtkVoronoiCenterlines::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* diagram = vtkPolyData::GetData(outputVector, 1);
  if (!input || input->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("The input has no surface: give a vessel surface (vtkPolyData of polygons).");
    return 0;
  }
  // Finite coordinates first: a NaN point would send CGAL's Delaunay insertion into an endless
  // walk, or merge into a wrong surface silently.
  if (std::string error; !pamtk::FinitePoints(input->GetPoints(), error) ||
      !pamtk::FiniteParameters({ { "ResamplingStepLength", this->ResamplingStepLength } }, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  vtkSmartPointer<vtkPolyData> surface;
  const pc::Surface s = CleanSurface(input, surface);

  std::vector<pc::Centerline> lines;
  pc::VoronoiDiagram voronoi;
  std::vector<pc::Profile> profiles;
  try
  {
    profiles = pc::BoundaryProfiles(s);
    std::vector<int> centres;
    const pc::Surface closed = pc::CapProfiles(s, profiles, centres);
    int source = -1;
    std::vector<int> targets;
    if (this->SeedSelection == PROFILES)
      pc::ProfileSeeds(
        profiles, centres, this->SourceProfile, this->TargetProfiles, source, targets);
    else if (this->SeedSelection == SEED_POINTS)
    {
      if (this->TargetSeedPoints.empty())
        throw std::invalid_argument("SEED_POINTS seeding needs at least one target seed point");
      source = int(surface->FindPoint(this->SourceSeedPoint));
      for (std::size_t i = 0; i + 2 < this->TargetSeedPoints.size(); i += 3)
        targets.push_back(int(surface->FindPoint(&this->TargetSeedPoints[i])));
    }
    else
    {
      if (this->SourceSeedId < 0 || this->TargetSeedIds.empty())
        throw std::invalid_argument("POINT_IDS seeding needs a source seed id and at least one "
                                    "target seed id");
      // Seeds are the input's point ids: found again on the cleaned surface by position.
      const auto cleaned = [&](vtkIdType id, const char* role)
      {
        if (id < 0 || id >= input->GetNumberOfPoints())
          throw std::invalid_argument(std::string(role) + " seed " + std::to_string(id) +
            " is not a point id of the input (it has " +
            std::to_string(input->GetNumberOfPoints()) + " points)");
        double x[3];
        input->GetPoint(id, x);
        const vtkIdType found = surface->FindPoint(x);
        if (found < 0)
          throw std::invalid_argument(std::string(role) + " seed " + std::to_string(id) +
            " is not on the surface (a point of no polygon)");
        return int(found);
      };
      source = cleaned(this->SourceSeedId, "source");
      for (vtkIdType id : this->TargetSeedIds)
        targets.push_back(cleaned(id, "target"));
    }
    this->UpdateProgress(0.1);
    voronoi = pc::ComputeVoronoiDiagram(closed);
    this->UpdateProgress(0.7);
    pc::CenterlineOptions options;
    options.SmoothingIterations = this->SmoothingIterations;
    options.ResamplingStep = this->ResamplingStepLength;
    options.AppendSeedPoints = this->SeedSelection == PROFILES; // as vmtkcenterlines
    lines = pc::ComputeCenterlines(closed, voronoi, source, targets, options);
  }
  catch (const std::invalid_argument& e)
  {
    vtkErrorMacro("Centerlines: " << e.what() << ".");
    return 0;
  }
  catch (const std::exception& e) // e.g. a CGAL precondition on a degenerate surface
  {
    vtkErrorMacro(
      "Centerlines failed inside CGAL: " << e.what() << ". Clean or remesh the surface.");
    return 0;
  }

  WriteCenterlines(lines, profiles, this->RadiusArrayName, output);
  WriteDiagram(voronoi, this->RadiusArrayName, diagram);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkVoronoiCenterlines::AddTargetSeedId(vtkIdType id)
{
  this->TargetSeedIds.push_back(id);
  this->Modified();
}

void vtkVoronoiCenterlines::RemoveAllTargetSeedIds()
{
  if (!this->TargetSeedIds.empty())
  {
    this->TargetSeedIds.clear();
    this->Modified();
  }
}

void vtkVoronoiCenterlines::AddTargetSeedPoint(double x, double y, double z)
{
  this->TargetSeedPoints.insert(this->TargetSeedPoints.end(), { x, y, z });
  this->Modified();
}

void vtkVoronoiCenterlines::RemoveAllTargetSeedPoints()
{
  if (!this->TargetSeedPoints.empty())
  {
    this->TargetSeedPoints.clear();
    this->Modified();
  }
}

void vtkVoronoiCenterlines::AddTargetProfile(int profile)
{
  this->TargetProfiles.push_back(profile);
  this->Modified();
}

void vtkVoronoiCenterlines::RemoveAllTargetProfiles()
{
  if (!this->TargetProfiles.empty())
  {
    this->TargetProfiles.clear();
    this->Modified();
  }
}

void vtkVoronoiCenterlines::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SeedSelection: "
     << (this->SeedSelection == PROFILES         ? "PROFILES"
            : this->SeedSelection == SEED_POINTS ? "SEED_POINTS"
                                                 : "POINT_IDS")
     << "\n"
     << indent << "TargetSeedPoints: " << this->TargetSeedPoints.size() / 3 << "\n"
     << indent << "SourceSeedId: " << this->SourceSeedId << "\n"
     << indent << "TargetSeedIds: " << this->TargetSeedIds.size() << "\n"
     << indent << "SourceProfile: " << this->SourceProfile << "\n"
     << indent << "TargetProfiles: " << this->TargetProfiles.size() << "\n"
     << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n"
     << indent << "ResamplingStepLength: " << this->ResamplingStepLength << "\n"
     << indent << "RadiusArrayName: " << (this->RadiusArrayName ? this->RadiusArrayName : "")
     << "\n";
}

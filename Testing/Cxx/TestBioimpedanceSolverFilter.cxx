// vtkBioimpedanceSolver on a bar of muscle between two metal end plates (electrodes made of
// cells, as vtkSurfaceLayerExtrusion makes them): Z against the series formula at three
// frequencies, the outputs' arrays and table, user material values, bad input.
#include "vtkBioimpedanceSolver.h"

#include "vtkAppendFilter.h"
#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

#include "ErrorCapture.h"
#include "TissueProperties.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <iostream>
#include <tuple>

namespace
{
using Complex = std::complex<double>;
constexpr double L = 120.0, W = 20.0, H = 20.0, Plate = 5.0; // mm

/// The bar [0, L] x [0, W] x [0, H] mm of 5 mm cubes as tets: material 1 (muscle) inside,
/// plates of material 2 (metal) 5 mm thick at both ends, electrodes 0 (x = L) and 1 (x = 0).
vtkSmartPointer<vtkUnstructuredGrid> Bar(bool names = true)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(int(L / 5) + 1, int(W / 5) + 1, int(H / 5) + 1);
  image->SetSpacing(5.0, 5.0, 5.0);
  vtkNew<vtkIntArray> material, electrode;
  material->SetName("Material");
  electrode->SetName("ElectrodeId");
  for (vtkIdType c = 0; c < image->GetNumberOfCells(); ++c)
  {
    const int i = int(c % (int(L / 5)));
    const bool plate = i * 5.0 < Plate || (i + 1) * 5.0 > L - Plate;
    material->InsertNextValue(plate ? 2 : 1);
    electrode->InsertNextValue(plate ? (i * 5.0 < Plate ? 1 : 0) : -1);
  }
  image->GetCellData()->AddArray(material);
  image->GetCellData()->AddArray(electrode);
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(image);
  tets->Update();
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->ShallowCopy(tets->GetOutput());
  if (names)
  {
    vtkNew<vtkStringArray> tissue;
    tissue->SetName("TissueNames");
    for (const char* n : { "Background", "Muscle", "Electrode Metal" })
      tissue->InsertNextValue(n);
    grid->GetFieldData()->AddArray(tissue);
  }
  return grid;
}

Complex Series(Complex tissue, Complex metal)
{
  const double a = W * H * 1e-6, l = (L - 2 * Plate) * 1e-3, t = Plate * 1e-3;
  return l / (tissue * a) + 2.0 * t / (metal * a);
}
}

TEST(BioimpedanceSolver, MuscleBarBetweenMetalPlates)
{
  // Z = (L - 2t) / (sigma*_muscle A) + 2 t / (sigma_metal A); the plates' rims also take
  // current, but the metal (1e3 S/m) is near equipotential: within 1e-3.
  const auto tissues = pamtk::bioimpedance::ShippedColeColeTable();
  vtkNew<vtkBioimpedanceSolver> solver;
  solver->SetInputData(Bar());
  solver->RemoveAllFrequencies();
  for (double f : { 5e3, 50e3, 500e3 })
    solver->AddFrequency(f);
  solver->SetFieldFrequencyIndex(1);
  solver->Update();
  vtkUnstructuredGrid* out = solver->GetOutput();
  auto* z = vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("Impedance"));
  ASSERT_NE(z, nullptr);
  ASSERT_EQ(z->GetNumberOfTuples(), 3);
  const double fs[3] = { 5e3, 50e3, 500e3 };
  for (int k = 0; k < 3; ++k)
  {
    const Complex exact = Series(
      pamtk::bioimpedance::ComplexConductivity(tissues.at("Muscle"), fs[k]), Complex(1e3, 0.0));
    const Complex got(z->GetComponent(k, 0), z->GetComponent(k, 1));
    std::cout << "measured: bar at " << fs[k] << " Hz: Z " << got << " ohm, series formula "
              << exact << ", " << out->GetFieldData()->GetArray("SolverIterations")->GetTuple1(k)
              << " iterations\n";
    EXPECT_LT(std::abs(got / exact - 1.0), 1e-3);
  }
  // The table (the Cole plot data) matches the field data; phases are negative (capacitive).
  vtkTable* table = solver->GetImpedanceTable();
  ASSERT_EQ(table->GetNumberOfRows(), 3);
  EXPECT_DOUBLE_EQ(table->GetValueByName(1, "R").ToDouble(), z->GetComponent(1, 0));
  EXPECT_DOUBLE_EQ(table->GetValueByName(2, "Frequency").ToDouble(), 500e3);
  EXPECT_LT(table->GetValueByName(1, "Phase").ToDouble(), 0.0);
  // Fields at 50 kHz: the current density in the muscle is I0 / A along -x (from the source
  // at x = L), the potential falls from the source to the sink.
  auto* j = out->GetCellData()->GetArray("CurrentDensity");
  ASSERT_NE(j, nullptr);
  EXPECT_EQ(j->GetNumberOfComponents(), 3);
  const double expected = 1e-3 / (W * H * 1e-6);
  auto* material = out->GetCellData()->GetArray("Material");
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    if (material->GetTuple1(c) == 1)
    {
      ASSERT_NEAR(j->GetComponent(c, 0), -expected, 2e-3 * expected) << "cell " << c;
    }
  }
  auto* u = out->GetPointData()->GetArray("Potential");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->GetNumberOfComponents(), 2);
  EXPECT_LT(out->GetFieldData()->GetArray("GroundCurrent")->GetTuple1(1), 1e-8);
  EXPECT_NE(out->GetFieldData()->GetAbstractArray("Units"), nullptr);
}

TEST(BioimpedanceSolver, UserMaterialValues)
{
  // Without tissue names, the table gives sigma and eps_r per material.
  vtkNew<vtkTable> values;
  vtkNew<vtkIntArray> m;
  m->SetName("Material");
  vtkNew<vtkDoubleArray> s, e;
  s->SetName("Conductivity");
  e->SetName("RelativePermittivity");
  for (auto [label, sigma, eps] : { std::tuple{ 1, 0.5, 1000.0 }, std::tuple{ 2, 1e4, 1.0 } })
  {
    m->InsertNextValue(label);
    s->InsertNextValue(sigma);
    e->InsertNextValue(eps);
  }
  values->AddColumn(m);
  values->AddColumn(s);
  values->AddColumn(e);
  vtkNew<vtkBioimpedanceSolver> solver;
  solver->SetInputData(Bar(false));
  solver->SetInputData(1, values);
  solver->SetFrequency(10e3);
  solver->Update();
  auto* z = solver->GetOutput()->GetFieldData()->GetArray("Impedance");
  ASSERT_NE(z, nullptr);
  const double w = 2 * M_PI * 10e3 * pamtk::bioimpedance::VacuumPermittivity;
  const Complex exact = Series(Complex(0.5, w * 1000.0), Complex(1e4, w));
  const Complex got(z->GetComponent(0, 0), z->GetComponent(0, 1));
  std::cout << "measured: user values: Z " << got << " ohm for " << exact << "\n";
  EXPECT_LT(std::abs(got / exact - 1.0), 1e-3);
}

TEST(BioimpedanceSolver, ContactImpedancesAddToTheBar)
{
  // Complete electrode model: the two-electrode Z gains (z0 + z1) / S with S the plates'
  // boundary (end face A and rims 2 (W + H) x 5 mm = A again: S = 2A); the metal is near
  // equipotential, so the contact layer is in parallel over all of it.
  vtkNew<vtkBioimpedanceSolver> solver;
  solver->SetInputData(Bar());
  solver->SetContactImpedance(1e-3);
  solver->SetElectrodeContactImpedance(1, 4e-3);
  solver->Update();
  auto* z = solver->GetOutput()->GetFieldData()->GetArray("Impedance");
  ASSERT_NE(z, nullptr);
  const auto tissues = pamtk::bioimpedance::ShippedColeColeTable();
  const Complex exact =
    Series(pamtk::bioimpedance::ComplexConductivity(tissues.at("Muscle"), 50e3), 1e3) +
    (1e-3 + 4e-3) / (W * H * 1e-6 + 2.0 * (W + H) * Plate * 1e-6);
  const Complex got(z->GetComponent(0, 0), z->GetComponent(0, 1));
  std::cout << "measured: bar with contact impedances: Z " << got << " ohm for " << exact << "\n";
  EXPECT_LT(std::abs(got / exact - 1.0), 1e-3);
}

TEST(BioimpedanceSolver, ElectrodesAsAFaceSelection)
{
  // The bar all muscle, no electrode cells: its end faces selected on the surface (x = L is
  // electrode 0, x = 0 electrode 1) give Z = L / (sigma* A) (exact for P1).
  auto bar = Bar();
  bar->GetCellData()->RemoveArray("ElectrodeId");
  auto* m = bar->GetCellData()->GetArray("Material");
  for (vtkIdType c = 0; c < m->GetNumberOfTuples(); ++c)
    m->SetTuple1(c, 1);
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(bar);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(surface->GetOutputPort());
  triangles->Update();
  vtkNew<vtkPolyData> selection;
  selection->DeepCopy(triangles->GetOutput());
  vtkNew<vtkIntArray> ids;
  ids->SetName("ElectrodeId");
  for (vtkIdType c = 0; c < selection->GetNumberOfCells(); ++c)
  {
    double b[6];
    selection->GetCell(c)->GetBounds(b);
    ids->InsertNextValue(b[1] < 1e-9 ? 1 : (b[0] > L - 1e-9 ? 0 : -1));
  }
  selection->GetCellData()->AddArray(ids);
  vtkNew<vtkBioimpedanceSolver> solver;
  solver->SetInputData(bar);
  solver->SetInputData(2, selection);
  solver->Update();
  auto* z = solver->GetOutput()->GetFieldData()->GetArray("Impedance");
  ASSERT_NE(z, nullptr);
  const auto tissues = pamtk::bioimpedance::ShippedColeColeTable();
  const Complex exact = L * 1e-3 /
    (pamtk::bioimpedance::ComplexConductivity(tissues.at("Muscle"), 50e3) * (W * H * 1e-6));
  const Complex got(z->GetComponent(0, 0), z->GetComponent(0, 1));
  std::cout << "measured: face selection: Z " << got << " ohm for " << exact << "\n";
  EXPECT_LT(std::abs(got / exact - 1.0), 1e-8);

  // A selected face off the mesh is an error.
  vtkObject::GlobalWarningDisplayOff();
  selection->GetPoints()->SetPoint(0, 1e3, 1e3, 1e3);
  selection->Modified();
  vtkNew<vtkBioimpedanceSolver> bad;
  bad->SetInputData(bar);
  bad->SetInputData(2, selection);
  EXPECT_EQ(bad->GetExecutive()->Update(), 0);
  vtkObject::GlobalWarningDisplayOn();
}

TEST(BioimpedanceSolver, AnisotropicMuscleAlongTheBar)
{
  // Muscle fibres along x with ratio 2: the muscle part of the bar conducts twice as well.
  auto bar = Bar();
  vtkNew<vtkDoubleArray> fibre;
  fibre->SetName("FibreDirection");
  fibre->SetNumberOfComponents(3);
  for (vtkIdType c = 0; c < bar->GetNumberOfCells(); ++c)
    fibre->InsertNextTuple3(1.0, 0.0, 0.0);
  bar->GetCellData()->AddArray(fibre);
  vtkNew<vtkBioimpedanceSolver> solver;
  solver->SetInputData(bar);
  solver->SetMaterialAnisotropy(1, 2.0);
  solver->Update();
  auto* z = solver->GetOutput()->GetFieldData()->GetArray("Impedance");
  ASSERT_NE(z, nullptr);
  const auto tissues = pamtk::bioimpedance::ShippedColeColeTable();
  const Complex exact =
    Series(2.0 * pamtk::bioimpedance::ComplexConductivity(tissues.at("Muscle"), 50e3), 1e3);
  const Complex got(z->GetComponent(0, 0), z->GetComponent(0, 1));
  std::cout << "measured: anisotropic muscle bar: Z " << got << " ohm for " << exact << "\n";
  EXPECT_LT(std::abs(got / exact - 1.0), 1e-3);
  // Anisotropy without fibre directions is an error.
  vtkObject::GlobalWarningDisplayOff();
  vtkNew<vtkBioimpedanceSolver> bad;
  bad->SetInputData(Bar());
  bad->SetMaterialAnisotropy(1, 2.0);
  EXPECT_EQ(bad->GetExecutive()->Update(), 0);
  vtkObject::GlobalWarningDisplayOn();
}

TEST(BioimpedanceSolver, BadInputIsAnError)
{
  auto run = [](vtkDataObject* input, const std::function<void(vtkBioimpedanceSolver*)>& set = {})
  {
    vtkNew<vtkBioimpedanceSolver> solver;
    solver->SetInputData(input);
    if (set)
      set(solver);
    return solver->GetExecutive()->Update() ? 1 : 0;
  };
  vtkObject::GlobalWarningDisplayOff();
  EXPECT_EQ(run(vtkNew<vtkUnstructuredGrid>()), 0); // empty
  auto noMaterial = Bar();
  noMaterial->GetCellData()->RemoveArray("Material");
  EXPECT_EQ(run(noMaterial), 0);
  auto noElectrodes = Bar();
  noElectrodes->GetCellData()->RemoveArray("ElectrodeId");
  EXPECT_EQ(run(noElectrodes), 0);
  auto oneElectrode = Bar();
  auto* ids = oneElectrode->GetCellData()->GetArray("ElectrodeId");
  for (vtkIdType c = 0; c < ids->GetNumberOfTuples(); ++c)
    if (ids->GetTuple1(c) == 1)
      ids->SetTuple1(c, 0);
  EXPECT_EQ(run(oneElectrode), 0);
  auto unnamed = Bar();
  vtkStringArray::SafeDownCast(unnamed->GetFieldData()->GetAbstractArray("TissueNames"))
    ->SetValue(1, "Unobtainium");
  EXPECT_EQ(run(unnamed), 0); // a material without properties
  EXPECT_EQ(run(Bar(), [](vtkBioimpedanceSolver* s) { s->SetFrequency(-1.0); }), 0);
  EXPECT_EQ(run(Bar(), [](vtkBioimpedanceSolver* s) { s->SetSinkElectrode(0); }), 0);
  EXPECT_EQ(run(Bar(), [](vtkBioimpedanceSolver* s) { s->AddMeasuringPair(0, 5); }), 0);
  EXPECT_EQ(run(Bar(), [](vtkBioimpedanceSolver* s) { s->SetMaxIterations(1); }), 0);
  EXPECT_EQ(run(Bar(), [](vtkBioimpedanceSolver* s) { s->SetElectrodeContactImpedance(0, 1e-3); }),
    0); // the other electrode without one
  EXPECT_EQ(
    run(Bar(), [](vtkBioimpedanceSolver* s) { s->SetElectrodeContactImpedance(9, 1e-3); }), 0);
  auto nan = Bar();
  nan->GetPoints()->SetPoint(3, std::nan(""), 0.0, 0.0);
  EXPECT_EQ(run(nan), 0);
  // Hexahedra instead of tets.
  vtkNew<vtkImageData> cubes;
  cubes->SetDimensions(3, 3, 3);
  vtkNew<vtkAppendFilter> voxels;
  voxels->AddInputData(cubes);
  voxels->Update();
  EXPECT_EQ(run(voxels->GetOutput()), 0);
  // Two bars apart: a mesh in two pieces.
  auto moved = Bar();
  vtkNew<vtkPoints> shifted;
  for (vtkIdType p = 0; p < moved->GetNumberOfPoints(); ++p)
  {
    double x[3];
    moved->GetPoint(p, x);
    shifted->InsertNextPoint(x[0], x[1] + 100.0, x[2]);
  }
  moved->SetPoints(shifted);
  vtkNew<vtkAppendFilter> two;
  two->AddInputData(Bar());
  two->AddInputData(moved);
  two->Update();
  EXPECT_EQ(run(two->GetOutput()), 0);
  // A plate electrode touching the other: shared vertices.
  auto touching = Bar();
  auto* e = touching->GetCellData()->GetArray("ElectrodeId");
  auto* m = touching->GetCellData()->GetArray("Material");
  for (vtkIdType c = 0; c < e->GetNumberOfTuples(); ++c)
    if (e->GetTuple1(c) == -1)
    {
      e->SetTuple1(c, 1);
      m->SetTuple1(c, 2);
    }
  EXPECT_EQ(run(touching), 0);
  vtkObject::GlobalWarningDisplayOn();
}

TEST(BioimpedanceSolver, FlatTetIsAnErrorNamingItsCellAndMaterial)
{
  // A muscle tet flat to rounding: three points of an existing muscle tet's face and a new
  // point 1e-15 mm off the face's centroid (volume ~1e-15 mm^3 beside 20 mm^3 neighbours).
  // Oriented by the sign of its rounding-level determinant it used to pass the volume test and
  // surface as a Krylov failure.
  auto bar = Bar();
  auto* material = bar->GetCellData()->GetArray("Material");
  vtkIdType muscle = 0;
  while (material->GetTuple1(muscle) != 1)
    ++muscle;
  vtkCell* cell = bar->GetCell(muscle);
  double a[3], b[3], c[3], centre[3], n[3], ab[3], ac[3];
  bar->GetPoint(cell->GetPointId(0), a);
  bar->GetPoint(cell->GetPointId(1), b);
  bar->GetPoint(cell->GetPointId(2), c);
  for (int d = 0; d < 3; ++d)
  {
    centre[d] = (a[d] + b[d] + c[d]) / 3.0;
    ab[d] = b[d] - a[d];
    ac[d] = c[d] - a[d];
  }
  n[0] = ab[1] * ac[2] - ab[2] * ac[1];
  n[1] = ab[2] * ac[0] - ab[0] * ac[2];
  n[2] = ab[0] * ac[1] - ab[1] * ac[0];
  const double norm = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (int d = 0; d < 3; ++d)
    centre[d] += 1e-15 * n[d] / norm;
  const vtkIdType p = bar->GetPoints()->InsertNextPoint(centre);
  const vtkIdType flat[4] = { cell->GetPointId(0), cell->GetPointId(1), cell->GetPointId(2), p };
  const vtkIdType id = bar->InsertNextCell(VTK_TETRA, 4, flat);
  bar->GetCellData()->GetArray("Material")->InsertNextTuple1(1);
  bar->GetCellData()->GetArray("ElectrodeId")->InsertNextTuple1(-1);
  vtkNew<vtkBioimpedanceSolver> solver;
  solver->SetInputData(bar);
  auto errors = pamtk::testing::ErrorCapture::On(solver);
  EXPECT_EQ(solver->GetExecutive()->Update(), 0);
  EXPECT_TRUE(
    errors->ErrorContains("Cell " + std::to_string(id) + " (Material 1 'Muscle') is flat"))
    << errors->Errors;
}

TEST(BioimpedanceSolver, ShippedTissueValues)
{
  // Gabriel et al. 1996's muscle (the shipped table's four Cole-Cole poles and 0.2 S/m ionic
  // conductivity), evaluated independently of pamtk in Python from the table's parameters:
  // sigma 0.3367 / 0.3518 / 0.5027 S/m and eps_r 52,349 / 10,094 / 1,836 at 5 kHz, 50 kHz, 1 MHz.
  const double f[3] = { 5e3, 50e3, 1e6 };
  const double sigma[3] = { 0.33669, 0.35183, 0.50269 };
  const double epsR[3] = { 52349.2, 10093.7, 1836.42 };
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(vtkBioimpedanceSolver::GetTissueConductivity("Muscle", f[k]), sigma[k], 1e-4);
    EXPECT_NEAR(
      vtkBioimpedanceSolver::GetTissueRelativePermittivity("Muscle", f[k]) / epsR[k], 1.0, 1e-4);
  }
  EXPECT_TRUE(std::isnan(vtkBioimpedanceSolver::GetTissueConductivity("No Such Tissue", 5e3)));
  EXPECT_TRUE(std::isnan(vtkBioimpedanceSolver::GetTissueConductivity(nullptr, 5e3)));
  EXPECT_TRUE(std::isnan(vtkBioimpedanceSolver::GetTissueRelativePermittivity("Muscle", 0.0)));
}

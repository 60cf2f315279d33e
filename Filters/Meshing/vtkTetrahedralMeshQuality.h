/**
 * @class   vtkTetrahedralMeshQuality
 * @brief   quality report of a multi-material tetrahedral mesh ("mesh cosmetics" of Sect. 9.3.1)
 *
 * Input: a vtkUnstructuredGrid of tetrahedra, cell data `Material` optional (else one material
 * 0), field data `TissueNames` optional (vtkAssignTissueNames, vtkReferenceBodySource).
 *
 * Output 0: the mesh with cell data `MinDihedralAngle` and `MaxDihedralAngle` [deg] (computed
 * here: vtkMeshQuality has only the smallest), `RadiusRatio` (circumradius / (3 inradius), 1 for
 * the regular tet, as Verdict's) and `Volume` (signed; <= 0 is inverted).
 *
 * Output 1: a vtkTable with one row per material: `Material`, `Tissue` (with TissueNames),
 * `Tets`, `Inverted`, `MinDihedralAngle`, `MaxDihedralAngle`, `MeanRadiusRatio`,
 * `MaxRadiusRatio`, `Volume`, and the tets a FEM engineer looks at: `TetsUnder5Deg`,
 * `TetsUnder10Deg`, `TetsUnder15Deg` (smallest dihedral angle under 5, 10, 15 deg) and
 * `TetsOver165Deg` (largest over 165 deg). Its field data: the conformity check, how the tets
 * share their faces (`BoundaryFaces` in one tet, `InteriorFaces` in two, `InterfaceFaces`
 * between two materials, `OverSharedFaces` in three or more, `DuplicateTets`,
 * `OpenBoundaryEdges`: edges in an odd number of boundary faces, i.e. holes,
 * `HangingVertices`: boundary vertices on a face or edge of another tet) and `Conformal` (1 when
 * the last four are 0; a warning otherwise).
 *
 * Output 2: a vtkTable histogram, `BinStart` [deg] (bins of HistogramBinWidth from 0 to 180),
 * per material the counts of the smallest dihedral angle `Material_<m>` and of the largest
 * `MaxDihedral_Material_<m>`, and the same over all tets `All` and `MaxDihedral_All`.
 *
 * Bad input (no cells, cells that are not tetrahedra) gives an error; RequestData returns 0.
 *
 * @sa vtkLabelImageTetrahedralMesher vtkSurfaceLayerExtrusion vtkMeshQuality
 */
#ifndef vtkTetrahedralMeshQuality_h
#define vtkTetrahedralMeshQuality_h

#include "pamtkFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class PAMTKFILTERS_EXPORT vtkTetrahedralMeshQuality : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkTetrahedralMeshQuality* New();
  vtkTypeMacro(vtkTetrahedralMeshQuality, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Width of the histogram's bins [deg]. Default 5. */
  vtkSetClampMacro(HistogramBinWidth, double, 0.1, 90.0);
  vtkGetMacro(HistogramBinWidth, double);
  ///@}

protected:
  vtkTetrahedralMeshQuality();
  ~vtkTetrahedralMeshQuality() override = default;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double HistogramBinWidth = 5.0;

private:
  vtkTetrahedralMeshQuality(const vtkTetrahedralMeshQuality&) = delete;
  void operator=(const vtkTetrahedralMeshQuality&) = delete;
};

#endif

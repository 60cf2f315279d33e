/**
 * @class   vtkTetrahedralMeshQuality
 * @brief   quality report of a multi-material tetrahedral mesh ("mesh cosmetics" of Sect. 9.3.1)
 *
 * Input: a vtkUnstructuredGrid of tetrahedra, cell data `Material` optional (else one material
 * 0). Output 0: the mesh with cell data `MinDihedralAngle` and `MaxDihedralAngle` [deg]
 * (computed here: vtkMeshQuality has only the smallest), `RadiusRatio` (vtkMeshQuality's,
 * 1 for the regular tet) and `Volume` (signed; <= 0 is inverted). Output 1: a vtkTable with
 * one row per material: `Material`, `Tets`, `Inverted`, `MinDihedralAngle`,
 * `MaxDihedralAngle`, `MeanRadiusRatio`, `MaxRadiusRatio`, `Volume`. Output 2: a vtkTable
 * histogram of the smallest dihedral angle, `BinStart` [deg] (bins of HistogramBinWidth from 0
 * to 90) and one count column per material `Material_<m>` plus `All`.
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

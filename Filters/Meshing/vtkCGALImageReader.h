/**
 * @class   vtkCGALImageReader
 * @brief   reads a labeled image in a format of CGAL's ImageIO (INRIA .inr, .inr.gz, ...)
 *
 * For CGAL's own data (e.g. the liver segmentation of its Mesh_3 examples), which VTK's and
 * ITK's readers do not read. Labels must be 8-bit unsigned, one component. Output: vtkImageData
 * with the file's spacing and origin (mm), unsigned char point scalars `Tissue`.
 * .nii/.nii.gz, .nrrd and .mha/.mhd are read by VTK's readers (vtkNIFTIImageReader,
 * vtkNrrdReader, vtkMetaImageReader); `pamtk.meshing.read_label_image` picks by extension.
 *
 * A missing or unreadable file, or labels of another type, gives an error naming it.
 */
#ifndef vtkCGALImageReader_h
#define vtkCGALImageReader_h

#include "pamtkFiltersModule.h"
#include "vtkImageAlgorithm.h"

#include <memory>

namespace pamtk
{
namespace meshing
{
struct LabelImage;
}
}

class PAMTKFILTERS_EXPORT vtkCGALImageReader : public vtkImageAlgorithm
{
public:
  static vtkCGALImageReader* New();
  vtkTypeMacro(vtkCGALImageReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

protected:
  vtkCGALImageReader();
  ~vtkCGALImageReader() override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  /// The image read by RequestInformation (CGAL reads header and data together), handed to
  /// RequestData once.
  std::unique_ptr<pamtk::meshing::LabelImage> Read;

private:
  vtkCGALImageReader(const vtkCGALImageReader&) = delete;
  void operator=(const vtkCGALImageReader&) = delete;
};

#endif

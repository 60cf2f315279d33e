// Captures the vtkErrorMacro messages of one VTK object, so that a test can check that an error
// names what it should (and keeps the test's output free of the expected errors).
#ifndef pamtk_ErrorCapture_h
#define pamtk_ErrorCapture_h

#include "vtkCommand.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <string>

namespace pamtk::testing
{
class ErrorCapture : public vtkCommand
{
public:
  static ErrorCapture* New() { return new ErrorCapture; }
  /// Observes `object`'s ErrorEvent until the capture is deleted.
  static vtkSmartPointer<ErrorCapture> On(vtkObject* object)
  {
    auto capture = vtkSmartPointer<ErrorCapture>::Take(New());
    object->AddObserver(vtkCommand::ErrorEvent, capture);
    return capture;
  }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Errors += data ? static_cast<const char*>(data) : "";
    this->Errors += "\n";
  }
  /// True when one captured error contains `part`.
  bool ErrorContains(const std::string& part) const
  {
    return this->Errors.find(part) != std::string::npos;
  }
  std::string Errors;
};
}

#endif

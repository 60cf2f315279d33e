// One-value field data arrays, as the adapters report counts and figures (header-only).
#ifndef pamtkFieldValues_h
#define pamtkFieldValues_h

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"

namespace pamtk
{
/// Adds (or replaces) the one-tuple vtkDoubleArray `name` = value.
inline void AddFieldValue(vtkFieldData* data, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  data->AddArray(a);
}

/// Adds (or replaces) the one-tuple vtkIdTypeArray `name` = count.
inline void AddFieldCount(vtkFieldData* data, const char* name, vtkIdType count)
{
  vtkNew<vtkIdTypeArray> a;
  a->SetName(name);
  a->InsertNextValue(count);
  data->AddArray(a);
}
}

#endif

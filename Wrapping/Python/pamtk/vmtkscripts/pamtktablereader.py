"""pamtktablereader: a table with a header row, comma- (.csv) or tab-separated (.tsv, .txt),
numeric columns as numbers (material properties, cell sizes per label, an inlet flow, a label ->
tissue table)."""
from vtkmodules.vtkIOInfovis import vtkDelimitedTextReader

from . import _io


class pamtkTableReader(_io.ReaderScript):
    ScriptName = "pamtktablereader"
    ScriptDoc = ("read a table with a header row: .csv (comma-separated) or .tsv/.txt "
                 "(tab-separated); numeric columns become numbers")
    Member, Kind, Doc, Writer = "Table", "vtkTable", "the output table", "pamtktablewriter"

    def read(self, path):
        reader = vtkDelimitedTextReader()
        reader.SetFileName(path)
        reader.SetHaveHeaders(True)
        reader.SetDetectNumericColumns(True)
        reader.SetFieldDelimiterCharacters("," if path.lower().endswith(".csv") else "\t")
        reader.Update()
        table = reader.GetOutput()
        if table.GetNumberOfColumns() == 0 or table.GetNumberOfRows() == 0:
            raise ValueError("%s holds no table (a header row, then one row per entry)" % path)
        return table

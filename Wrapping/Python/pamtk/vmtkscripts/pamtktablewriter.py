"""pamtktablewriter: a table as CSV (impedances, probes, quality reports)."""
from pamtk import io

from . import _io


class pamtkTableWriter(_io.WriterScript):
    ScriptName = "pamtktablewriter"
    ScriptDoc = "write a table as CSV (a header row, then one row per entry)"
    Member, Kind, Doc, Reader = "Table", "vtkTable", "the input table", "pamtktablereader"

    def write(self, data, path):
        io.write_table_csv(data, path)

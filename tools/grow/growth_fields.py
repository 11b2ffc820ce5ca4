"""Per-cell fields of a growth study on disk.

Cell-values files (swelling.txt, swelling_next.txt): one value per mesh cell in the kernel's
cell order, written with repr() (the shortest string that reads back as the same double, at
most 17 significant digits), read by the kernel's cell_parameter_rule = "file" and by
read_values() exactly. Cell arrays of a run's averages.vtu (ASCII VTK XML, 10 significant
digits: the kernel's VTU precision) by read_cell_array().
"""

import os
import xml.etree.ElementTree as ET


def write_values(path, values, keep_if_equal=False):
    """Write `values` (atomically). keep_if_equal: an existing file with the same values stays as it
    is; one with other values is an error (a resumed study must find the field it wrote)."""
    text = "# v per mesh cell (kernel cell order), exact round trip\n" + "".join(f"{float(x)!r}\n" for x in values)
    if os.path.exists(path) and keep_if_equal:
        if read_values(path) == [float(x) for x in values]:
            return
        raise ValueError(f"{path} holds another field than this study computes: remove the folder or use another -o")
    tmp = path + ".partial"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def read_values(path):
    with open(path, encoding="utf-8") as f:
        return [float(line) for line in f if line.strip() and not line.lstrip().startswith("#")]


def read_cell_array(vtu, name):
    """The values of the CellData array `name` of an ASCII .vtu; ValueError listing the arrays there."""
    root = ET.parse(vtu).getroot()
    names = []
    for cd in root.iter("CellData"):
        for a in cd.iter("DataArray"):
            names.append(a.get("Name"))
            if a.get("Name") == name:
                return [float(t) for t in (a.text or "").split()]
    raise ValueError(f"{vtu} has no cell array '{name}' (the damage field); it has: {', '.join(names)}")

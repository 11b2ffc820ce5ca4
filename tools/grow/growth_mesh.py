"""The cells of a growth study's mesh: which region each cell belongs to and its reference measure.

A Gmsh MSH 2.2 ASCII file (the meshes of inputs/m5). The cells are the elements of the mesh's
top dimension (triangles in 2D, tetrahedra in 3D) in file order, which is the kernel's cell
order (kernel/src/mesh/gmsh_reader.cpp); the driver checks this against every voicing run
(the per-region volume means of v in its summary.json must equal ours, growth_study.py).
Measures are in mesh units (m² per unit depth in 2D, m³ in 3D for the M5 meshes); only their
ratios are used (volume means).
"""

TRIANGLE, TETRAHEDRON = 2, 4


class CellMesh:
    """cells[c] = region name of cell c; measure[c] = its area (2D) or volume (3D)."""

    def __init__(self, path):
        self.path = path
        self.dim = 0
        self.region = []
        self.measure = []
        self._read(path)

    def cells_of(self, name):
        return [c for c, r in enumerate(self.region) if r == name]

    def _read(self, path):
        with open(path, encoding="utf-8", errors="replace") as f:
            lines = f.read().splitlines()
        if not lines or lines[0].strip() != "$MeshFormat" or not lines[1].split()[0].startswith("2"):
            raise ValueError(f"{path}: growth studies read Gmsh MSH 2.2 ASCII meshes only")
        names, nodes, elements = {}, {}, []
        i = 0
        while i < len(lines):
            tag = lines[i].strip()
            if tag == "$PhysicalNames":
                n = int(lines[i + 1])
                for k in range(n):
                    dim, num, name = lines[i + 2 + k].split(maxsplit=2)
                    names[(int(dim), int(num))] = name.strip().strip('"')
                i += n + 2
            elif tag == "$Nodes":
                n = int(lines[i + 1])
                for k in range(n):
                    p = lines[i + 2 + k].split()
                    nodes[int(p[0])] = (float(p[1]), float(p[2]), float(p[3]))
                i += n + 2
            elif tag == "$Elements":
                n = int(lines[i + 1])
                for k in range(n):
                    p = [int(x) for x in lines[i + 2 + k].split()]
                    elements.append(p)
                i += n + 2
            else:
                i += 1
        kinds = {p[1] for p in elements}
        self.dim = 3 if TETRAHEDRON in kinds else 2
        top = TETRAHEDRON if self.dim == 3 else TRIANGLE
        for p in elements:
            if p[1] != top:
                continue
            ntags = p[2]
            phys = p[3] if ntags > 0 else 0
            self.region.append(names.get((self.dim, phys), str(phys)))
            xs = [nodes[n] for n in p[3 + ntags :]]
            self.measure.append(_measure(xs, self.dim))
        if not self.region:
            raise ValueError(f"{path}: no {'tetrahedra' if self.dim == 3 else 'triangles'}")


def _measure(xs, dim):
    a = [xs[k][j] - xs[0][j] for k in range(1, len(xs)) for j in range(3)]
    if dim == 2:
        return abs(a[0] * a[4] - a[1] * a[3]) / 2
    u, v, w = a[0:3], a[3:6], a[6:9]
    det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])
    return abs(det) / 6


def volume_mean(values, measure, cells):
    """Σ V_c x_c / Σ V_c over `cells`."""
    vol = sum(measure[c] for c in cells)
    return sum(measure[c] * values[c] for c in cells) / vol

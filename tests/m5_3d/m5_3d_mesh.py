"""Structure of an extruded 3D M5 mesh (physics-spec-3d-growth.md A1-A3, check C1).

Reads a Gmsh MSH 2.2 ASCII file (tetrahedra, triangles, lines with physical names) and
measures what C1 asks for: the node planes, the per-plane (x, y) node sets, the layer of every
tetrahedron and its split pattern, the strips (pressure nodes per plane, greedy nearest-neighbour
order against the edge chain), region volumes and the Dirichlet node count. Standard library
only. Lengths are in the mesh's unit; `scale` converts them to metres.
"""
import math
from collections import defaultdict


def read_msh22(path):
    """(nodes {id: (x, y, z)}, names {(dim, tag): name}, elements [(type, tag, [node ids])])."""
    with open(path) as f:
        lines = f.read().split("\n")
    names, nodes, elements = {}, {}, []
    i = 0
    while i < len(lines):
        line = lines[i].strip()
        if line == "$PhysicalNames":
            n = int(lines[i + 1])
            for k in range(n):
                d, t, name = lines[i + 2 + k].split(maxsplit=2)
                names[(int(d), int(t))] = name.strip('"')
            i += n + 2
        elif line == "$Nodes":
            n = int(lines[i + 1])
            for k in range(n):
                f = lines[i + 2 + k].split()
                nodes[int(f[0])] = (float(f[1]), float(f[2]), float(f[3]))
            i += n + 2
        elif line == "$Elements":
            n = int(lines[i + 1])
            for k in range(n):
                f = [int(x) for x in lines[i + 2 + k].split()]
                ntags = f[2]
                elements.append((f[1], f[3], f[3 + ntags:]))
            i += n + 2
        else:
            i += 1
    return nodes, names, elements


def tet_volume(a, b, c, d):
    u = [b[k] - a[k] for k in range(3)]
    v = [c[k] - a[k] for k in range(3)]
    w = [d[k] - a[k] for k in range(3)]
    det = (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
           u[2] * (v[0] * w[1] - v[1] * w[0]))
    return det / 6.0


def analyse(path, scale=1.0):
    """Measures of C1 for the mesh at `path` (lengths in m after `scale`)."""
    nodes, names, elements = read_msh22(path)
    nodes = {k: tuple(scale * c for c in x) for k, x in nodes.items()}
    by_name = defaultdict(list)  # (dim, name) -> list of node lists
    dim_of = {4: 3, 2: 2, 1: 1}
    types = defaultdict(int)
    for t, tag, conn in elements:
        types[t] += 1
        if t in dim_of:
            by_name[(dim_of[t], names.get((dim_of[t], tag), str(tag)))].append(conn)
    r = {"nodes": len(nodes), "element_types": dict(types), "names": sorted(names.values())}

    # Node planes: distinct z (rounded far below the layer thickness).
    zs = sorted({round(x[2], 12) for x in nodes.values()})
    nz = len(zs) - 1
    r["nz"] = nz
    dz = zs[-1] - zs[0]
    r["dz"] = dz
    h = dz / nz
    r["planes_equally_spaced"] = max(abs(z - (zs[0] + j * h)) for j, z in enumerate(zs)) <= 1e-9 * dz
    plane = {k: min(range(nz + 1), key=lambda j: abs(x[2] - zs[j])) for k, x in nodes.items()}
    # Per plane: the (x, y) of its nodes -> node id; the planes must carry identical sets.
    key = lambda x: (round(x[0] / scale, 9), round(x[1] / scale, 9))
    sections = [dict() for _ in range(nz + 1)]
    for k, x in nodes.items():
        sections[plane[k]][key(x)] = k
    r["nodes_per_plane"] = sorted({len(s) for s in sections})
    base = set(sections[0])
    r["identical_planes"] = all(set(s) == base for s in sections)
    # Section index of a node: position of its (x, y) in plane 0's sorted list.
    order = {xy: i for i, xy in enumerate(sorted(base))}
    section_index = {k: order.get(key(x), -1) for k, x in nodes.items()}

    # Tetrahedra: regions, layers, split patterns, orientation.
    tets = by_name[(3, "cover")] + by_name[(3, "body")]
    r["tets"] = len(tets)
    r["tets_cover"] = len(by_name[(3, "cover")])
    r["tets_body"] = len(by_name[(3, "body")])
    one_layer = True
    patterns = defaultdict(set)  # layer -> set of tet patterns
    for conn in tets:
        js = {plane[n] for n in conn}
        if len(js) != 2 or max(js) - min(js) != 1:
            one_layer = False
            continue
        lo = min(js)
        patterns[lo].add(tuple(sorted((section_index[n], plane[n] - lo) for n in conn)))
    r["tets_span_one_layer"] = one_layer
    layer_sets = [patterns[j] for j in range(nz)]
    r["identical_tet_splits"] = all(p == layer_sets[0] for p in layer_sets)
    vols = {name: [tet_volume(*[nodes[n] for n in c]) for c in by_name[(3, name)]] for name in ("cover", "body")}
    r["negative_tets"] = sum(v < 0 for vs in vols.values() for v in vs)
    r["volume_cover"] = sum(abs(v) for v in vols["cover"])
    r["volume_body"] = sum(abs(v) for v in vols["body"])

    # Triangles: section count, pressure / fixed split, lateral splits per layer.
    tris = [c for c in tets]  # noqa (reassigned below)
    pressure = by_name[(2, "pressure")]
    fixed = by_name[(2, "fixed")]
    r["pressure_tris"] = len(pressure)
    z0 = [c for c in fixed if all(plane[n] == 0 for n in c)]
    zend = [c for c in fixed if all(plane[n] == nz for n in c)]
    y0 = [c for c in fixed if all(abs(nodes[n][1]) <= 1e-12 for n in c) and len({plane[n] for n in c}) == 2]
    r["fixed_tris_z0_y0_zdz"] = (len(z0), len(y0), len(zend))
    r["fixed_tris_other"] = len(fixed) - len(z0) - len(y0) - len(zend)
    lateral_ok = True
    for group in (pressure, y0):
        pats = defaultdict(set)
        for conn in group:
            js = {plane[n] for n in conn}
            if len(js) != 2:
                lateral_ok = False
                continue
            lo = min(js)
            pats[lo].add(tuple(sorted((section_index[n], plane[n] - lo) for n in conn)))
        lateral_ok = lateral_ok and all(pats[j] == pats[0] for j in range(nz))
    r["identical_lateral_splits"] = lateral_ok

    # Strips: per plane the nodes of pressure triangles lying on that plane.
    strip_nodes = [set() for _ in range(nz + 1)]
    edges = [set() for _ in range(nz + 1)]
    for conn in pressure:
        for a in range(3):
            n1, n2 = conn[a], conn[(a + 1) % 3]
            strip_nodes[plane[n1]].add(n1)
            if plane[n1] == plane[n2]:
                edges[plane[n1]].add(frozenset((n1, n2)))
    r["strip_sizes"] = sorted({len(s) for s in strip_nodes})
    all_pressure = set(n for c in pressure for n in c)
    r["pressure_nodes_in_one_strip"] = sum(len(s) for s in strip_nodes) == len(all_pressure)
    ends_ok, greedy_ok = True, True
    xmax = max(x[0] for x in nodes.values())
    strips = []
    for j in range(nz + 1):
        s = strip_nodes[j]
        greedy = greedy_order(s, nodes, zs[j])
        chain = chain_order(greedy[0], edges[j])
        greedy_ok = greedy_ok and greedy == chain
        first, last = nodes[greedy[0]], nodes[greedy[-1]]
        tol = 1e-9 * max(1.0, xmax)
        ends_ok = ends_ok and abs(first[0]) <= tol and abs(first[1]) <= tol
        ends_ok = ends_ok and abs(last[0] - xmax) <= tol and abs(last[1]) <= tol
        strips.append(greedy)
    r["strip_ends_on_wall"] = ends_ok
    r["greedy_equals_chain"] = greedy_ok
    r["strip_length"] = sum(math.dist(nodes[a][:2], nodes[b][:2]) for a, b in zip(strips[0], strips[0][1:]))
    r["xmax"] = xmax
    r["ymax"] = max(x[1] for x in nodes.values())
    fixed_nodes = set(n for c in fixed for n in c)
    r["fixed_nodes"] = len(fixed_nodes)
    y0_per_section = sum(1 for xy in base if abs(xy[1]) <= 1e-12)
    r["fixed_nodes_expected"] = 2 * len(base) + (nz - 1) * y0_per_section
    r["separation_lines"] = (len(by_name[(1, "separation-inf")]), len(by_name[(1, "separation-sup")]))
    r["strips"] = strips
    return r


def greedy_order(node_set, nodes, z):
    """2D §2.4: start at the node nearest (0, 0, z), then the nearest unvisited node."""
    left = set(node_set)
    cur = min(left, key=lambda n: (math.dist(nodes[n], (0.0, 0.0, z)), n))
    out = [cur]
    left.remove(cur)
    while left:
        cur = min(left, key=lambda n: (math.dist(nodes[n], nodes[out[-1]]), n))
        out.append(cur)
        left.remove(cur)
    return out


def chain_order(start, edges):
    """The edge chain from `start` (each inner node has 2 edges); [] if the edges are no chain."""
    adj = defaultdict(list)
    for e in edges:
        a, b = tuple(e)
        adj[a].append(b)
        adj[b].append(a)
    if len(adj.get(start, [])) != 1 or any(len(v) > 2 for v in adj.values()):
        return []
    out, prev = [start], None
    while True:
        nxt = [n for n in adj[out[-1]] if n != prev]
        if not nxt:
            break
        prev = out[-1]
        out.append(nxt[0])
    return out if len(out) == len(adj) else []

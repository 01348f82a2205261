#!/usr/bin/env python3
"""The mesh writers' files read back by readers that share no code with them (DESIGN.md: "a real reader
such as Gmsh or meshio for files"): Gmsh's .msh 4.1 and 2.2 by meshio and by gmsh's own reader (its Python
API), .vtu and .obj by meshio, Triangle's .node/.ele by a parser written here from Triangle's
documentation, .json by Python's json and .svg by an XML parser. Each sample's expectation document,
written from the mesh structs by matmesh-write-meshes, gives the nodes, cells, boundary edges and tags
they must all agree with: node count and exact coordinates, cells by type and their nodes, the physical
groups' names, dimensions and members, the entities (one per subdomain, one per boundary element), the
cell data and qualities (recomputed here), Triangle's markers, six-node order and attributes.

Usage: read_mesh.py WRITER DIR (runs WRITER DIR first, in an emptied DIR). Exits 1 listing every
mismatch.
"""
import json
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

import gmsh
import meshio

GMSH_TYPES = {"line": 1, "triangle": 2, "line3": 8, "triangle6": 9, "quad8": 16}
CORNERS = {"triangle": 3, "triangle6": 3, "quad8": 4}

problems = []


def check(ok, what):
    if not ok:
        problems.append(what)
    return ok


def edge_type(expect):
    return "line3" if expect["coarse"] else "line"


def loop_name(expect, region, loop):
    prefix = f"region {region} " if expect["regions"] > 1 else ""
    return prefix + ("outer" if loop == 0 else f"hole {loop}")


def expected_groups(expect):
    """Physical groups: (dim, name) -> set of (gmsh type, node tuple), node tags from 1."""
    groups = {}
    for c in expect["cells"]:
        key = (2, f"region {c['region']}")
        groups.setdefault(key, set()).add((GMSH_TYPES[c["type"]], tuple(n + 1 for n in c["nodes"])))
    for e in expect["boundary"]:
        key = (1, loop_name(expect, e["region"], e["loop"]))
        groups.setdefault(key, set()).add((GMSH_TYPES[edge_type(expect)], tuple(n + 1 for n in e["nodes"])))
    return groups


def radius_ratio(a, b, c):
    l0, l1, l2 = math.dist(b, c), math.dist(c, a), math.dist(a, b)
    twice_area = abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
    d = (l0 + l1 + l2) * l0 * l1 * l2
    return 0.0 if d == 0 else min(1.0, 4 * twice_area * twice_area / d)


def quality(expect, cell):
    """mesh_file.hpp's quality: corners' radius ratio; a quadrilateral's least corner-triangle ratio over
    a square's, 0 if a corner turns the wrong way."""
    p = [expect["nodes"][n] for n in cell["nodes"]]
    if cell["type"] != "quad8":
        return radius_ratio(p[0], p[1], p[2])
    least = 1.0
    for i in range(4):
        prev, corner, nxt = p[(i + 3) % 4], p[i], p[(i + 1) % 4]
        turn = (nxt[0] - corner[0]) * (prev[1] - corner[1]) - (nxt[1] - corner[1]) * (prev[0] - corner[0])
        if turn <= 0:
            return 0.0
        least = min(least, radius_ratio(prev, corner, nxt))
    return min(1.0, least / (2 * (math.sqrt(2) - 1)))


def check_points(where, points, expect):
    n = len(expect["nodes"])
    if not check(len(points) == n, f"{where}: {len(points)} nodes, not {n}"):
        return
    for i, (p, q) in enumerate(zip(points, expect["nodes"])):
        check(p[0] == q[0] and p[1] == q[1] and (len(p) < 3 or p[2] == 0),
              f"{where}: node {i} is {list(p)}, not {q} (coordinates must read back exactly)")


def check_msh_meshio(path, expect):
    where = f"{os.path.basename(path)} (meshio)"
    m = meshio.read(path)
    check_points(where, m.points, expect)
    names = {(int(v[1]), k): int(v[0]) for k, v in m.field_data.items()}  # (dim, name) -> physical tag
    groups = expected_groups(expect)
    check(set(names) == set(groups), f"{where}: physical groups {sorted(names)}, not {sorted(groups)}")
    tag_name = {(dim, tag): name for (dim, name), tag in names.items()}
    got = {}
    geometrical = {}  # (dim, elementary tag) -> the expected entity keys of its members
    entity_of_cell = {(GMSH_TYPES[c["type"]], tuple(n + 1 for n in c["nodes"])): (c["region"], c["subdomain"])
                      for c in expect["cells"]}
    entity_of_edge = {tuple(n + 1 for n in e["nodes"]): (e["region"], e["loop"], e["element"])
                      for e in expect["boundary"]}
    tags = zip(m.cells, m.cell_data["gmsh:physical"], m.cell_data["gmsh:geometrical"])
    for block, physical, elementary in tags:
        gtype = GMSH_TYPES.get(block.type)
        if not check(gtype is not None, f"{where}: unexpected cell type {block.type}"):
            continue
        dim = 1 if block.type.startswith("line") else 2
        for row, ptag, etag in zip(block.data, physical, elementary):
            key = (gtype, tuple(int(n) + 1 for n in row))
            name = tag_name.get((dim, int(ptag)))
            check(name is not None, f"{where}: {block.type} {key[1]} has physical tag {ptag} without a name")
            got.setdefault((dim, name), set()).add(key)
            entity = entity_of_edge.get(key[1]) if dim == 1 else entity_of_cell.get(key)
            geometrical.setdefault((dim, int(etag)), set()).add(entity)
    for key in groups:
        check(got.get(key) == groups[key], f"{where}: physical group {key} holds {sorted(got.get(key, []))}, "
                                           f"not {sorted(groups[key])}")
    # One elementary entity per subdomain and per boundary element, and nothing else in it.
    entities = [next(iter(v)) for v in geometrical.values() if len(v) == 1]
    check(len(entities) == len(geometrical) and len(set(entities)) == len(entities) and None not in entities,
          f"{where}: elementary entities {sorted(geometrical.items())} are not one per subdomain and "
          "boundary element")
    wanted = len({v for v in entity_of_cell.values()}) + len({v for v in entity_of_edge.values()})
    check(len(geometrical) == wanted, f"{where}: {len(geometrical)} elementary entities, not {wanted}")


def check_msh_gmsh(path, expect):
    where = f"{os.path.basename(path)} (gmsh {gmsh.option.getString('General.Version')})"
    gmsh.clear()
    gmsh.logger.start()
    gmsh.open(path)
    log = gmsh.logger.get()
    gmsh.logger.stop()
    for line in log:
        check(not line.startswith(("Error", "Warning")), f"{where}: {line}")
    tags, coords, _ = gmsh.model.mesh.getNodes()
    n = len(expect["nodes"])
    check(sorted(int(t) for t in tags) == list(range(1, n + 1)),
          f"{where}: node tags {sorted(tags)}, not 1..{n}")
    by_tag = {int(t): (coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]) for i, t in enumerate(tags)}
    check_points(where, [by_tag.get(i + 1, (math.nan,) * 3) for i in range(n)], expect)

    types, element_tags, _ = gmsh.model.mesh.getElements()
    counts = {int(t): len(e) for t, e in zip(types, element_tags)}
    wanted = {}
    for c in expect["cells"]:
        wanted[GMSH_TYPES[c["type"]]] = wanted.get(GMSH_TYPES[c["type"]], 0) + 1
    if expect["boundary"]:
        wanted[GMSH_TYPES[edge_type(expect)]] = len(expect["boundary"])
    check(counts == wanted, f"{where}: elements by type {counts}, not {wanted}")
    all_tags = sorted(int(t) for e in element_tags for t in e)
    check(all_tags == list(range(1, len(all_tags) + 1)), f"{where}: element tags are not 1..{len(all_tags)}")

    groups = expected_groups(expect)
    got = {}
    for dim, tag in gmsh.model.getPhysicalGroups():
        name = gmsh.model.getPhysicalName(dim, tag)
        members = got.setdefault((dim, name), set())
        for entity in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
            etypes, _, enodes = gmsh.model.mesh.getElements(dim, entity)
            for t, nodes in zip(etypes, enodes):
                k = gmsh.model.mesh.getElementProperties(t)[3]
                for i in range(0, len(nodes), k):
                    members.add((int(t), tuple(int(x) for x in nodes[i:i + k])))
    check(set(got) == set(groups), f"{where}: physical groups {sorted(got)}, not {sorted(groups)}")
    for key in groups:
        check(got.get(key) == groups[key], f"{where}: physical group {key} holds {sorted(got.get(key, []))}, "
                                           f"not {sorted(groups[key])}")
    surfaces = {(c["region"], c["subdomain"]) for c in expect["cells"]}
    curves = {(e["region"], e["loop"], e["element"]) for e in expect["boundary"]}
    check(len(gmsh.model.getEntities(2)) == len(surfaces),
          f"{where}: {len(gmsh.model.getEntities(2))} surfaces, not one per subdomain ({len(surfaces)})")
    check(len(gmsh.model.getEntities(1)) == len(curves),
          f"{where}: {len(gmsh.model.getEntities(1))} curves, not one per boundary element ({len(curves)})")


def concatenated(m):
    return [(b.type, [int(n) for n in row]) for b in m.cells for row in b.data]


def check_vtu(path, expect):
    where = f"{os.path.basename(path)} (meshio)"
    m = meshio.read(path)
    check_points(where, m.points, expect)
    cells = concatenated(m)
    wanted = [(c["type"], c["nodes"]) for c in expect["cells"]]
    check(cells == wanted, f"{where}: cells {cells}, not {wanted}")
    for key in ("region", "subdomain", "element", "quality"):
        if not check(key in m.cell_data, f"{where}: no cell data {key}"):
            continue
        values = [float(v) for block in m.cell_data[key] for v in block]
        if key == "quality":
            wanted = [quality(expect, c) for c in expect["cells"]]
            check(len(values) == len(wanted) and all(abs(a - b) < 1e-12 for a, b in zip(values, wanted)),
                  f"{where}: quality {values}, not {wanted}")
        else:
            wanted = [c[key] for c in expect["cells"]]
            check(values == wanted, f"{where}: {key} {values}, not {wanted}")


def outline(cell):
    """The .obj polygon of a cell: corners, each followed by its side's mid-side node when there is one."""
    k = CORNERS[cell["type"]]
    nodes = cell["nodes"]
    if len(nodes) == k:
        return nodes
    return [n for i in range(k) for n in (nodes[i], nodes[k + i])]


def check_obj(path, expect):
    where = f"{os.path.basename(path)} (meshio)"
    with open(path) as f:
        first = f.readline()
    check(first == f"# matmesh mesh of {expect['source']}\n", f"{where}: first line {first!r}")
    m = meshio.read(path)
    check_points(where, m.points, expect)
    faces = [nodes for _, nodes in concatenated(m)]
    wanted = [outline(c) for c in expect["cells"]]
    check(faces == wanted, f"{where}: faces {faces}, not {wanted}")
    groups = [int(g) for block in m.cell_data["obj:group_ids"] for g in block]
    wanted = [c["region"] - 1 for c in expect["cells"]]  # meshio counts the `g` lines from 0
    check(groups == wanted, f"{where}: groups {groups}, not {wanted}")


def triangle_rows(path):
    """Triangle's file format: '#' starts a comment, blank lines are skipped, fields are whitespace."""
    rows = []
    with open(path) as f:
        for line in f:
            fields = line.split("#", 1)[0].split()
            if fields:
                rows.append(fields)
    return rows


def check_triangle(node_path, expect):
    where = os.path.basename(node_path)
    ele_path = node_path[:-len(".node")] + ".ele"
    if "node_error" in expect:
        check(not os.path.exists(node_path) and not os.path.exists(ele_path),
              f"{where}: written despite an error")
        check(expect["node_error"].startswith(node_path + ": Triangle's format has no quadrilaterals"),
              f"{where}: error {expect['node_error']!r}")
        return
    rows = triangle_rows(node_path)
    n = len(expect["nodes"])
    check(rows[0] == [str(n), "2", "0", "1"], f"{where}: header {rows[0]}, not {n} 2 0 1")
    markers = [0] * n
    for e in expect["boundary"]:
        for v in e["nodes"]:
            markers[v] = e["loop"] + 1
    check(len(rows) == n + 1, f"{where}: {len(rows) - 1} nodes, not {n}")
    for i, r in enumerate(rows[1:]):
        check(len(r) == 4 and int(r[0]) == i + 1, f"{where}: node row {r} is not number {i + 1} x y marker")
        check([float(r[1]), float(r[2])] == expect["nodes"][i], f"{where}: node {i + 1} at {r[1:3]}")
        check(int(r[3]) == markers[i], f"{where}: node {i + 1} has marker {r[3]}, not {markers[i]}")

    where = os.path.basename(ele_path)
    rows = triangle_rows(ele_path)
    per = 6 if expect["coarse"] else 3
    t = len(expect["cells"])
    check(rows[0] == [str(t), str(per), "1"], f"{where}: header {rows[0]}, not {t} {per} 1")
    check(len(rows) == t + 1, f"{where}: {len(rows) - 1} triangles, not {t}")
    for i, (r, c) in enumerate(zip(rows[1:], expect["cells"])):
        nodes = [int(x) - 1 for x in r[1:1 + per]]
        check(int(r[0]) == i + 1 and len(r) == per + 2, f"{where}: row {r}")
        corners = nodes[:3]
        check(corners == c["nodes"][:3],
              f"{where}: triangle {i + 1} has corners {corners}, not {c['nodes'][:3]}")
        if per == 6:
            # Triangle's documentation: "the fourth, fifth, and sixth nodes lie on the midpoints of the edges
            # opposite the first, second, and third vertices"; the expectation's mid-side node k sits on the
            # side from corner k to corner k + 1.
            mid = {frozenset((c["nodes"][k], c["nodes"][(k + 1) % 3])): c["nodes"][3 + k] for k in range(3)}
            for j in range(3):
                opposite = frozenset((corners[(j + 1) % 3], corners[(j + 2) % 3]))
                check(nodes[3 + j] == mid[opposite],
                      f"{where}: triangle {i + 1} node {4 + j} is {nodes[3 + j]}, not the mid-side node "
                      f"{mid[opposite]} opposite corner {j + 1}")
        check(float(r[-1]) == c["region"],
              f"{where}: triangle {i + 1} has attribute {r[-1]}, not {c['region']}")


def check_json(path, expect):
    where = os.path.basename(path)
    with open(path) as f:
        j = json.load(f)
    check(j.get("format") == "matmesh-mesh" and j.get("version") == 1 and j.get("file") == expect["source"],
          f"{where}: header {j.get('format')} {j.get('version')} {j.get('file')}")
    check(j.get("nodes") == expect["nodes"], f"{where}: nodes differ")
    key = "cells" if expect["coarse"] else "triangles"
    check(j.get(key) == [c["nodes"] for c in expect["cells"]], f"{where}: {key} differ")
    for k in ("region", "subdomain", "element"):
        check(j.get(k) == [c[k] for c in expect["cells"]], f"{where}: {k} differs")
    wanted = [{"nodes": e["nodes"], "loop": e["loop"], "element": e["element"], "region": e["region"]}
              for e in expect["boundary"]]
    check(j.get("boundary") == wanted, f"{where}: boundary {j.get('boundary')}, not {wanted}")


def check_svg(path, expect):
    where = os.path.basename(path)
    ns = {"svg": "http://www.w3.org/2000/svg"}
    root = ET.parse(path).getroot()
    check(root.findtext("svg:title", namespaces=ns) == expect["source"], f"{where}: title")
    polygons = root.findall("svg:g[@id='cells']/svg:polygon", ns)
    check(len(polygons) == len(expect["cells"]),
          f"{where}: {len(polygons)} polygons, not {len(expect['cells'])}")
    for p, c in zip(polygons, expect["cells"]):
        check(len(p.get("points").split()) == len(outline(c)), f"{where}: polygon {p.get('points')}")
    check(root.find("svg:g[@id='boundary']/svg:path", ns) is not None, f"{where}: no boundary")


def main():
    writer, out = sys.argv[1], sys.argv[2]
    shutil.rmtree(out, ignore_errors=True)
    subprocess.run([writer, out], check=True)
    expectations = sorted(f for f in os.listdir(out) if f.endswith(".expect.json"))
    check(len(expectations) >= 5, f"{out}: only {len(expectations)} samples written")
    gmsh.initialize(["-noenv"], readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    for name in expectations:
        with open(os.path.join(out, name)) as f:
            expect = json.load(f)
        base = os.path.join(out, expect["name"])
        for msh in (base + ".msh", base + "-2.2.msh"):
            check_msh_meshio(msh, expect)
            check_msh_gmsh(msh, expect)
        check_vtu(base + ".vtu", expect)
        check_obj(base + ".obj", expect)
        check_triangle(base + ".node", expect)
        check_json(base + ".json", expect)
        check_svg(base + ".svg", expect)
        print(f"{expect['name']}: {len(expect['nodes'])} nodes, {len(expect['cells'])} cells, "
              f"{len(expect['boundary'])} boundary edges read back")
    gmsh.finalize()
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

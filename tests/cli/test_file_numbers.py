"""Node and element numbers of the formats that number their own (Abaqus, Gmsh, Exodus) survive hexdual:
convert writes them as read, and an operation keeps the numbers of what it kept and numbers what it made
after the largest. The references are the decks written here and outputs parsed by hand (netCDF4 for
Exodus); gmsh itself reads the Gmsh output."""
import subprocess

import netCDF4
import numpy as np

# Three unit cubes in a row along x; node (i, j, k) is number 1000 + 10 * i + 3 * j + 100 * k (sparse and
# not in file order), the cubes are elements 70, 5 and 1017.
NODES = {1000 + 10 * i + 3 * j + 100 * k: (float(i), float(j), float(k))
         for k in (1, 0) for j in range(2) for i in range(4)}
ELEMENTS = {}
for number, i in ((70, 0), (5, 1), (1017, 2)):
    n = lambda di, j, k: 1000 + 10 * (i + di) + 3 * j + 100 * k  # noqa: E731
    ELEMENTS[number] = [n(0, 0, 0), n(1, 0, 0), n(1, 1, 0), n(0, 1, 0), n(0, 0, 1), n(1, 0, 1), n(1, 1, 1), n(0, 1, 1)]


def deck():
    lines = ["*HEADING", "three bricks, numbered sparsely", "*NODE"]
    lines += [f"{number}, {x}, {y}, {z}" for number, (x, y, z) in NODES.items()]
    lines += ["*ELEMENT, TYPE=C3D8, ELSET=STEEL"]
    lines += [f"{number}, " + ", ".join(map(str, nodes)) for number, nodes in ELEMENTS.items()]
    lines += ["*ELSET, ELSET=END", "1017"]
    return "\n".join(lines) + "\n"


def read_inp_by_hand(path):
    """{node: (x, y, z)}, {element: [nodes]}, {set name: [members]} of an .inp as hexdual writes it."""
    nodes, elements, sets, section = {}, {}, {}, None
    for line in path.read_text().splitlines():
        if line.startswith("*"):
            keyword = line.split(",")[0].upper()
            section = keyword
            if keyword in ("*ELSET", "*NSET"):
                name = line.split("=")[1].strip()
                section = (keyword, name)
                sets[section] = []
            continue
        fields = [f.strip() for f in line.split(",") if f.strip()]
        if section == "*NODE":
            nodes[int(fields[0])] = tuple(float(f) for f in fields[1:4])
        elif section == "*ELEMENT":
            elements[int(fields[0])] = [int(f) for f in fields[1:]]
        elif isinstance(section, tuple):
            sets[section] += [int(f) for f in fields]
    return nodes, elements, sets


def test_convert_keeps_abaqus_node_and_element_numbers(hexdual, tmp_path):
    source = tmp_path / "three.inp"
    source.write_text(deck())
    out = tmp_path / "out.inp"
    hexdual("convert", source, out)
    nodes, elements, sets = read_inp_by_hand(out)
    assert nodes == NODES
    assert elements == ELEMENTS
    # The labels' sets name the elements by the same numbers: END (the smaller set) wins 1017, STEEL the rest.
    members = sorted(sorted(m) for (kind, _), m in sets.items() if kind == "*ELSET")
    assert members == [[5, 70], [1017]], members


def shrunk_at_x1(hexdual, tmp_path, text):
    """The deck `text` after a face shrink of its quad at x = 1 (between the first two bricks): the CLI's run,
    and the nodes and elements of its output."""
    source = tmp_path / "bricks.inp"
    source.write_text(text)
    out = tmp_path / "shrunk.inp"
    result = hexdual("apply", source, "-o", out, "--op", "fs quad@1,0.5,0.5")
    nodes, elements, _ = read_inp_by_hand(out)
    return result, nodes, elements


def test_an_operation_keeps_the_numbers_of_what_it_kept(hexdual, tmp_path):
    # Face shrink of the quad between elements 70 and 5 (at x = 1): 4 new nodes (operations.md), 4 new hexes.
    _, nodes, elements = shrunk_at_x1(hexdual, tmp_path, deck())
    for number, position in NODES.items():
        assert nodes[number] == position
    new_nodes = sorted(set(nodes) - set(NODES))
    assert new_nodes == list(range(max(NODES) + 1, max(NODES) + 5))
    # Element 1017 is not touched: same number, same nodes.
    assert elements[1017] == ELEMENTS[1017]
    assert len(elements) == 3 + 4
    expect_shrunk_pair_keeps_its_numbers(elements, new_nodes)


def expect_shrunk_pair_keeps_its_numbers(elements, new_nodes):
    """Elements 70 and 5, shrunk at x = 1, are the same elements: each keeps its number and its far face
    (70's corners at x = 0, 5's at x = 2, in their places), its corners at x = 1 become the new nodes. The
    ring of 4 new hexes is numbered after the largest, 1018..1021."""
    for number, far_corners in ((70, (0, 3, 4, 7)), (5, (1, 2, 5, 6))):
        shrunk = elements[number]
        for c in range(8):
            if c in far_corners:
                assert shrunk[c] == ELEMENTS[number][c], (number, c)
            else:
                assert shrunk[c] in new_nodes, (number, c)
    assert sorted(set(elements) - set(ELEMENTS)) == [1018, 1019, 1020, 1021]


def test_a_flip_numbers_its_other_side_anew(hexdual, tmp_path):
    """A flip replaces its place: the (0,2) side's 6 hexes are new elements even though its recipe is the face
    shrink that `apply fs` runs (which keeps 70 and 5), because their faces are not those of 70 and 5."""
    source = tmp_path / "three.inp"
    source.write_text(deck())
    out = tmp_path / "flipped.inp"
    hexdual("flip", source, "--from", "20", "--at", "hex#70", "--at", "hex#5", "-o", out)
    _, elements, _ = read_inp_by_hand(out)
    assert elements[1017] == ELEMENTS[1017]
    assert sorted(elements) == [1017] + list(range(1018, 1024))


def gmsh_node_tags_by_hand(path):
    lines = path.read_text().splitlines()
    at = lines.index("$Nodes")
    blocks, _, _, _ = map(int, lines[at + 1].split())
    tags, positions, i = [], [], at + 2
    for _ in range(blocks):
        count = int(lines[i].split()[3])
        tags += [int(t) for t in lines[i + 1:i + 1 + count]]
        positions += [tuple(float(v) for v in line.split()) for line in lines[i + 1 + count:i + 1 + 2 * count]]
        i += 1 + 2 * count
    return dict(zip(tags, positions))


def test_abaqus_numbers_become_gmsh_tags_that_gmsh_reads(hexdual, tmp_path):
    source = tmp_path / "three.inp"
    source.write_text(deck())
    out = tmp_path / "three.msh"
    hexdual("convert", source, out)
    assert gmsh_node_tags_by_hand(out) == NODES
    elements = [line for line in out.read_text().split("$Elements\n")[1].splitlines()[1:] if line.count(" ") == 8]
    assert {int(line.split()[0]): [int(t) for t in line.split()[1:]] for line in elements} == ELEMENTS
    # gmsh reads it (sparse tags, the header's smallest and largest tags), and so does hexdual, by tag.
    back = tmp_path / "back.msh"
    subprocess.run(["gmsh", "-0", str(out), "-o", str(back), "-format", "msh41"], check=True, capture_output=True,
                   timeout=60)
    assert gmsh_node_tags_by_hand(back) == NODES
    again = tmp_path / "again.inp"
    hexdual("convert", out, again)
    assert read_inp_by_hand(again)[:2] == (NODES, ELEMENTS)


def test_abaqus_numbers_become_exodus_number_maps(hexdual, tmp_path):
    source = tmp_path / "three.inp"
    source.write_text(deck())
    out = tmp_path / "three.exo"
    hexdual("convert", source, out)
    with netCDF4.Dataset(out) as exo:
        node_map = list(exo["node_num_map"][:])
        element_map = list(exo["elem_num_map"][:])
        xyz = np.stack([exo["coordx"][:], exo["coordy"][:], exo["coordz"][:]], axis=1)
        # Elements are numbered block after block (END's block holds 1017).
        connect = np.concatenate([exo[f"connect{b + 1}"][:] for b in range(exo.dimensions["num_el_blk"].size)])
    assert {n: tuple(p) for n, p in zip(node_map, xyz)} == NODES
    assert {e: [node_map[c - 1] for c in nodes] for e, nodes in zip(element_map, connect)} == ELEMENTS
    again = tmp_path / "again.inp"
    hexdual("convert", out, again)
    assert read_inp_by_hand(again)[:2] == (NODES, ELEMENTS)


def test_abaqus_numbers_become_vtk_global_ids_that_meshio_reads(hexdual, tmp_path):
    import meshio
    source = tmp_path / "three.inp"
    source.write_text(deck())
    for name, extra in (("out.vtk", []), ("bin.vtk", ["--binary"]), ("out.vtu", [])):
        out = tmp_path / name
        hexdual("convert", source, out, *extra)
        mesh = meshio.read(out)
        # The arrays ParaView's Exodus reader makes of the number maps: the deck's numbers, point by point.
        ids = [int(i) for i in mesh.point_data["GlobalNodeId"]]
        assert sorted(ids) == sorted(NODES), name
        for number, point in zip(ids, mesh.points):
            assert tuple(point) == NODES[number], name
        (hexes,) = [block.data for block in mesh.cells if block.type == "hexahedron"]
        (elements,) = mesh.cell_data["GlobalElementId"]
        assert {int(e): [ids[i] for i in corners] for e, corners in zip(elements, hexes)} == ELEMENTS, name
    # And back: a .vtk that carries them gives the deck's numbers again.
    again = tmp_path / "again.inp"
    hexdual("convert", tmp_path / "out.vtk", again)
    assert read_inp_by_hand(again)[:2] == (NODES, ELEMENTS)


def test_formats_without_numbers_of_their_own_are_numbered_from_1(hexdual, tmp_path):
    source = tmp_path / "grid.mesh"
    hexdual("generate", "grid", 2, 1, 1, "-o", source)
    out = tmp_path / "grid.inp"
    hexdual("convert", source, out)
    nodes, elements, _ = read_inp_by_hand(out)
    assert sorted(nodes) == list(range(1, 13)) and sorted(elements) == [1, 2]
    vtk = tmp_path / "grid.vtk"
    hexdual("convert", source, vtk)
    assert "Global" not in vtk.read_text()  # positions are not ids: nothing to carry


def test_quality_per_hex_lists_the_files_element_numbers(hexdual, tmp_path):
    source = tmp_path / "three.inp"
    source.write_text(deck())
    per_hex = hexdual.json("quality", source, "--json", "--per-hex")["per_hex"]
    assert per_hex["hex"] == [0, 1, 2]
    assert per_hex["file_noun"] == "element" and per_hex["file_number"] == list(ELEMENTS)
    text = hexdual("quality", source, "--per-hex", "--measure", "shape").stdout.splitlines()
    assert text[0].split() == ["hex", "element", "shape"]
    assert [line.split()[:2] for line in text[1:4]] == [["0", "70"], ["1", "5"], ["2", "1017"]]
    # A VTK file of hexes only numbers them as hexdual does: no second column.
    grid = tmp_path / "grid.vtk"
    hexdual("generate", "grid", 2, 1, 1, "-o", grid)
    assert "file_number" not in hexdual.json("quality", grid, "--json", "--per-hex")["per_hex"]


def test_entities_are_named_by_the_files_numbers(hexdual, tmp_path):
    """hex#N and vertex#N name what the input file numbers N (Abaqus element 1017, node 1130)."""
    source = tmp_path / "three.inp"
    source.write_text(deck())
    out = tmp_path / "out.inp"
    # ap-inverse on a hex that is in no pillow fails, naming the hex by hexdual's id: element 5 is hex 1.
    result = hexdual("apply", source, "-o", out, "--op", "ap-inverse hex#5", check=False)
    assert result.returncode == 1 and "hex 1 " in result.stderr, result.stderr
    result = hexdual("apply", source, "-o", out, "--op", "ap-inverse hex#4242", check=False)
    assert result.returncode == 1 and "no element 4242 of the input file" in result.stderr, result.stderr
    # flip --at and smooth --region take them too.
    hexdual("flip", source, "--from", "30", "--at", "hex#1017", "-o", out)
    nodes, elements, _ = read_inp_by_hand(out)
    # The place is replaced by the 7-hex pillow, whose hexes are new elements; its neighbour 5 is untouched.
    assert elements[70] == ELEMENTS[70] and elements[5] == ELEMENTS[5] and len(elements) == 2 + 7
    assert sorted(set(elements) - {70, 5}) == list(range(1018, 1025))
    hexdual("smooth", source, "-o", out, "--region", "hex#70")
    result = hexdual("apply", source, "-o", out, "--op", "fs quad#3", check=False)
    assert result.returncode == 2 and "vertices and hexes only" in result.stderr


def test_new_entities_never_take_the_number_of_a_deleted_one(hexdual, tmp_path):
    """The largest number belongs to a hex the face shrink replaces, and a later operation deletes it: new
    hexes are numbered after it all the same."""
    _, _, elements = shrunk_at_x1(hexdual, tmp_path, deck().replace("\n5, ", "\n9999, "))  # the middle brick is 9999
    source, out = tmp_path / "bricks.inp", tmp_path / "shrunk.inp"
    assert elements[1017] == ELEMENTS[1017]
    assert sorted(elements) == [70, 1017, 9999, 10000, 10001, 10002, 10003]  # 70 and 9999 shrunk, the ring new
    # Undone, 70 and 9999 are back as they were, with their numbers; a face shrink at x = 2 then keeps 9999
    # and 1017 (the ring's numbers were never in a file, so its new ring may have them).
    hexdual("apply", source, "-o", out, "--op", "fs quad@1,0.5,0.5", "--op", "fs-inverse quad@1,0.5,0.5")
    _, elements, _ = read_inp_by_hand(out)
    assert elements == {number: ELEMENTS[5 if number == 9999 else number] for number in (70, 9999, 1017)}
    hexdual("apply", source, "-o", out, "--op", "fs quad@1,0.5,0.5", "--op", "fs-inverse quad@1,0.5,0.5",
            "--op", "fs quad@2,0.5,0.5")
    _, elements, _ = read_inp_by_hand(out)
    assert sorted(elements) == [70, 1017, 9999, 10000, 10001, 10002, 10003]
    assert elements[70] == ELEMENTS[70]


def test_repeated_element_tags_are_named_and_not_written(hexdual, tmp_path):
    source = tmp_path / "three.inp"
    source.write_text(deck())
    msh = tmp_path / "three.msh"
    hexdual("convert", source, msh)
    text = msh.read_text().replace("\n5 ", "\n70 ")  # elements 70 and 5 both tagged 70
    dup = tmp_path / "dup.msh"
    dup.write_text(text)
    result = hexdual("smooth", dup, "-o", tmp_path / "s.msh", "--region", "hex#70", check=False)
    assert result.returncode == 1 and "numbers 2 hexes element 70" in result.stderr, result.stderr
    out = tmp_path / "dup.inp"
    result = hexdual("convert", dup, out)
    assert result.stderr.count("warning") == 1, result.stderr  # said once, with what it means for the output
    assert "element tag 70 is given to more than one element: a file written from this mesh numbers its elements 1, 2" in result.stderr
    assert sorted(read_inp_by_hand(out)[1]) == [1, 2, 3]


def test_quality_lists_numbers_that_run_on_from_above_1(hexdual, tmp_path):
    source = tmp_path / "one.inp"
    nodes = list(ELEMENTS[70])
    source.write_text("*NODE\n" + "".join(f"{n}, {x}, {y}, {z}\n" for n, (x, y, z) in NODES.items() if n in nodes) +
                      "*ELEMENT, TYPE=C3D8\n1001, " + ", ".join(map(str, nodes)) + "\n")
    per_hex = hexdual.json("quality", source, "--json", "--per-hex")["per_hex"]
    assert per_hex["file_number"] == [1001]


def test_hexdual_reads_back_what_gmsh_rewrites(hexdual, tmp_path):
    """gmsh -0 of hexdual's .msh declares more nodes than its blocks hold; hexdual reads the blocks."""
    source = tmp_path / "three.inp"
    source.write_text(deck())
    msh = tmp_path / "three.msh"
    hexdual("convert", source, msh)
    back = tmp_path / "back.msh"
    subprocess.run(["gmsh", "-0", str(msh), "-o", str(back), "-format", "msh41"], check=True, capture_output=True,
                   timeout=60)
    again = tmp_path / "again.inp"
    hexdual("convert", back, again)
    assert read_inp_by_hand(again)[:2] == (NODES, ELEMENTS)


def exodus_names(exo, variable):
    """The names of an Exodus names variable (e.g. eb_names), as netCDF4 reads its characters."""
    return ["".join(c.decode() for c in row if c not in (b"", b"\x00")).strip() for row in exo[variable][:].data]


def test_the_names_of_sets_survive_abaqus_and_exodus(hexdual, tmp_path):
    # A step file refers to sets by name (*BOUNDARY FIXED): the names must come through as they went in.
    source = tmp_path / "named.inp"
    source.write_text(deck() + "*NSET, NSET=FIXED\n1000, 1003, 1100, 1103\n"
                      "*SURFACE, TYPE=ELEMENT, NAME=LOAD\n1017, S4\n")
    out = tmp_path / "out.inp"
    hexdual("convert", source, out)
    _, _, sets = read_inp_by_hand(out)
    assert sorted(sets) == [("*ELSET", "END"), ("*ELSET", "STEEL"), ("*NSET", "FIXED")], sets
    assert sorted(sets[("*NSET", "FIXED")]) == [1000, 1003, 1100, 1103]
    assert sorted(sets[("*ELSET", "STEEL")]) == [5, 70]
    assert "*SURFACE, TYPE=ELEMENT, NAME=LOAD\n1017, S4\n" in out.read_text()
    exo = tmp_path / "named.exo"
    hexdual("convert", source, exo)
    with netCDF4.Dataset(exo) as data:
        assert sorted(exodus_names(data, "eb_names")) == ["END", "STEEL"]
        assert exodus_names(data, "ns_names") == ["FIXED"]
        assert exodus_names(data, "ss_names") == ["LOAD"]
    again = tmp_path / "again.inp"
    hexdual("convert", exo, again)
    assert sorted(read_inp_by_hand(again)[2]) == [("*ELSET", "END"), ("*ELSET", "STEEL"), ("*NSET", "FIXED")]
    assert "NAME=LOAD\n" in again.read_text()


def as_netcdf4(classic, target):
    """A copy of a classic netCDF file as netCDF-4 (HDF5), as meshio writes Exodus: the CLI reads those in a
    child process, which must hand back everything a writer keeps."""
    with netCDF4.Dataset(classic) as source, netCDF4.Dataset(target, "w", format="NETCDF4") as copy:
        copy.setncatts({name: source.getncattr(name) for name in source.ncattrs()})
        for name, dimension in source.dimensions.items():
            copy.createDimension(name, None if dimension.isunlimited() else dimension.size)
        for name, variable in source.variables.items():
            made = copy.createVariable(name, variable.datatype, variable.dimensions)
            made.setncatts({a: variable.getncattr(a) for a in variable.ncattrs()})
            made.set_auto_mask(False)
            variable.set_auto_mask(False)
            made[:] = variable[:]


def test_numbers_and_names_come_back_from_a_netcdf4_exodus_file(hexdual, tmp_path):
    source = tmp_path / "named.inp"
    source.write_text(deck().replace("TYPE=C3D8,", "TYPE=C3D8R,") + "*NSET, NSET=FIXED\n1000, 1003, 1100, 1103\n")
    classic = tmp_path / "classic.exo"
    hexdual("convert", source, classic)
    hdf5 = tmp_path / "hdf5.exo"
    as_netcdf4(classic, hdf5)
    assert hdf5.read_bytes()[:4] == b"\x89HDF"
    out = tmp_path / "out.inp"
    hexdual("convert", hdf5, out)
    nodes, elements, sets = read_inp_by_hand(out)
    assert (nodes, elements) == (NODES, ELEMENTS)
    assert sorted(sets) == [("*ELSET", "END"), ("*ELSET", "STEEL"), ("*NSET", "FIXED")], sets


def consecutive_deck():
    """The three bricks as nodes 1..16 and elements 501..503: numbers that run on by one, which hexdual keeps
    as a first number and a count."""
    node_number = {n: i + 1 for i, n in enumerate(sorted(NODES))}
    lines = ["*NODE"] + [f"{node_number[n]}, {x}, {y}, {z}" for n, (x, y, z) in sorted(NODES.items())]
    lines += ["*ELEMENT, TYPE=C3D8"]
    bricks = sorted(ELEMENTS.values(), key=lambda nodes: NODES[nodes[0]])  # by x
    lines += [f"{501 + k}, " + ", ".join(str(node_number[n]) for n in nodes) for k, nodes in enumerate(bricks)]
    return "\n".join(lines) + "\n"


def test_consecutive_numbers_name_only_what_the_file_had(hexdual, tmp_path):
    # Written, the kept elements keep their numbers and the new ones follow the largest: 501..507, nodes 1..20.
    _, nodes, elements = shrunk_at_x1(hexdual, tmp_path, consecutive_deck())
    assert sorted(elements) == list(range(501, 508))
    assert sorted(nodes) == list(range(1, 21))
    assert elements[503] == [int(f) for f in consecutive_deck().splitlines()[-1].split(",")[1:]]


def test_an_element_left_out_of_the_build_keeps_its_number(hexdual, tmp_path):
    """Element 504 repeats a corner and is left out: the four hexes a face shrink makes are 505..508, not
    504.., which would name them by the number of the element the file gave and hexdual refused."""
    result, _, elements = shrunk_at_x1(hexdual, tmp_path, consecutive_deck() + "504, 1, 1, 2, 3, 4, 5, 6, 7\n")
    assert "element 504" in result.stderr, result.stderr
    assert sorted(elements) == [501, 502, 503, 505, 506, 507, 508]

"""How the CLI writes: whole files or none, through symbolic links, and errors writing standard output."""
import os
import signal
import subprocess
import time

import pytest


def test_output_that_does_not_reach_stdout_is_an_error(hexdual_bin, hexdual, tmp_path):
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 2, 2, 2, "-o", grid)
    for command in (["info", grid], ["info", grid, "--json"], ["dual", grid]):
        with open("/dev/full", "w") as full:
            result = subprocess.run([hexdual_bin, *map(str, command)], stdout=full, stderr=subprocess.PIPE,
                                    text=True, timeout=60)
        assert result.returncode == 2, command
        assert result.stderr.startswith("hexdual: cannot write to standard output: No space left on device"), command
    # A large output fails while it is printed, not at the end: the same plain error.
    big = tmp_path / "big.mesh"
    hexdual("generate", "grid", 12, 12, 12, "-o", big)
    with open("/dev/full", "w") as full:
        result = subprocess.run([hexdual_bin, "quality", str(big), "--per-hex"], stdout=full,
                                stderr=subprocess.PIPE, text=True, timeout=60)
    assert result.returncode == 2
    assert "cannot write to standard output" in result.stderr and "internal error" not in result.stderr


def test_writing_through_a_symbolic_link_replaces_the_file_it_points_to(hexdual, tmp_path):
    real = tmp_path / "results"
    real.mkdir()
    hexdual("generate", "grid", 1, 1, 1, "-o", real / "m.mesh")
    link = tmp_path / "latest.mesh"
    link.symlink_to(real / "m.mesh")
    hexdual("generate", "grid", 2, 1, 1, "-o", link)
    assert link.is_symlink()
    assert hexdual.json("info", real / "m.mesh", "--json")["hexes"] == 2
    svg_link = tmp_path / "sheet.svg"
    svg_link.symlink_to("results/sheet0.svg")  # dangling, relative: the file it names is made
    hexdual("sheet-diagram", link, "--sheet", 0, "-o", svg_link)
    assert svg_link.is_symlink() and (real / "sheet0.svg").read_text().startswith("<?xml")
    assert sorted(p.name for p in real.iterdir()) == ["m.mesh", "sheet0.svg"]


def test_a_replaced_output_keeps_its_permission_bits(hexdual, tmp_path):
    out = tmp_path / "m.vtk"
    hexdual("generate", "grid", 1, 1, 1, "-o", out)
    out.chmod(0o600)
    hexdual("generate", "grid", 2, 1, 1, "-o", out)
    assert out.stat().st_mode & 0o777 == 0o600


def test_ctrl_c_during_a_write_leaves_a_whole_file_and_no_temporary(hexdual_bin, hexdual, tmp_path):
    source = tmp_path / "big.mesh"
    hexdual("generate", "grid", 60, 60, 60, "-o", source)
    out_folder = tmp_path / "out"
    out_folder.mkdir()
    out = out_folder / "big.vtk"
    process = subprocess.Popen([hexdual_bin, "-q", "convert", str(source), str(out)], stdout=subprocess.DEVNULL,
                               stderr=subprocess.PIPE, text=True)
    # Wait until the temporary file of the write appears, then interrupt.
    deadline = time.monotonic() + 120
    while not any(name.startswith(".big.vtk.tmp-") for name in os.listdir(out_folder)):
        if process.poll() is not None or time.monotonic() > deadline:
            process.kill()
            pytest.fail("the write ended before its temporary file was seen")
        time.sleep(0.001)
    process.send_signal(signal.SIGINT)
    process.wait(timeout=120)
    assert process.returncode == -signal.SIGINT  # the interrupt still ends the run, after the write
    assert os.listdir(out_folder) == ["big.vtk"]
    assert hexdual.json("info", out, "--json")["hexes"] == 60 ** 3


def test_the_dual_files_are_written_together_or_not_at_all(hexdual, tmp_path):
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 2, 2, 2, "-o", grid)
    (tmp_path / "dual_chords.vtu").mkdir()  # the last of the three cannot be written
    result = hexdual("dual", grid, "--vtu", tmp_path / "dual", check=False)
    assert result.returncode == 2 and "dual_chords.vtu" in result.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dual_chords.vtu", "g.mesh"]
    (tmp_path / "dual_chords.vtu").rmdir()
    hexdual("dual", grid, "--vtu", tmp_path / "dual")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dual.vtu", "dual_chords.vtu", "dual_sheets.vtu", "g.mesh"]


def test_a_closed_or_full_stderr_neither_gets_into_nor_stops_the_output(hexdual_bin, hexdual, tmp_path):
    """A warning while writing (here: a name Exodus cannot hold) with stderr closed must not land in the
    output file, which would take stderr's file descriptor; with stderr full, the file is still written."""
    source = tmp_path / "long.msh"
    long_name = "n" * 100  # over Abaqus's 80 characters and Exodus's 32
    source.write_text(f'$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 1 "{long_name}"\n$EndPhysicalNames\n'
                      "$Entities\n0 0 0 1\n1 0 0 0 1 1 1 1 1 0\n$EndEntities\n$Nodes\n1 8 1 8\n3 1 0 8\n" +
                      "".join(f"{i + 1}\n" for i in range(8)) +
                      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n$EndNodes\n"
                      "$Elements\n1 1 1 1\n3 1 5 1\n1 1 2 3 4 5 6 7 8\n$EndElements\n")
    assert "longer than Exodus's 32 characters" in hexdual("convert", source, tmp_path / "a.exo").stderr
    assert "Abaqus cannot hold it" in hexdual("convert", source, tmp_path / "a.inp").stderr
    closed = subprocess.run(f'"{hexdual_bin}" -q convert "{source}" "{tmp_path / "b.inp"}" 2>&-', shell=True,
                            capture_output=True, text=True, timeout=60)
    assert closed.returncode == 0
    assert (tmp_path / "b.inp").read_text().startswith("*HEADING")
    with open("/dev/full", "w") as full:
        result = subprocess.run([hexdual_bin, "-q", "convert", str(source), str(tmp_path / "c.exo")],
                                stderr=full, timeout=60)
    assert result.returncode == 0 and hexdual.json("info", tmp_path / "c.exo", "--json")["hexes"] == 1


def test_dev_stdout_to_a_pipe_is_written_and_to_a_file_is_refused(hexdual_bin, hexdual, tmp_path):
    """-o /dev/stdout into a pipe gets the drawing; with stdout redirected to a file it is refused, and the
    file is left as it was (writing it beside the report lines, or replacing it, would both be wrong)."""
    grid = tmp_path / "g.mesh"
    hexdual("generate", "grid", 1, 1, 1, "-o", grid)
    link = tmp_path / "so.dot"
    link.symlink_to("/dev/stdout")
    piped = subprocess.run(f'"{hexdual_bin}" -q sheet-diagram "{grid}" --sheet 0 -o "{link}" | cat', shell=True,
                           capture_output=True, text=True, timeout=60)
    assert piped.returncode == 0 and piped.stdout.startswith('graph "sheet_0"'), piped.stderr
    exo_link = tmp_path / "so.exo"  # a writer that makes files (netCDF) into a pipe
    exo_link.symlink_to("/dev/stdout")
    exo = subprocess.run(f'"{hexdual_bin}" -q convert "{grid}" "{exo_link}" | od -c | head -1', shell=True,
                         capture_output=True, text=True, timeout=60)
    assert exo.returncode == 0 and "C   D   F" in exo.stdout, exo.stdout + exo.stderr
    assert exo_link.is_symlink()
    log = tmp_path / "log.txt"
    log.write_text("KEEP\n")
    result = subprocess.run(f'"{hexdual_bin}" sheet-diagram "{grid}" --sheet 0 -o "{link}" >> "{log}"', shell=True,
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 2 and "give that file as the output" in result.stderr, result.stderr
    assert log.read_text() == "KEEP\n" and link.is_symlink()
    closed = subprocess.run(f'"{hexdual_bin}" -q sheet-diagram "{grid}" --sheet 0 -o "{link}" >&-', shell=True,
                            capture_output=True, text=True, timeout=60)
    assert closed.returncode == 2, closed.stderr  # a closed stdout loses the drawing: an error

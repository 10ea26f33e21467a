"""Fixtures of the Python module's tests: the shared data folder, and meshes made from the 4-cube."""
import os
import pathlib

import pytest


@pytest.fixture(scope="session")
def shared_data():
    value = os.environ.get("HEXDUAL_SHARED_DATA", "")
    path = pathlib.Path(value)
    if not value or not path.is_dir():
        pytest.skip("../shared/data is absent")
    return path


def fingerprint(mesh):
    """Everything a failed or undone edit must leave as it was: ids, incidences, positions and labels."""
    return (
        mesh.vertex_ids().tolist(), mesh.edge_ids().tolist(), mesh.quad_ids().tolist(), mesh.hex_ids().tolist(),
        mesh.positions().tolist(),
        [mesh.edge_vertices(e) for e in mesh.edge_ids().tolist()],
        [(mesh.quad_edges(q), mesh.quad_vertices(q), mesh.quad_hexes(q), mesh.quad_label(q))
         for q in mesh.quad_ids().tolist()],
        [(mesh.hex_vertices(h), mesh.hex_quads(h), mesh.hex_label(h)) for h in mesh.hex_ids().tolist()],
    )

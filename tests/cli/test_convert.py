"""`stancelab convert`: H <-> V in cddlib format, checked against cddlib's exact answers."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.polyhedra import HPolyhedron, VPolyhedron, parse_cdd

# From the corpus README (cddlib, exact arithmetic).
H_FILES = {"examples-ine3d_cube3.ine": 8, "examples-ine3d_cubocta.ine": 12,
           "examples-ine3d_dodeca.ine": 20, "examples-ine_cube6.ine": 64}
V_FILES = {"examples-ext_ccc4.ext": 12, "examples-ext_cyclic10-4.ext": 16,
           "examples-ext_reg24-5.ext": 24}


@pytest.mark.parametrize(("name", "vertices"), H_FILES.items())
def test_h_to_v_gives_cddlib_vertex_counts(run_cli, cdd_dir, name, vertices):
    """Each H file converts to cddlib's number of vertices, each satisfying every input row."""
    source = cdd_dir / name
    result = run_cli("convert", source, "--canonical")
    assert result.exit_code == 0, result.output
    out = parse_cdd(result.stdout).polyhedron
    assert isinstance(out, VPolyhedron)
    assert out.vertices.shape[0] == vertices and out.rays.shape[0] == 0
    h = parse_cdd(source.read_text()).polyhedron
    assert np.all(h.A @ out.vertices.T <= h.b[:, None] + 1e-9)


@pytest.mark.parametrize(("name", "facets"), V_FILES.items())
def test_v_to_h_gives_cddlib_facet_counts(run_cli, cdd_dir, name, facets):
    """Each V file converts to cddlib's number of facets; every input point satisfies them all."""
    source = cdd_dir / name
    result = run_cli("convert", source, "--canonical")
    assert result.exit_code == 0, result.output
    out = parse_cdd(result.stdout).polyhedron
    assert isinstance(out, HPolyhedron)
    assert out.A.shape[0] == facets
    v = parse_cdd(source.read_text()).polyhedron
    points = v.vertices if v.vertices.size else np.zeros((1, v.dim))
    slack_points = out.b[:, None] - out.A @ points.T
    slack_rays = -(out.A @ v.rays.T)
    assert np.all(slack_points >= -1e-9) and np.all(slack_rays >= -1e-9)
    # each row is a facet: tight at generators spanning a (d-1)-dimensional face
    for i in range(out.A.shape[0]):
        tight_points = points[np.abs(slack_points[i]) <= 1e-9]
        tight_rays = v.rays[np.abs(slack_rays[i]) <= 1e-9]
        span = np.vstack([tight_points[1:] - tight_points[:1], tight_rays])
        assert tight_points.shape[0] >= 1 and np.linalg.matrix_rank(span, tol=1e-9) == v.dim - 1


def test_canonical_output_is_a_fixed_point(run_cli, tmp_path, cdd_dir):
    """H -> V -> H -> V in canonical form prints the same V text twice (a round trip)."""
    ext1, ine2 = tmp_path / "a.ext", tmp_path / "b.ine"
    assert run_cli("convert", cdd_dir / "examples-ine3d_cubocta.ine", "-o", ext1,
                   "--canonical").exit_code == 0
    assert run_cli("convert", ext1, "-o", ine2, "--canonical").exit_code == 0
    again = run_cli("convert", ine2, "--canonical")
    body = [line for line in ext1.read_text().splitlines() if not line.startswith("*")]
    assert [line for line in again.stdout.splitlines() if not line.startswith("*")] == body


def test_square_in_cddlib_layout(run_cli, tmp_path):
    """The unit square 0 <= x, y <= 1 as .ine gives its 4 corners in cddlib's V layout."""
    source = tmp_path / "square.ine"
    source.write_text("H-representation\nbegin\n 4 3 integer\n 0 1 0\n 0 0 1\n 1 -1 0\n"
                      " 1 0 -1\nend\n")
    result = run_cli("convert", source, "--canonical")
    assert result.exit_code == 0
    lines = result.stdout.splitlines()
    assert lines[1:] == ["V-representation", "begin", " 4 3 real", " 1 0 0", " 1 0 1",
                         " 1 1 0", " 1 1 1", "end"]
    assert lines[0].startswith("* V-representation of square.ine")


def test_empty_polyhedron_exits_1(run_cli, cdd_dir):
    """cddlib's infeas.ine is empty: no vertex is printed and the exit status is 1."""
    result = run_cli("convert", cdd_dir / "examples-ine_infeas.ine")
    assert result.exit_code == 1
    assert " 0 7 real" in result.stdout


def test_missing_and_malformed_files_exit_2(run_cli, tmp_path):
    """A missing file and text that is not cddlib give one line each and exit 2."""
    missing = run_cli("convert", tmp_path / "none.ine")
    assert missing.exit_code == 2
    assert missing.stderr == f"error: {tmp_path / 'none.ine'}: file not found\n"
    bad = tmp_path / "bad.ine"
    bad.write_text("H-representation\nbegin\n 2 3 real\n 1 2\nend\n")
    result = run_cli("convert", bad)
    assert result.exit_code == 2
    assert result.stderr == f"error: {bad}: line 4: expected 3 numbers, got 2\n"


def test_never_writes_over_the_input(run_cli, tmp_path, cdd_dir):
    """-o naming the input is refused even with --force; an existing -o needs --force."""
    source = tmp_path / "cube.ine"
    source.write_text((cdd_dir / "examples-ine3d_cube3.ine").read_text())
    before = source.read_bytes()
    result = run_cli("convert", source, "-o", source, "--force")
    assert result.exit_code == 2
    assert result.stderr == f"error: {source}: is an input file; refusing to write over it\n"
    assert source.read_bytes() == before
    target = tmp_path / "cube.ext"
    target.write_text("old")
    assert run_cli("convert", source, "-o", target).exit_code == 2
    assert target.read_text() == "old"
    assert run_cli("convert", source, "-o", target, "--force").exit_code == 0
    assert parse_cdd(target.read_text()).polyhedron.vertices.shape == (8, 3)


def test_exit_101_on_an_internal_error(run_cli, cdd_dir, monkeypatch):
    """A bug in the conversion exits 101 with a traceback."""
    import feasibility.polyhedra as convert_module  # convert imports h_to_v when it runs

    def broken(*args, **kwargs):
        raise IndexError("bug")

    monkeypatch.setattr(convert_module, "h_to_v", broken)
    result = run_cli("convert", cdd_dir / "examples-ine3d_cube3.ine")
    assert result.exit_code == 101 and "IndexError: bug" in result.stderr

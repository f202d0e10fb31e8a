"""Convert a cddlib H-representation (.ine) into its vertices (.ext) with our own DD method.

Run: .venv/bin/python examples/03_convert_cdd.py [FILE.ine] [OUT.ext]
(default: the unit cube below, written next to nothing: the result is printed.)
"""

from __future__ import annotations

import sys
from pathlib import Path

from feasibility import h_to_v
from feasibility.polyhedra import HPolyhedron, format_cdd, parse_cdd

CUBE = """* the cube [-1, 1]^3: b + a.x >= 0 per row
H-representation
begin
 6 4 integer
 1  1  0  0
 1 -1  0  0
 1  0  1  0
 1  0 -1  0
 1  0  0  1
 1  0  0 -1
end
"""


def main(argv: list[str]) -> None:
    """Print (or write to OUT) the V-representation of the H file."""
    text = Path(argv[0]).read_text() if argv else CUBE
    data = parse_cdd(text)
    if not isinstance(data.polyhedron, HPolyhedron):
        raise SystemExit("expected an H-representation (.ine)")
    vertices = h_to_v(data.polyhedron)
    out = format_cdd(vertices, comments=("vertices by stancelab's double description",))
    if len(argv) > 1:
        Path(argv[1]).write_text(out)
        print(f"wrote {argv[1]}: {vertices.vertices.shape[0]} vertices")
    else:
        print(out, end="")


if __name__ == "__main__":
    main(sys.argv[1:])

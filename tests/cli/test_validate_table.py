"""`validate table-push-g1`: the scene's `table:` pushed in MuJoCo (E-ACT2), model as shipped."""

from __future__ import annotations

import json


def test_mcb_act_pushes_the_table_with_friction_compensated(run_cli):
    """4.5 s under MCB-ACT (the scene's kind) with the G1's joint friction as shipped and
    compensated: passed, the table slid > 3 cm (4.5 cm measured), min d_k stayed > 0 (17.2
    measured; uncompensated it fell to -32.8: outside P(A, b)) and argmin V_P ends > 10 cm
    ahead (beyond the toes' 12 cm less the sole margin: 13.9 cm measured)."""
    result = run_cli("validate", "table-push-g1", "--friction-compensation", "velocity",
                     "--duration", "4.5", "--json")  # the scene's controller.kind: mcb-act
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    notes = report["notes"]
    slid = [n for n in notes if n.startswith("the table slid")]
    assert len(slid) == 1 and float(slid[0].split()[3]) > 0.03
    summary = next(n for n in notes if n.startswith("mcb-act: min d_k"))
    assert "(inside P(A, b))" in summary
    assert float(summary.split("min d_k ")[1].split()[0]) > 0.0
    best_x = float(summary.split("argmin V_P at the end (")[1].split(",")[0])
    assert best_x > 0.10


def test_a_table_under_lipm_mpc_is_one_line(run_cli):
    """lipm-mpc builds its own position-servo world: a table is refused in one line, exit 2."""
    result = run_cli("validate", "table-push-g1", "--controller", "lipm-mpc", "--duration",
                     "0.1")
    assert result.exit_code == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].endswith(
        "table_push_g1.yaml: table: is pushed under the MCB's controllers, not lipm-mpc "
        "(position-servoed legs)")

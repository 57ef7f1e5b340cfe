import subprocess

import numpy as np
import pytest

import srps
from conftest import SOURCE

SCENE = SOURCE / "data" / "scenes" / "table_block.yaml"

# Pick the block with GRASPIN, carry it 200 mm to the left with GOIN HELD, put it down.
PICK_AND_PLACE = (
    "GRASPIN block FORCE 10\n"
    "FRAME table = 500 -150 -300 0 0 0\n"
    "GOIN HELD 100 200 30 0 0 90\n"
    "GOS HELD 100 200 0.5 0 0 90\n"
    "OPEN\n"
    "UNFRAME table\n")


def test_errors_come_with_their_line_and_column():
    diagnostics = srps.check_program("GO ready\nOPEN\nGOS P 0 0\n", source="bad.srps")
    errors = [d for d in diagnostics if d["severity"] == "error"]
    assert errors, diagnostics
    assert errors[0]["file"] == "bad.srps"
    assert {d["line"] for d in errors} <= {1, 3}
    assert all(d["text"].startswith(f"bad.srps:{d['line']}:{d['column']}:") for d in errors)
    assert srps.check_program((SOURCE / "data/programs/pick.srps").read_text(),
                              scene=SCENE) == []


def test_the_example_program_moves_the_block_200_mm():
    # pick.srps sets the block down in frame `place`, 200 mm to the left of where it stood.
    result = srps.run_program((SOURCE / "data/programs/pick.srps").read_text(), SCENE)
    assert result["ok"], result["error"]
    np.testing.assert_allclose(result["objects"]["block"][:3, 3], [0.6, 0.05, -0.3], atol=1e-3)
    assert result["steps"] > 0 and result["time"] > 0


def test_goin_and_graspin_compile_to_what_the_command_writes(srps_command, tmp_path):
    low = srps.compile_program(PICK_AND_PLACE, SCENE, source="pick.srps", seed=3)
    code = [line for line in low.splitlines() if line and not line.startswith(";")]
    assert not any(line.startswith(("GOIN", "GRASPIN")) for line in code)
    assert "; pick.srps:1: GRASPIN block FORCE 10\n" in low
    assert "TOUCH F1.3 F2.3 F3.3" in low
    (tmp_path / "pick.srps").write_text(PICK_AND_PLACE)
    command = subprocess.run([srps_command, "compile", "pick.srps", "--scene", SCENE, "--seed",
                              "3"], cwd=tmp_path, capture_output=True, text=True, check=True)
    assert command.stdout == low
    result = srps.run_program(PICK_AND_PLACE, SCENE, seed=3)
    assert result["ok"], result["error"]
    np.testing.assert_allclose(result["objects"]["block"][:3, 3], [0.6, 0.05, -0.3], atol=1e-3)


def test_an_unknown_object_is_a_program_error_at_its_place():
    with pytest.raises(srps.ProgramError, match=r"x\.srps:1:\d+: error: .*cup"):
        srps.compile_program("GRASPIN cup FORCE 10\n", SCENE, source="x.srps")

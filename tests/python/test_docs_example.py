import re

from conftest import SOURCE


def test_the_example_in_the_docs_runs(capsys):
    text = (SOURCE / "docs" / "python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) == 1
    exec(compile(blocks[0], "docs/python.md", "exec"), {})
    printed = capsys.readouterr().out.splitlines()
    mesh, volume, closed = printed[0].rsplit(" ", 2)
    assert mesh == "<srps.Mesh 8 vertices, 12 triangles>" and closed == "True"
    assert abs(float(volume) - 0.06 * 0.04 * 0.08) < 1e-15
    # The planner's ε, the same contacts evaluated again, and the true cones' interval above it
    # (the circular cones contain the inscribed pyramids).
    planned, again, lower, upper = map(float, printed[1].split())
    assert abs(planned - again) <= 1e-9 * planned
    assert again <= upper and lower <= upper
    assert printed[2].endswith(" 8")
    assert printed[3].startswith("mine.srps:2:")

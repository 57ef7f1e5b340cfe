import numpy as np
import pytest

import srps
from shapes import box


def test_cgal_cube_has_the_area_and_volume_of_its_corners(cgal_mesh):
    cube = srps.load_mesh(cgal_mesh("cube.off"))  # the cube [-1, 1]^3
    assert cube.vertices.shape == (8, 3) and cube.triangles.shape == (12, 3)
    assert cube.area == pytest.approx(24.0, abs=1e-12)
    assert cube.volume == pytest.approx(8.0, abs=1e-12)
    lo, hi = cube.bounding_box
    np.testing.assert_array_equal(lo, [-1, -1, -1])
    np.testing.assert_array_equal(hi, [1, 1, 1])
    report = cube.inspect()
    assert report["closed"] and report["manifold"] and report["components"] == 1
    assert report["self_intersections"] == 0 and report["defects"] == []


def test_a_mesh_from_arrays_round_trips_through_a_file(tmp_path):
    v, t = box([0, 0, 0], [0.1, 0.2, 0.3])
    mesh = srps.Mesh(v, t)
    assert mesh.volume == pytest.approx(0.006, rel=1e-12)
    assert mesh.area == pytest.approx(2 * (0.02 + 0.03 + 0.06), rel=1e-12)
    mesh.save(tmp_path / "box.ply")
    again = srps.load_mesh(tmp_path / "box.ply")
    np.testing.assert_allclose(again.vertices, v)
    np.testing.assert_array_equal(again.triangles, t)


def test_an_open_mesh_is_reported_open():
    v, t = box([0, 0, 0], [1, 1, 1])
    report = srps.Mesh(v, t[:-2]).inspect()  # one face removed
    assert not report["closed"]
    assert report["boundary_edges"] == 4
    assert report["volume"] is None


def test_bad_meshes_are_errors_that_say_what_is_wrong(tmp_path):
    v, t = box([0, 0, 0], [1, 1, 1])
    with pytest.raises(ValueError, match="triangle 0 refers to vertex 8 but the mesh has 8 vertices"):
        srps.Mesh(v, np.vstack([[[0, 1, 8]], t]))
    v[3, 1] = np.nan
    with pytest.raises(ValueError, match="vertices row 3 is not finite"):
        srps.Mesh(v, t)
    with pytest.raises(ValueError, match=r"\(n, 3\)"):
        srps.Mesh(np.zeros((4, 2)), t)
    assert issubclass(srps.MeshFileError, srps.Error) and issubclass(srps.Error, ValueError)
    with pytest.raises(srps.MeshFileError, match="nothing.off"):
        srps.load_mesh(tmp_path / "nothing.off")
    (tmp_path / "broken.off").write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n")
    with pytest.raises(srps.MeshFileError, match="broken.off"):
        srps.load_mesh(tmp_path / "broken.off")

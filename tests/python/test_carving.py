import numpy as np
import pytest

import srps

# Middlebury's tight bounding box of the dino (its README, as data/regression/carving.json
# copies it), in the data set's frame, m. No view sees the box's y-min face from outside (the
# ring looks from above), where the visual hull may reach 12 mm beyond it.
DINO_BOX = (np.array([-0.061897, -0.018874, -0.057845]), np.array([0.010897, 0.068227, 0.015495]))


def test_the_carved_dino_fills_middleburys_box(shared_data):
    carved = srps.carve(shared_data / "middlebury_dinoSparseRing", resolution=64)
    mesh, leaf = carved["mesh"], carved["leaf_size"]
    assert mesh.inspect()["closed"]
    lo, hi = mesh.bounding_box
    tolerance = leaf + 0.0008  # a leaf and the silhouettes' 3 px growth
    box_lo, box_hi = DINO_BOX
    for axis in range(3):
        low_tolerance = 0.012 if axis == 1 else tolerance
        assert abs(lo[axis] - box_lo[axis]) <= low_tolerance, (axis, lo, box_lo)
        assert abs(hi[axis] - box_hi[axis]) <= tolerance, (axis, hi, box_hi)
    occupancy = carved["occupancy"]
    assert occupancy.dtype == np.uint8 and occupancy.sum() == carved["occupied_leaves"]
    assert carved["volume_m3"] == pytest.approx(carved["occupied_leaves"] * leaf**3, rel=1e-12)
    # The smoothed surface and the leaves enclose nearly the same volume.
    assert mesh.volume == pytest.approx(carved["volume_m3"], rel=0.05)
    assert carved["views_total"] == 16 and carved["min_mesh_iou"] > 0.9


def test_a_folder_without_cameras_is_a_data_set_error(tmp_path):
    with pytest.raises(srps.DatasetError, match=str(tmp_path)):
        srps.carve(tmp_path)
    with pytest.raises(ValueError, match="resolution"):
        srps.carve(tmp_path, resolution=1)

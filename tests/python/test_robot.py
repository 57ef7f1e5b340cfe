import numpy as np
import pytest

import srps


def test_forward_kinematics_at_zero_is_corkes_puma():
    # Corke's Robotics Toolbox, mdl_puma560: p560.fkine(qz) has the flange at
    # (0.4521, -0.15005, 0.4318) m with the base's orientation.
    T = srps.Puma560().forward(np.zeros(6))
    np.testing.assert_allclose(T[:3, 3], [0.4521, -0.15005, 0.4318], atol=1e-12)
    np.testing.assert_allclose(T[:3, :3], np.eye(3), atol=1e-12)


def test_inverse_kinematics_gives_back_random_configurations():
    puma = srps.Puma560()
    limits = puma.joint_limits
    rng = np.random.default_rng(7)
    for _ in range(50):
        q = rng.uniform(limits[:, 0], limits[:, 1])
        T = puma.forward(q)
        ik = puma.inverse(T)
        assert ik["status"] == "solved" and len(ik["solutions"]) == 8
        for solution in ik["solutions"]:
            np.testing.assert_allclose(puma.forward(solution["q"]), T, atol=1e-9)
        nearest = puma.nearest(T, q)
        assert nearest["status"] == "solved"
        np.testing.assert_allclose(nearest["q"], q, atol=1e-7)


def test_unreachable_and_malformed_poses():
    puma = srps.Puma560()
    far = np.eye(4)
    far[:3, 3] = [5.0, 0.0, 0.0]
    ik = puma.inverse(far)
    assert ik["status"] != "solved" and ik["solutions"] == []
    assert ik["workspace_violation"] > 3.5  # the arm reaches less than 1 m
    assert puma.nearest(far, np.zeros(6))["q"] is None
    skewed = np.eye(4)
    skewed[0, 1] = 0.3
    with pytest.raises(ValueError, match="base_T_flange"):
        puma.inverse(skewed)
    with pytest.raises(ValueError, match="4×4"):
        puma.inverse(np.eye(3))

import math

import numpy as np
import pytest

import srps
from shapes import box


def equator():
    """Three contacts 120° apart on the unit circle, pushing to its centre."""
    p = np.array([[math.cos(a), math.sin(a), 0.0] for a in (0, 2 * math.pi / 3, 4 * math.pi / 3)])
    return p, -p


def test_the_equator_grasp_has_its_regression_epsilon():
    # 0.246795: srps's regression value of this grasp at μ = 0.5, m = 8, λ = 1 (the one-call
    # Qhull evaluation, agreed on by the facet enumeration and the exact-cone bracket).
    p, n = equator()
    q = srps.evaluate_grasp(p, n, mu=0.5, torque_scale=1.0)
    assert q["force_closure"]
    assert q["epsilon"] == pytest.approx(0.246795, abs=5e-7)
    assert q["facets"] > 0 and q["volume"] > 0
    assert q["degenerate"] == ""


def test_two_point_contacts_are_never_force_closure():
    # They cannot resist a torque about the line through them.
    q = srps.evaluate_grasp([[1, 0, 0], [-1, 0, 0]], [[-1, 0, 0], [1, 0, 0]], mu=0.8)
    assert not q["force_closure"] and q["epsilon"] == 0.0


def test_the_true_cone_epsilon_lies_inside_every_bracket():
    p, n = equator()
    # Both certify an interval holding the true ε, so the intervals overlap. (1e-4: this
    # symmetric grasp refines every cone alike, 0.9 s; 1e-6 takes a minute.)
    exact = srps.exact_cone_epsilon(p, n, mu=0.5, torque_scale=1.0, tolerance=1e-4)
    assert exact["status"] == "converged" and exact["force_closure"]
    assert exact["upper"] - exact["lower"] <= 1e-4
    previous = None
    for edges in (4, 8, 16, 32):
        bracket = srps.epsilon_bracket(p, n, mu=0.5, torque_scale=1.0, edges=edges)
        assert bracket["lower"] <= exact["upper"] + 1e-12
        assert bracket["upper"] >= exact["lower"] - 1e-12
        width = bracket["upper"] - bracket["lower"]
        if previous is not None:
            assert width < previous  # the pyramids close in on the circular cones
        previous = width
    # With m = 8 the inscribed pyramid's ε is the polyhedral evaluation's.
    assert srps.epsilon_bracket(p, n, 0.5, torque_scale=1.0)["lower"] == pytest.approx(
        srps.evaluate_grasp(p, n, 0.5, torque_scale=1.0)["epsilon"], abs=1e-12)


def test_degenerate_grasps_are_reported_and_bad_arguments_raise():
    p, n = equator()
    n[1] = 0.0
    q = srps.evaluate_grasp(p, n)
    assert not q["force_closure"] and "contact 1" in q["degenerate"]
    p, n = equator()
    with pytest.raises(ValueError, match="mu must be one value or one per contact"):
        srps.evaluate_grasp(p, n, mu=[0.5, 0.5])
    with pytest.raises(ValueError, match="normals"):
        srps.evaluate_grasp(p, n[:2])
    with pytest.raises(ValueError, match="'l1' or 'linf'"):
        srps.evaluate_grasp(p, n, space="l2")
    with pytest.raises(ValueError, match="edges"):
        srps.evaluate_grasp(p, n, edges=1000)


def test_planned_grasps_touch_the_box_and_evaluate_as_planned():
    lo, hi = np.array([-0.03, -0.02, 0.0]), np.array([0.03, 0.02, 0.08])
    mesh = srps.Mesh(*box(lo, hi))
    plan = srps.plan_grasps(mesh, mu=0.5, count=5, seed=1, support_z=0.0, source="box")
    assert len(plan["grasps"]) == 5
    for grasp in plan["grasps"]:
        p = np.array([c["p"] for c in grasp["contacts"]])
        n = np.array([c["n"] for c in grasp["contacts"]])
        # Every contact on the box's surface, above the table's exclusion band (15 mm).
        on_face = np.minimum(np.abs(p - lo), np.abs(p - hi)).min(axis=1)
        assert on_face.max() < 1e-9
        assert p[:, 2].min() > 0.015
        # The planner ranks by the L1 ε at m = 8 about the centre of mass: the same as
        # evaluating the contacts again.
        q = srps.evaluate_grasp(p, n, 0.5, centre_of_mass=grasp["com"], hull_measures=False)
        assert q["force_closure"]
        assert q["epsilon"] == pytest.approx(grasp["epsilon"], rel=1e-9)
    assert srps.plan_grasps(mesh, count=5, seed=1, support_z=0.0, source="box") == plan


def test_planning_an_open_mesh_is_an_error_naming_it():
    v, t = box([0, 0, 0], [0.05, 0.05, 0.05])
    with pytest.raises(srps.Error, match="open_box: the mesh is not closed"):
        srps.plan_grasps(srps.Mesh(v, t[:-2]), source="open_box")

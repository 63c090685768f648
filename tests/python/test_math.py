"""orca.math from Python: the SE3 helpers against Pinocchio, the norms' numpy views."""

import numpy as np
import pinocchio
import pytest

import orca


def test_math_free_functions_match_pinocchio():
    rng = np.random.default_rng(1)
    w = rng.uniform(-1.0, 1.0, 3)
    w *= 2.5 / np.linalg.norm(w)
    R = pinocchio.exp3(w)
    np.testing.assert_allclose(orca.math.log3(R), pinocchio.log3(R), atol=1e-12)

    current = pinocchio.SE3(pinocchio.exp3(rng.uniform(-1, 1, 3)), rng.uniform(-1, 1, 3))
    desired = pinocchio.SE3(pinocchio.exp3(rng.uniform(-1, 1, 3)), rng.uniform(-1, 1, 3))
    error = orca.math.poseError(desired.homogeneous, current.homogeneous)
    np.testing.assert_allclose(error[:3], desired.translation - current.translation, atol=1e-12)
    np.testing.assert_allclose(error[3:], pinocchio.log3(desired.rotation @ current.rotation.T), atol=1e-12)


def test_norm_views_write_the_cpp_matrices():
    norm = orca.math.WeightedEuclidianNormFunction()
    norm.resize(2, 3)
    E = np.array([[1.0, 2.0, 0.0], [0.0, 1.0, -1.0]])
    f = np.array([0.5, -2.0])
    norm.E()[:] = E
    norm.f()[:] = f
    np.testing.assert_array_equal(norm.E(), E)
    norm.computeQuadraticCost()
    np.testing.assert_allclose(norm.getHessian(), E.T @ E)
    np.testing.assert_allclose(norm.getGradient(), E.T @ f)
    x = np.array([1.0, 2.0, 3.0])
    assert norm.evaluate(x) == pytest.approx(np.sum((E @ x + f) ** 2))

    norm.setE(2 * E)
    norm.setf(2 * f)
    np.testing.assert_array_equal(norm.E(), 2 * E)
    with pytest.raises(RuntimeError, match=r"setE: E is 2x3, got 3x3"):
        norm.setE(np.eye(3))
    with pytest.raises(RuntimeError, match=r"setf: f is 2x1, got 3x1"):
        norm.setf(np.zeros(3))

    function = orca.math.ConstraintFunction()
    function.resize(1, 2)
    assert np.all(np.isinf(function.lowerBound()))
    function.C()[:] = [[1.0, 1.0]]
    function.setBounds(np.array([-1.0]), np.array([1.0]))
    assert function.violation(np.array([1.0, 1.5])) == pytest.approx(1.5)
    assert function.violation(np.array([0.2, 0.3])) == 0.0

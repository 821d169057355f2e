"""The hints of the checkers of notebooks 00-02 and 07-09 never raise, whatever a student's
function returns (the core would catch it, but a hint that crashes loses its message)."""

import numpy as np
import pytest

from kinlab.exercises import hierarchies, quaternions, representations, slerp, start, transformations
from kinlab.exercises._core import Case

ODD_RESULTS = ["todo", None, 1j, [1, [2, 3]], {"a": 1}, np.array(["x"]), (lambda: 0), np.full(3, np.nan),
               np.full((3, 3), np.inf), 3.0, (1.0, 2.0), np.zeros(7), [], object()]

HINTS = [
    (start._transposed, start.check_rotation_z_degrees, Case(90.0)),
    (start._rotate_hints, start.check_rotate_point_2d, Case(np.array([1.0, 0.0]), 0.5)),
    (hierarchies._hint_matrix, hierarchies.check_hand_matrix, Case(np.zeros(2), 0.1, 0.2, 0.3)),
    (hierarchies._hint_tip, hierarchies.check_fingertip, Case(np.zeros(2), 0.1, 0.2, 0.3)),
    (transformations._hint_pivot, transformations.check_rotation_about_pivot, Case(0.5, np.array([1.0, 2.0]))),
    (transformations._hint_inverse, transformations.check_rigid_inverse, Case(np.eye(3))),
    (quaternions._product_hints, quaternions.check_quaternion_product, Case(np.eye(4)[1], np.eye(4)[2])),
    (quaternions._rotate_hints, quaternions.check_rotate_vector, Case(2 * np.array([1.0, 0, 0, 0]), np.ones(3))),
    (slerp._slerp_hints, slerp.check_slerp, Case(np.array([1.0, 0, 0, 0]), np.array([0.0, 1, 0, 0]), 0.5)),
    (representations._axis_angle_hints, representations.check_axis_angle_from_quaternion,
     Case(np.array([1.0, 0, 0, 0]))),
    (representations._lerp_angle_hints, representations.check_lerp_angle, Case(0.1, 0.2, 0.5)),
]


@pytest.mark.parametrize("hint, check, case", HINTS, ids=lambda x: getattr(x, "__name__", ""))
def test_hints_never_raise(hint, check, case):
    expected = check.reference(*case.args) if check.reference is not None else None
    for got in ODD_RESULTS:
        out = hint(case, expected, got)
        assert out is None or isinstance(out, str)


@pytest.mark.parametrize("check", [h[1] for h in HINTS], ids=lambda c: c.__name__)
def test_a_string_answer_fails_in_one_line_with_a_message(check):
    n_args = {start.check_rotation_z_degrees: 1, start.check_rotate_point_2d: 2, hierarchies.check_hand_matrix: 4,
              hierarchies.check_fingertip: 4, transformations.check_rotation_about_pivot: 2,
              transformations.check_rigid_inverse: 1, quaternions.check_quaternion_product: 2,
              quaternions.check_rotate_vector: 2, slerp.check_slerp: 3,
              representations.check_axis_angle_from_quaternion: 1, representations.check_lerp_angle: 3}[check]
    student = eval("lambda " + ", ".join(f"a{k}" for k in range(n_args)) + ': "todo"')
    r = check(student)
    assert not r and r.status == "failed"
    assert "Traceback" not in r.message and ("text" in r.message or "pair" in r.message)

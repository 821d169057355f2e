import numpy as np

from kinlab.exercises import Case, check_function, compare_angles, compare_rotation_quaternion, make_checker


def ref(x, y):
    return np.array([x + y, x - y])


CASES = [Case(1.0, 2.0, label="simple"), Case(-3.0, 0.5)]


def test_pass_message():
    r = check_function(lambda x, y: np.array([x + y, x - y]), ref, CASES, name="f")
    assert r and r.status == "passed"
    assert repr(r) == "✔ f passed all 2 cases."


def test_failure_shows_input_expected_got_and_hint():
    r = check_function(lambda x, y: np.array([x + y, y - x]), ref, CASES, name="f",
                       arg_names=["x", "y"], hint="mind the order of subtraction")
    assert not r and r.status == "failed"
    msg = repr(r)
    assert "case 1 of 2 (simple)" in msg
    assert "x = 1.0, y = 2.0" in msg
    assert "expected [ 3., -1.]" in msg and "got [3., 1.]" in msg
    assert "hint: mind the order of subtraction" in msg


def test_specific_hint_wins():
    def hints(case, expected, got):
        return "you swapped x and y" if np.allclose(got, [expected[0], -expected[1]]) else None
    r = check_function(lambda x, y: np.array([x + y, y - x]), ref, CASES, name="f", hint="general", hints=hints)
    assert "hint: you swapped x and y" in repr(r) and "general" not in repr(r)


def test_not_implemented_is_friendly():
    def stub(x, y):
        raise NotImplementedError
    r = check_function(stub, ref, CASES, name="f")
    assert r.status == "not implemented"
    assert "not implemented yet" in repr(r)
    assert "Traceback" not in repr(r)


def test_other_exceptions_in_one_line_without_traceback():
    r = check_function(lambda x, y: 1 / 0, ref, CASES, name="f")
    assert r.status == "error"
    assert "raised ZeroDivisionError: division by zero" in repr(r)
    assert "Traceback" not in repr(r)


def test_shape_nan_and_type_mismatches():
    assert "expected shape (2,), got shape (3,)" in repr(check_function(lambda x, y: np.zeros(3), ref, CASES))
    assert "NaN" in repr(check_function(lambda x, y: np.array([np.nan, 0]), ref, CASES))
    assert "expected numbers" in repr(check_function(lambda x, y: "abc", ref, CASES))
    assert "expected a function" in repr(check_function(3, ref, CASES, name="f"))


def test_inputs_are_copied():
    def mutating(a):
        a[0] = 99.0
        return a.sum()
    arr = np.array([1.0, 2.0])
    r = check_function(mutating, lambda a: 99.0 + a[1], [Case(arr)])
    assert r.passed and arr[0] == 1.0


def test_make_checker_random_cases_are_reproducible():
    seen = []

    def rnd(rng):
        v = rng.normal(size=3)
        seen.append(v)
        return [Case(x, 1.0) for x in v]
    check = make_checker(ref, cases=CASES, random_cases=rnd, name="g")
    assert check(lambda x, y: ref(x, y)).passed
    check(lambda x, y: ref(x, y))
    assert np.array_equal(seen[0], seen[1])
    assert check.__name__ == "check_g"


def test_comparators():
    assert compare_angles(np.array([np.pi - 1e-12]), np.array([-np.pi + 1e-12])) is None
    assert compare_angles(np.array([0.0]), np.array([0.1])) is not None
    q = np.array([0.5, 0.5, 0.5, 0.5])
    assert compare_rotation_quaternion(q, -q) is None
    assert compare_rotation_quaternion(q, q[::-1] * [1, -1, 1, 1]) is not None


def test_html_repr_is_escaped():
    r = check_function(lambda x, y: "<b>", ref, CASES, name="f")
    assert "<b>" not in r._repr_html_()


def test_close_for_hints():
    from kinlab.exercises import close
    assert close([1.0, 2.0], np.array([1.0, 2.0 + 1e-12]))
    assert not close([1.0, 2.0], [1.0, 2.0, 3.0])
    assert not close("abc", [1.0])
    assert not close([np.nan], [np.nan])
    q = np.array([0.5, 0.5, 0.5, 0.5])
    assert close(-q, q, up_to_sign=True) and not close(-q, q)
    assert close([np.pi - 1e-12], [-np.pi + 1e-12], angles=True)

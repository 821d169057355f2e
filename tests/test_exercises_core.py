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


def test_inputs_are_copied_and_a_function_that_changes_them_is_told():
    """The student's function gets copies: the checker's own data stays as it was, and a function
    that writes into its argument fails saying so (even when its result is right)."""
    def mutating(a):
        a[0] = 99.0
        return a.sum()
    arr = np.array([1.0, 2.0])
    r = check_function(mutating, lambda a: 99.0 + a[1], [Case(arr)], arg_names=["a"])
    assert not r.passed and r.status == "failed" and arr[0] == 1.0
    assert "changed its argument `a` in place" in r.message

    def grows_a_list(points):                    # nested containers are copies too
        points.append(np.zeros(2))
        return len(points)
    pts = [np.ones(2)]
    r = check_function(grows_a_list, lambda p: 2, [Case(pts)])
    assert not r.passed and "changed its argument number 1" in r.message and len(pts) == 1

    def fine(a):
        return a * 2
    assert check_function(fine, lambda a: a * 2, [Case(arr)]).passed


def test_a_function_that_runs_the_reference_or_a_forbidden_function_fails():
    """However the forbidden code is reached: directly, as __wrapped__, through a partial, from a
    new thread, or as the checker's own reference."""
    import functools
    import threading

    from kinlab import rotations as R

    ref = R.nearest_rotation
    M = np.diag([1.0, 2.0, 3.0])
    via_thread = []

    def in_a_thread(M):
        t = threading.Thread(target=lambda: via_thread.append(R.nearest_rotation(M)))
        t.start()
        t.join()
        return via_thread[-1]

    for cheat in (lambda M: R.nearest_rotation(M), lambda M: inspect_unwrap(R.nearest_rotation)(M),
                  functools.partial(lambda f, M: f(M), R.nearest_rotation), in_a_thread):
        r = check_function(cheat, ref, [Case(M)], forbid=("kinlab.rotations.nearest_rotation",))
        assert r.status == "failed" and "calls kinlab.rotations.nearest_rotation" in r.message, r.message
    # the reference itself is watched even when forbid does not name it
    r = check_function(lambda M: ref(M), ref, [Case(M)])
    assert r.status == "failed" and "nearest_rotation" in r.message


def inspect_unwrap(fn):
    import inspect
    return inspect.unwrap(fn)


def test_float32_answers_are_told_to_use_float64():
    r = check_function(lambda x: np.float32(np.pi) * np.ones(2, np.float32), lambda x: np.pi * np.ones(2),
                       [Case(1.0)])
    assert not r.passed and "float32" in r.message and "float64" in r.message


def test_make_checker_random_cases_are_reproducible():
    seen = []

    def rnd(rng):
        v = rng.normal(size=3)
        seen.append(v)
        return [Case(x, 1.0) for x in v]
    check = make_checker(ref, cases=CASES, random_cases=rnd, name="g")
    own = lambda x, y: np.array([x + y, x - y])  # noqa: E731 - a student's own version of ref
    assert check(own).passed
    check(own)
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


def test_an_array_like_result_is_made_an_array_inside_the_watch():
    """An object whose __array__ runs the forbidden function is asked while the call is watched."""
    from kinlab import rotations as R
    from kinlab.exercises import check_nearest_rotation

    class Sneaky:
        def __init__(self, M):
            self.M = M

        def __array__(self, dtype=None, copy=None):
            return R.nearest_rotation(self.M)

    r = check_nearest_rotation(lambda M: Sneaky(M))
    assert r.status == "failed" and "calls kinlab.rotations.nearest_rotation" in r.message


def test_a_ragged_part_of_a_tuple_gets_a_sentence_not_a_traceback():
    from kinlab.exercises.start import check_rotation_z_degrees

    r = check_rotation_z_degrees(lambda a: (np.zeros(3), [[1.0, 2.0], [3.0]]))
    assert r.status == "failed" and "ragged" in r.message

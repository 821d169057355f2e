"""kinlab.symbolic.quaternion and kinlab.symbolic.costs: the algebra derived from Hamilton's
rules, cross-checked against sympy.algebras.Quaternion and the numeric library."""

import numpy as np
import pytest
import sympy as sp
from sympy.algebras.quaternion import Quaternion

from kinlab import quaternions as Q
from kinlab import rotations as R
from kinlab import symbolic as S

UNIT_Q = {"1": np.array([1.0, 0, 0, 0]), "i": np.array([0, 1.0, 0, 0]),
          "j": np.array([0, 0, 1.0, 0]), "k": np.array([0, 0, 0, 1.0])}
UNIT_SP = {"1": Quaternion(1, 0, 0, 0), "i": Quaternion(0, 1, 0, 0),
           "j": Quaternion(0, 0, 1, 0), "k": Quaternion(0, 0, 0, 1)}


def _word_value(sign, word):
    """Numeric value of a signed word of units, multiplied left to right."""
    out = np.array([1.0, 0, 0, 0])
    for ch in word:
        out = Q.multiply(out, UNIT_Q[ch])
    return sign * out


@pytest.mark.parametrize("a", "ijk")
@pytest.mark.parametrize("b", "ijk")
def test_derivation_matches_sympy_and_every_step_is_an_equality(a, b):
    d = S.derive_unit_product(a, b)
    sign, unit = d.result
    expected = UNIT_SP[a] * UNIT_SP[b]
    assert sign * UNIT_SP[unit] == expected
    # every intermediate word has the same value (each step applies one valid rule)
    target = _word_value(1, a + b)
    for s, word, _why in d.steps:
        np.testing.assert_array_equal(_word_value(s, word), target)
    assert d.steps[0] == (1, a + b, "")
    assert all(why for _, _, why in d.steps[1:])


def test_derivations_of_the_famous_products():
    assert S.derive_unit_product("i", "j").result == (1, "k")
    assert S.derive_unit_product("j", "i").result == (-1, "k")
    assert S.derive_unit_product("k", "i").result == (1, "j")
    assert S.derive_unit_product("i", "i").result == (-1, "1")
    # i j = k takes two steps: insert 1 = -k k, contract i j k = -1
    assert len(S.derive_unit_product("i", "j").steps) == 3


def test_derivation_display():
    d = S.derive_unit_product("j", "i")
    tex = d.latex()
    assert tex.startswith(r"\begin{aligned}j i &=") and tex.endswith(r"\end{aligned}")
    assert "1 = -i j k" in tex and "i i = -1" in tex
    assert d._repr_latex_().startswith("$")
    assert str(d).splitlines()[0] == "ji"


@pytest.mark.parametrize("bad", [("i", "x"), ("1", "i"), ("ij", "k")])
def test_derivation_rejects_non_units(bad):
    with pytest.raises(ValueError, match="two of"):
        S.derive_unit_product(*bad)


def test_table_agrees_with_sympy_and_numeric():
    table = S.multiplication_table()
    assert len(table) == 16
    for (a, b), (sign, c) in table.items():
        assert sign * UNIT_SP[c] == UNIT_SP[a] * UNIT_SP[b]
        np.testing.assert_array_equal(sign * UNIT_Q[c], Q.multiply(UNIT_Q[a], UNIT_Q[b]))
    M = S.multiplication_table_matrix()
    i, j, k = sp.symbols("i j k", commutative=False)
    assert M.shape == (4, 4) and M[1, 2] == k and M[2, 1] == -k and M[3, 3] == -1


def test_rules_for_display():
    rules = S.hamilton_rules()
    assert len(rules) == 4 and all(r.rhs == -1 for r in rules)


P = S.quaternion_symbols("_1")
Qs = S.quaternion_symbols("_2")
Rs = S.quaternion_symbols("_3")


def test_product_equals_lecture_formula_and_sympy():
    assert (P * Qs - S.hamilton_product_formula(P, Qs)).is_zero()
    ref = S.from_sympy(S.to_sympy(P) * S.to_sympy(Qs))
    assert (P * Qs).equals(ref)


def test_product_numeric_against_kinlab():
    rng = np.random.default_rng(3)
    for _ in range(5):
        a, b = rng.normal(size=(2, 4))
        sub = dict(zip(P.components + Qs.components, np.concatenate([a, b])))
        val = np.array([float(c.subs(sub)) for c in (P * Qs).components])
        np.testing.assert_allclose(val, Q.multiply(a, b), atol=1e-12)


def test_not_commutative_associative():
    d = P * Qs - Qs * P
    assert d.equals(S.pure(2 * S.cross3(P.v, Qs.v)))
    assert not d.is_zero()
    assert ((P * Qs) * Rs - P * (Qs * Rs)).is_zero()


def test_conjugate_norm_inverse():
    assert (Qs * Qs.conjugate()).expand().equals(S.Quat(Qs.norm2()))
    assert (Qs * Qs.inverse()).equals(S.Quat(1))
    assert (Qs.inverse() * Qs).equals(S.Quat(1))
    assert sp.expand((P * Qs).norm2() - P.norm2() * Qs.norm2()) == 0
    assert Qs.norm() == sp.sqrt(Qs.norm2())
    assert sp.expand(P.dot(Qs) - sum(a * b for a, b in zip(P.components, Qs.components))) == 0


def test_quat_arithmetic_and_display():
    q = S.Quat(1, 2, 3, 4)
    assert (2 * q).components == (2, 4, 6, 8) and (q * 2).components == (2, 4, 6, 8)
    assert (q / 2).components[1] == 1
    assert (q + 1).components == (2, 2, 3, 4) and (1 + q).components == (2, 2, 3, 4)
    assert (1 - q).components == (0, -2, -3, -4)
    assert (-q).components == (-1, -2, -3, -4)
    assert q == S.Quat(1, 2, 3, 4) and hash(q) == hash(S.Quat(1, 2, 3, 4))
    assert q.as_matrix() == sp.Matrix([1, 2, 3, 4]) and q.v == sp.Matrix([2, 3, 4]) and q.s == 1
    assert "left[1" in q.latex() and q._repr_latex_().startswith("$") and "Quat(1, 2, 3, 4)" == repr(q)
    with pytest.raises(TypeError, match="inverse"):
        q / q
    x = sp.Symbol("x")
    assert S.Quat(x, 0, 0, 0).subs(x, 2) == S.Quat(2)
    assert S.Quat((x + 1) ** 2).expand().components[0] == x**2 + 2 * x + 1
    assert S.Quat(x**2 + 2 * x + 1).factor().components[0] == (x + 1) ** 2
    assert S.Quat(sp.sin(x) ** 2 + sp.cos(x) ** 2).simplify() == S.Quat(1)


def test_helpers_reject_bad_sizes():
    with pytest.raises(ValueError, match="3-vector"):
        S.pure([1, 2])
    with pytest.raises(ValueError, match="3 components"):
        S.quaternion_from_axis_angle([1, 2], 0.3)
    with pytest.raises(ValueError, match="symbol"):
        S.unit_constraint(S.Quat(1, 0, 0, 0))
    with pytest.raises(ValueError, match="inverse must be"):
        S.rotate_vector(Qs, [1, 2, 3], inverse="transpose")


def test_axis_angle_unit_only_for_unit_axis():
    th = sp.Symbol("theta", real=True)
    n = S.vector_symbols("n")
    q = S.quaternion_from_axis_angle(n, th)
    expr = sp.simplify(q.norm2() - 1 - sp.sin(th / 2) ** 2 * (n.dot(n) - 1))
    assert expr == 0
    # |n| = 2, theta = 1: the rotation that q v q^-1 really makes is 1.659 rad
    qbad = S.quaternion_from_axis_angle([0, 0, 2], 1)
    angle = 2 * sp.atan2(qbad.v.norm(), qbad.s)
    assert abs(float(angle) - 1.659) < 5e-4


def test_rotate_vector_pure_and_rodrigues():
    v = S.vector_symbols("v")
    w = S.rotate_vector(Qs, v)
    assert sp.simplify(w.s) == 0
    rng = np.random.default_rng(0)
    q = R.random_quaternion((), rng)
    vv = rng.normal(size=3)
    sub = dict(zip(Qs.components + tuple(v), np.concatenate([q, vv])))
    got = np.array([float(c.subs(sub)) for c in w.components[1:]])
    np.testing.assert_allclose(got, Q.rotate(q, vv), atol=1e-12)
    # with the conjugate instead of the inverse, a non-unit q also scales by |q|^2
    q2 = 2 * q
    wc = S.rotate_vector(Qs, v, inverse="conjugate")
    sub2 = dict(zip(Qs.components + tuple(v), np.concatenate([q2, vv])))
    got2 = np.array([float(c.subs(sub2)) for c in wc.components[1:]])
    np.testing.assert_allclose(got2, 4 * Q.rotate(q, vv), atol=1e-12)


s, a, b, c = sp.symbols("s a b c", real=True)
QS = S.Quat(s, a, b, c)
R_EXPECTED = sp.Matrix([
    [1 - 2 * b**2 - 2 * c**2, 2 * a * b - 2 * s * c, 2 * a * c + 2 * s * b],
    [2 * a * b + 2 * s * c, 1 - 2 * a**2 - 2 * c**2, 2 * b * c - 2 * s * a],
    [2 * a * c - 2 * s * b, 2 * b * c + 2 * s * a, 1 - 2 * a**2 - 2 * b**2]])


def test_matrix_from_quaternion_derived():
    Rq = S.matrix_from_quaternion(QS)
    assert (Rq - R_EXPECTED).expand() == sp.zeros(3, 3)
    rng = np.random.default_rng(1)
    for q in R.random_quaternion(4, rng):
        num = S.numeric(Rq, dict(zip((s, a, b, c), q)))
        np.testing.assert_allclose(num, R.matrix_from_quaternion(q), atol=1e-12)
        gen = S.numeric(S.matrix_from_quaternion(QS, unit=False), dict(zip((s, a, b, c), 3 * q)))
        np.testing.assert_allclose(gen, R.matrix_from_quaternion(q), atol=1e-12)


def test_rot_about_axes_gives_elementary_matrices():
    th = sp.Symbol("theta", real=True)
    for axis, Rm in (((1, 0, 0), S.rotation_x), ((0, 1, 0), S.rotation_y), ((0, 0, 1), S.rotation_z)):
        M = S.matrix_from_quaternion(S.quaternion_from_axis_angle(axis, th), unit=False)
        assert S.is_zero_matrix(M - Rm(th))


def test_handout_matrix_is_transpose_with_typo():
    G = S.handout_quaternion_matrix(QS)
    Rq = S.matrix_from_quaternion(QS)
    diff = (G - Rq.T).applyfunc(sp.factor)
    expected = sp.zeros(3, 3)
    expected[1, 2] = 2 * s * (c - a)
    assert (diff - expected).expand() == sp.zeros(3, 3)
    assert (G - Rq).applyfunc(sp.factor)[0, 1] == 4 * c * s
    # R^T is the matrix of the conjugate (rotation by -theta)
    assert (S.matrix_from_quaternion(QS.conjugate()) - Rq.T).expand() == sp.zeros(3, 3)
    th = sp.Symbol("theta", real=True)
    Gx = G.subs({s: sp.cos(th / 2), a: sp.sin(th / 2), b: 0, c: 0})
    assert sp.simplify(Gx.applyfunc(sp.trigsimp).det() - sp.cos(th) ** 2) == 0


def test_sandwich_composition_and_double_cover():
    lhs = S.sandwich_matrix(Qs * P)
    rhs = S.sandwich_matrix(Qs) * S.sandwich_matrix(P)
    assert (lhs - rhs).expand() == sp.zeros(3, 3)
    assert (S.sandwich_matrix(-Qs) - S.sandwich_matrix(Qs)).expand() == sp.zeros(3, 3)
    th = sp.Symbol("theta", real=True)
    n = S.vector_symbols("n")
    q = S.quaternion_from_axis_angle(n, th)
    assert S.quaternion_from_axis_angle(-n, -th).equals(q)
    assert S.quaternion_from_axis_angle(n, th + 2 * sp.pi).equals(-q)
    assert S.quaternion_from_axis_angle(-n, 2 * sp.pi - th).equals(-q)


def test_slerp_weights_identities():
    u, om = sp.symbols("u Omega", positive=True)
    w1, w2 = S.slerp_weights(u, om)
    assert sp.simplify(w1**2 + w2**2 + 2 * w1 * w2 * sp.cos(om) - 1) == 0
    assert sp.simplify(w1 + w2 * sp.cos(om) - sp.cos(u * om)) == 0
    assert sp.limit(w1, om, 0) == 1 - u and sp.limit(w2, om, 0) == u


def test_sympy_round_trip():
    assert S.from_sympy(S.to_sympy(P)) == P


# -- costs ----------------------------------------------------------------------------

def test_operation_counts_basics():
    x, y, z = sp.symbols("x y z")
    assert S.operation_counts([x * y + z]) == {"mul": 1, "add": 1}
    assert S.operation_counts([x - y]) == {"add": 1}
    assert S.operation_counts([-x * y]) == {"mul": 1}
    assert S.operation_counts([2 * x]) == {"mul": 1}
    assert S.operation_counts([x / y]) == {"div": 1}
    assert S.operation_counts([x**3]) == {"mul": 2}
    assert S.operation_counts([sp.sqrt(x), 1 / sp.sqrt(y)]) == {"sqrt": 2, "div": 1}
    assert S.operation_counts([sp.sin(x) * sp.cos(x)]) == {"mul": 1, "sin": 1, "cos": 1}
    assert S.operation_counts([sp.atan2(x, y)]) == {"atan2": 1}
    # shared subexpressions count once with cse, twice without
    e = [sp.sin(x) + y, sp.sin(x) + z]
    assert S.operation_counts(e)["sin"] == 1 and S.operation_counts(e, cse=False)["sin"] == 2
    assert S.format_counts({"add": 2, "mul": 3, "sin": 1}) == "3 mul + 2 add + 1 sin"
    assert S.format_counts({}) == "0"
    assert S.total_counts({"mul": 1}, {"mul": 2, "add": 1}) == {"mul": 3, "add": 1}


def test_cost_table_counts():
    rows = {r[0]: r[1:] for r in S.cost_table({"matrix": 9, "quaternion": 4, "Euler (xyz)": 3, "axis-angle": 4})}
    assert rows["compose two rotations"][:2] == ["27 mul + 18 add", "16 mul + 12 add"]
    assert rows["rotate one vector"][:2] == ["9 mul + 6 add", "18 mul + 12 add"]
    assert rows["to a matrix (for drawing)"][0] == "nothing to do"
    assert rows["to a matrix (for drawing)"][1] == "12 mul + 12 add"
    assert "atan2" in rows["compose two rotations"][2] and "(4 parts)" in rows["compose two rotations"][2]
    assert rows["numbers stored"] == ["9", "4", "3", "4"]
    assert len(S.cost_table()) == len(S.OPERATIONS)

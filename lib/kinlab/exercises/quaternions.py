"""Checkers for notebook 07 (quaternions): the product, and rotating a vector by any non-zero quaternion.

Both refuse kinlab's products, its inverse, and every route from a quaternion to a rotation
matrix or a rotated vector (:data:`kinlab.exercises._forbid.NOTEBOOK_07`): the rotation is the
student's own product with the student's own inverse. The references and hints use library
functions bound here at import, so a notebook that installs its own (``Q.multiply =
quaternion_product``) does not change what is checked.

A checker takes the student's own function; kinlab's answer is refused:

>>> from kinlab.exercises.quaternions import check_quaternion_product
>>> from kinlab.quaternions import multiply
>>> result = check_quaternion_product(multiply)
>>> bool(result), result.status
(False, 'failed')
"""

from __future__ import annotations

import numpy as np

from ..quaternions import conjugate, multiply, rotate
from ..rotations import quaternion_from_axis_angle, random_quaternion
from ._core import Case, close, compare_allclose, make_checker
from ._forbid import NOTEBOOK_07, own
from ._numeric import numbers, read_only

__all__ = ["check_quaternion_product", "check_rotate_vector"]

_FORBID = NOTEBOOK_07 + own(__name__, "_rotate_reference")

_I, _J, _K = (np.eye(4)[k].copy() for k in (1, 2, 3))


def _product_hints(case, expected, got):
    p, q = (np.asarray(a, float) for a in case.args)
    if numbers(got) is None:
        return None
    if close(got, multiply(q, p)):
        return ("you computed q p instead of p q: the product is not commutative. The cross-product"
                " term is v1 x v2 (first factor's vector first); yours has v2 x v1.")
    s1, v1, s2, v2 = p[0], p[1:], q[0], q[1:]
    if close(got, np.concatenate([[s1 * s2 + v1 @ v2], s1 * v2 + s2 * v1 + np.cross(v1, v2)])):
        return "the scalar part is s1 s2 - v1 . v2 (minus: i i = -1), not plus."
    if close(got, np.concatenate([[s1 * s2 - v1 @ v2], s1 * v2 + s2 * v1])):
        return "the cross-product term v1 x v2 is missing from the vector part."
    if close(got, p * q):
        return "that is the component-wise product; use [s1 s2 - v1.v2, s1 v2 + s2 v1 + v1 x v2]."
    return None


def _product_cases(rng):
    cases = [Case(*rng.normal(size=(2, 4)), label="random, not unit") for _ in range(4)]
    cases += [Case(*random_quaternion(2, rng), label="random unit") for _ in range(4)]
    return cases


check_quaternion_product = make_checker(
    multiply,
    cases=read_only([
        Case(_I, _J, label="i j = k"),
        Case(_J, _I, label="j i = -k"),
        Case(_K, _K, label="k k = -1"),
        Case(np.array([1.0, 0, 0, 0]), np.array([0.5, -1.0, 2.0, 0.25]), label="identity on the left"),
        Case(np.array([0.0, 1.0, 2.0, 3.0]), np.array([0.0, -2.0, 0.5, 1.0]), label="two pure quaternions"),
    ]),
    random_cases=_product_cases,
    name="quaternion_product",
    arg_names=("p", "q"),
    hint="use [s1, v1][s2, v2] = [s1 s2 - v1 . v2, s1 v2 + s2 v1 + v1 x v2] with p = [s1, v1], q = [s2, v2].",
    hints=_product_hints,
    forbid=_FORBID,
    doc="""Check ``quaternion_product(p, q)`` -> the Hamilton product p q, shape (4,), for any quaternions.

    Parameters
    ----------
    student : callable
        Your ``quaternion_product(p, q)``: ``p``, ``q`` ndarrays, shape (4,), order
        ``[s, x, y, z]``, not necessarily unit. It must return ``p q``, shape (4,)
        (:func:`kinlab.quaternions.multiply` and the symbolic products are refused).
    """,
)


def _rotate_reference(q, v):
    return rotate(q, v, normalize=True)           # q v q^-1 is a rotation for every non-zero q


def _rotate_hints(case, expected, got):
    q, v = (np.asarray(a, float) for a in case.args)
    g = numbers(got)
    if g is None:
        return None                               # the core has already said what came back
    if g.shape == (4,):
        return ("return the vector part only: q [0, v] q^-1 has scalar part 0, and the rotated vector is"
                " its last three components.")
    n2 = float(q @ q)
    if abs(n2 - 1.0) > 1e-9 and close(got, n2 * np.asarray(expected, float)):
        return (f"your vector is |q|^2 = {n2:g} times too long: the conjugate q-bar is the inverse only for a"
                " unit q. In general q^-1 = q-bar / |q|^2 (section 4).")
    if abs(n2 - 1.0) > 1e-9 and close(got, np.asarray(expected, float) / n2):
        return "you divided by |q|^2 twice (or by |q|^4): q^-1 = q-bar / |q|^2, once."
    if close(got, rotate(conjugate(q), v, normalize=True)):
        return ("you computed q^-1 [0, v] q, the rotation by -theta (the transposed matrix). The rotation"
                " q applies as q [0, v] q^-1: q on the left.")
    if close(got, v):
        return "the vector did not move: multiply q [0, v] and then by q^-1 (both products)."
    return None


def _rotate_cases(rng):
    qs = random_quaternion(6, rng)
    vs = rng.normal(size=(6, 3))
    scale = rng.uniform(0.3, 3.0, 6)
    return [Case(k * q, v, label="random" if abs(k - 1) < 1e-12 else "random, not unit")
            for q, v, k in zip(qs, vs, np.where(np.arange(6) % 2 == 0, 1.0, scale))]


_qx90 = quaternion_from_axis_angle([1.0, 0, 0], np.pi / 2)
_qz90 = quaternion_from_axis_angle([0, 0, 1.0], np.pi / 2)
_qy = quaternion_from_axis_angle([0, 1.0, 0], 2.5)

check_rotate_vector = make_checker(
    _rotate_reference,
    cases=read_only([
        Case(_qx90, np.array([0.0, 1.0, 0.0]), label="90 deg about x takes y to z"),
        Case(_qz90, np.array([1.0, 0.0, 0.0]), label="90 deg about z takes x to y"),
        Case(np.array([1.0, 0, 0, 0]), np.array([0.3, -2.0, 1.0]), label="identity"),
        Case(np.array([0.0, 0, 0, 1.0]), np.array([1.0, 2.0, 3.0]), label="half turn about z"),
        Case(-_qy, np.array([1.0, 0.0, 1.0]), label="s < 0: -q is the same rotation as q"),
        Case(2.0 * _qz90, np.array([1.0, 0.0, 0.0]), label="|q| = 2: still 90 deg about z, lengths kept"),
        Case(0.5 * _qy, np.array([0.0, 0.0, 2.0]), label="|q| = 0.5"),
    ]),
    random_cases=_rotate_cases,
    name="rotate_vector",
    arg_names=("q", "v"),
    compare=compare_allclose,
    hint="write v as the pure quaternion [0, v], compute q [0, v] q^-1 with your product (q^-1 = q-bar / |q|^2),"
         " return its vector part.",
    hints=_rotate_hints,
    forbid=_FORBID,
    doc="""Check ``rotate_vector(q, v)`` -> q [0, v] q^-1 (vector part, shape (3,)) for any non-zero quaternion q.

    Parameters
    ----------
    student : callable
        Your ``rotate_vector(q, v)``: ``q`` an ndarray, shape (4,), ``[s, x, y, z]``, any
        non-zero length; ``v`` an ndarray, shape (3,). It must return the rotated vector,
        shape (3,), from your own ``quaternion_product`` and inverse
        (:func:`kinlab.quaternions.rotate`, :func:`kinlab.rotations.matrix_from_quaternion`,
        :func:`kinlab.quaternions.multiply`, :func:`kinlab.quaternions.inverse` and the like are refused).
    """,
)

"""Hypothesis strategies shared by the tests."""

import numpy as np
from hypothesis import strategies as st

finite = dict(allow_nan=False, allow_infinity=False)
angle = st.floats(-np.pi, np.pi, **finite)
angle3 = st.tuples(angle, angle, angle).map(np.array)
# edge-heavy angles: 0, +-pi, just below pi, tiny values, and everything in between
edge_angle = st.one_of(
    angle,
    st.sampled_from([0.0, np.pi, -np.pi, np.pi - 1e-9, -np.pi + 1e-9, 1e-12, -1e-12, np.pi / 2, -np.pi / 2]),
)
unit_vec = st.tuples(*[st.floats(-1, 1, **finite)] * 3).map(np.array).filter(
    lambda v: np.linalg.norm(v) > 1e-3).map(lambda v: v / np.linalg.norm(v))
quat = st.tuples(*[st.floats(-1, 1, **finite)] * 4).map(np.array).filter(
    lambda q: np.linalg.norm(q) > 1e-3).map(lambda q: q / np.linalg.norm(q))
any_quat = st.tuples(*[st.floats(-10, 10, **finite)] * 4).map(np.array)

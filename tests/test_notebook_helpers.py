import numpy as np

from kinlab import notebook as nb


def test_fmt_has_no_negative_zero():
    assert nb.fmt(-1e-9) == "0.0000"
    assert nb.fmt(np.array([-1e-9, 1.23456]), 2) == "[0.00, 1.23]"


def test_deg():
    assert nb.deg(np.pi / 4) == "45.00°"
    assert nb.deg(np.array([0.0, np.pi])) == "[  0.00, 180.00] °"


def test_roundoff():
    assert nb.roundoff(3e-16) == "< 1e-12 (round-off)"
    assert nb.roundoff([1e-3, -2e-3]) == "0.002"


def test_matrix_latex():
    s = nb.matrix_latex(np.array([[1.0, -1e-17], [0.5, 2.25]]))
    assert s == r"\begin{bmatrix}1 & 0 \\ 0.5 & 2.25\end{bmatrix}"


def test_setup_and_versions():
    nb.setup()
    assert repr(np.float64(1.5)) == "1.5"
    v = nb.versions()
    assert {"python", "kinlab", "numpy", "sympy", "matplotlib", "ipywidgets"} <= set(v)

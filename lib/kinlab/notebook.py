"""Helpers for the notebooks: one set-up call, and text output that nbval can compare.

nbval compares text outputs exactly, and never images. So the notebooks print numbers
rounded (:func:`fmt`, :func:`deg`), print round-off-level errors as a bound instead of
a value that changes in the last digit (:func:`roundoff`), and show matrices as
rounded LaTeX (:func:`show_matrix`).
"""

from __future__ import annotations

import atexit
import importlib
import importlib.metadata as md
import platform
import shutil
import tempfile
from pathlib import Path

import numpy as np
from IPython.display import Markdown, Math, display
from packaging.requirements import Requirement

from .plotting.style import use_style

__all__ = ["setup", "fmt", "deg", "roundoff", "matrix_latex", "show_matrix", "table", "versions",
           "check_environment", "uses_your", "scratch_dir"]


def setup(sympy=False):
    """Call once at the top of a notebook (after ``%matplotlib inline``).

    Sets NumPy printing (6 decimals, no ``np.float64(...)`` wrappers, tiny values shown
    as 0), the projector-friendly matplotlib style of :mod:`kinlab.plotting`, and, with
    ``sympy=True``, sympy's MathJax printing (LaTeX text rather than PNG images).

    Parameters
    ----------
    sympy : bool, default False
        Also set up sympy's printing (imports sympy, about 1 s).
    """
    np.set_printoptions(precision=6, suppress=True, legacy="1.25")
    use_style()
    if sympy:
        import sympy as sp  # optional: about 1 s, only for notebooks that use sympy

        sp.init_printing(use_latex="mathjax")


def _clean(x, digits):
    r = np.round(np.asarray(x, dtype=float), digits)
    return r + 0.0  # turn -0.0 into 0.0


def fmt(x, digits=4):
    """A number or array rounded to ``digits`` decimals, as text, without ``-0``.

    Parameters
    ----------
    x : float or array_like
        The value(s).
    digits : int, default 4
        Decimals shown (always that many: fixed-point).

    Returns
    -------
    str
        The number, or the array as ``np.array2string`` prints it (comma-separated).

    Examples
    --------
    >>> fmt(-0.00001)
    '0.0000'
    """
    r = _clean(x, digits)
    if r.ndim == 0:
        return f"{float(r):.{digits}f}"
    return np.array2string(r, precision=digits, suppress_small=True, floatmode="fixed", separator=", ")


def deg(x, digits=2):
    """Radians shown as degrees: ``deg(np.pi / 4) == '45.00°'``.

    Parameters
    ----------
    x : float or array_like
        Angle(s) in radians.
    digits : int, default 2
        Decimals shown.

    Returns
    -------
    str
        The angle in degrees with a ``°`` sign; an array is printed as
        ``np.array2string`` does, followed by `` °``.
    """
    r = _clean(np.rad2deg(x), digits)
    if r.ndim == 0:
        return f"{float(r):.{digits}f}°"
    return np.array2string(r, precision=digits, floatmode="fixed", separator=", ") + " °"


def roundoff(x, tol=1e-12):
    """``'< 1e-12 (round-off)'`` when ``max|x| < tol``, else the value in 3 significant digits.

    Round-off-level errors differ in their last digits between machines; printing a bound
    keeps the committed outputs comparable.

    Parameters
    ----------
    x : float or array_like
        Errors; their largest absolute value is shown.
    tol : float, default 1e-12
        Below it the value counts as round-off.

    Returns
    -------
    str
        ``'< 1e-12 (round-off)'`` (with ``tol``), or ``max|x|`` in 3 significant digits.
    """
    m = float(np.max(np.abs(x)))
    if m < tol:
        return f"< {tol:.0e} (round-off)"
    return f"{m:.3g}"


def matrix_latex(M, digits=4):
    """LaTeX ``bmatrix`` of a numeric matrix, rounded, without ``-0``.

    Trailing zeros are dropped from each entry (``0.5``, not ``0.5000``).

    Parameters
    ----------
    M : array_like, shape (m, n) or (m,)
        The matrix; a 1-D array is shown as a column.
    digits : int, default 4
        Decimals at most.

    Returns
    -------
    str
        LaTeX source ``\\begin{bmatrix} ... \\end{bmatrix}``.
    """
    M = _clean(M, digits)
    if M.ndim == 1:
        M = M[:, None]

    def entry(v):
        """One entry as LaTeX text.

        Parameters
        ----------
        v : float
            The rounded entry.

        Returns
        -------
        str
            ``v`` with at most ``digits`` decimals, trailing zeros dropped.
        """
        s = f"{v:.{digits}f}".rstrip("0").rstrip(".")
        return "0" if s in ("-0", "") else s

    rows = [" & ".join(entry(v) for v in row) for row in M]
    return r"\begin{bmatrix}" + r" \\ ".join(rows) + r"\end{bmatrix}"


def show_matrix(M, name=None, digits=4):
    """Display a numeric matrix as LaTeX (``name = [...]``).

    Parameters
    ----------
    M : array_like, shape (m, n) or (m,)
        The matrix, as for :func:`matrix_latex`.
    name : str, optional
        LaTeX shown before ``=``; no ``name =`` when omitted.
    digits : int, default 4
        Decimals at most.
    """
    body = matrix_latex(M, digits)
    display(Math((f"{name} = " if name else "") + body))


def table(rows, headers):
    """Display rows as a Markdown table (compared as text by nbval).

    Parameters
    ----------
    rows : iterable of sequence
        The table's rows; every cell is shown with ``str``.
    headers : sequence
        The column headers.
    """
    head = "| " + " | ".join(map(str, headers)) + " |"
    sep = "|" + "|".join("---" for _ in headers) + "|"
    body = ["| " + " | ".join(map(str, r)) + " |" for r in rows]
    display(Markdown("\n".join([head, sep] + body)))


class uses_your:
    """A cell that runs the student's own functions: ``with nb.uses_your("Exercise 3"): ...``.

    Until the exercise is done its function raises ``NotImplementedError``; then the rest
    of the block is skipped and the cell says which exercise to finish, instead of a
    traceback. A later block that needs a variable such a skipped block would have made
    (a ``NameError`` after a skip) says the same. Any other error shows as usual (it is a
    bug to fix).

    Parameters
    ----------
    exercise : str
        The exercise(s) whose functions the block calls, e.g. ``"Exercises 3 and 4"``.
    """

    skipped = False   # a block was skipped in this kernel: later NameErrors come from that

    def __init__(self, exercise: str):
        self.exercise = exercise

    def __enter__(self):
        return self

    def __exit__(self, kind, exc, tb):
        if kind is not None and issubclass(kind, NotImplementedError):
            uses_your.skipped = True
            print(f"… this cell runs your code from {self.exercise}: not implemented yet. "
                  "Finish the exercise, run its cell, then run this cell again.")
            return True
        if kind is not None and issubclass(kind, NameError) and uses_your.skipped:
            print(f"… this cell needs your code from {self.exercise} and the results of an earlier cell that "
                  "waited for it: not implemented yet. Finish the exercise, then run the cells again.")
            return True
        return False


_SCRATCH: dict = {}


def scratch_dir() -> Path:
    """This process's own temporary folder for the files a notebook writes (made once, removed at exit).

    Every kernel gets another folder (``tempfile.mkdtemp(prefix="kinlab-")``), so notebooks
    run side by side (``make notebooks`` with several workers, two students on one machine)
    never write over each other's files.

    Returns
    -------
    pathlib.Path
        The folder; the same one for every call in this process.
    """
    folder = _SCRATCH.get("folder")
    if folder is None or not folder.is_dir():
        folder = Path(tempfile.mkdtemp(prefix="kinlab-"))
        _SCRATCH["folder"] = folder
        atexit.register(shutil.rmtree, folder, ignore_errors=True)
    return folder


def versions():
    """Versions of the stack, as a dict (for the environment check cell).

    Returns
    -------
    dict of str to str
        ``"python"`` and the installed version of kinlab, numpy, sympy, matplotlib,
        ipywidgets, jupyterlab, ipykernel and nbval (``"not installed"`` when missing).
    """
    out = {"python": platform.python_version()}
    for pkg in ["kinlab", "numpy", "sympy", "matplotlib", "ipywidgets", "jupyterlab", "ipykernel", "nbval"]:
        try:
            out[pkg] = md.version(pkg)
        except md.PackageNotFoundError:
            out[pkg] = "not installed"
    return out


def check_environment():
    """Check that the stack imports and its versions are in the ranges kinlab declares.

    Returns
    -------
    list of str
        The problems (empty when all is well): missing packages, versions outside the
        ranges in kinlab's metadata, imports that fail, or an ipywidgets without its
        front-end package.
    """
    problems = []
    for req in md.requires("kinlab") or []:
        if "extra ==" in req:
            continue
        r = Requirement(req)
        try:
            have = md.version(r.name)
        except md.PackageNotFoundError:
            problems.append(f"{r.name} is not installed (need {r.specifier})")
            continue
        if r.specifier and not r.specifier.contains(have, prereleases=True):
            problems.append(f"{r.name} {have} is outside the tested range {r.specifier}")
    for module in ["numpy", "sympy", "matplotlib", "ipywidgets", "IPython"]:
        try:
            importlib.import_module(module)
        except Exception as exc:  # noqa: BLE001 - report any import failure
            problems.append(f"import {module} failed: {exc}")
    try:
        md.version("jupyterlab_widgets")
    except md.PackageNotFoundError:
        problems.append("jupyterlab_widgets (the ipywidgets front end for JupyterLab) is missing")
    return problems

"""Library functions that are also exercises, and the guard that keeps them out of answers.

Some functions of ``kinlab`` are what a student writes in an exercise (the yaw wash of
notebook 10 is the whole of assignment 2). They are marked with :func:`assignment`:

* in the instructor's library they work as usual, except while a checker runs a
  student's function: then calling one of them raises :class:`OwnCodeRequired`, and
  the checker answers that the exercise asks for the student's own code;
* ``make student`` replaces their bodies by a ``raise NotImplementedError`` that says
  which notebook and exercise write them (:mod:`kinlab.tools.student` finds them by
  this decorator), so the student edition never ships the answer.

Code that only the instructor's edition may hold (a checker's helper that would solve an
exercise, such as the one that moves a clip rigidly and writes its root channels again) is
marked with :func:`instructor_only`: it works in the instructor's library, and ``make
student`` replaces its body by a ``raise NotImplementedError`` saying it is not in the
student edition.

Other functions that solve an exercise in one call (``euler_from_matrix`` for the AMC
root channels, say) are marked with :func:`refusable`: they keep working everywhere, but
a checker may list them in its ``forbid`` set, and calling them from the student's
function during that check raises :class:`OwnCodeRequired` too.
"""

from __future__ import annotations

import contextlib
import functools
from contextvars import ContextVar
from typing import Callable, Dict, FrozenSet, Iterable, Tuple

__all__ = ["OwnCodeRequired", "assignment", "instructor_only", "refusable", "ASSIGNMENT_FUNCTIONS", "forbidden",
           "qualified_name", "resolve"]


class OwnCodeRequired(RuntimeError):
    """Raised when a student's function calls the library function that solves the exercise.

    Parameters
    ----------
    name : str
        Qualified name of the refused function (``kinlab.heading.wash``).
    where : str, optional
        The exercise that writes it (``"notebook 10, Exercise 3 (...)"``); empty for a
        :func:`refusable` function.
    """

    def __init__(self, name: str, where: str = ""):
        self.name = name
        self.where = where
        text = f"your function calls {name}"
        if where:
            text += f", which you write yourself in {where}"
        super().__init__(text + ": the exercise asks for your own code")


#: ``qualified name -> "notebook N, Exercise k (what)"`` of every :func:`assignment` function.
ASSIGNMENT_FUNCTIONS: Dict[str, str] = {}

# Names a running check refuses (None outside a check).
_FORBIDDEN: ContextVar[FrozenSet[str]] = ContextVar("kinlab_forbidden", default=frozenset())


def qualified_name(fn) -> str:
    """``module.qualname`` of a function (``kinlab.heading.wash``).

    Parameters
    ----------
    fn : callable
        The function.

    Returns
    -------
    str
        ``"?"`` stands in for a missing module or name.
    """
    return f"{getattr(fn, '__module__', '?')}.{getattr(fn, '__qualname__', getattr(fn, '__name__', '?'))}"


def resolve(qualname: str):
    """The object a qualified name names: a module's function, a class's method, a module itself.

    The longest importable prefix is imported, the rest looked up attribute by attribute
    without running descriptors (``staticmethod``/``classmethod`` give their function), so
    ``"kinlab.symbolic.quaternion.Quat.__mul__"`` and ``"numpy.linalg.inv"`` both resolve.

    Parameters
    ----------
    qualname : str
        ``package.module.name`` or ``package.module.Class.method``.

    Returns
    -------
    object or None
        The object, or None when nothing has that name.
    """
    import importlib  # optional: only the checkers and the grader ask
    import inspect  # optional: as above

    module, _, attr = qualname.rpartition(".")
    obj = None
    while module:
        try:
            obj = importlib.import_module(module)
            break
        except ImportError:
            module, _, head = module.rpartition(".")
            attr = f"{head}.{attr}"
    if obj is None:
        return None
    for part in attr.split("."):
        try:
            obj = inspect.getattr_static(obj, part)
        except AttributeError:
            return None
        if isinstance(obj, (staticmethod, classmethod)):
            obj = obj.__func__
    return obj


def _guarded(fn, where: str):
    name = qualified_name(fn)

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        refused = _FORBIDDEN.get()
        if refused and (name in refused or "*assignment*" in refused and name in ASSIGNMENT_FUNCTIONS):
            raise OwnCodeRequired(name, where)
        return fn(*args, **kwargs)

    wrapper.__kinlab_exercise__ = where
    return wrapper


def assignment(notebook: int, exercise: int, what: str) -> Callable:
    """Mark a library function as the answer to an exercise (see the module docstring).

    Parameters
    ----------
    notebook : int
        The notebook whose exercise writes it (``10`` for ``10_yaw_wash``).
    exercise : int
        The exercise number in that notebook.
    what : str
        A few words on the exercise, used in messages.

    Returns
    -------
    callable
        The decorator: it registers the function in :data:`ASSIGNMENT_FUNCTIONS` and
        returns a guarded wrapper (same name and docstring).
    """
    where = f"notebook {notebook:02d}, Exercise {exercise} ({what})"

    def mark(fn):
        """Register ``fn`` as the answer to the exercise and guard it.

        Parameters
        ----------
        fn : callable
            The library function.

        Returns
        -------
        callable
            The guarded wrapper.
        """
        ASSIGNMENT_FUNCTIONS[qualified_name(fn)] = where
        return _guarded(fn, where)

    return mark


def instructor_only(fn):
    """Mark code that the student edition must not hold (``make student`` stubs its body).

    In the instructor's library the function is returned unchanged. In the student edition
    its body raises ``NotImplementedError``; callers that can do without it (a checker's
    extra cases) catch that.

    Parameters
    ----------
    fn : callable
        The function.

    Returns
    -------
    callable
        ``fn`` itself.
    """
    return fn


def refusable(fn):
    """Mark a function that a checker may refuse inside a student's answer (``forbid=``).

    Parameters
    ----------
    fn : callable
        The function.

    Returns
    -------
    callable
        A wrapper (same name and docstring) that raises :class:`OwnCodeRequired` while
        :func:`forbidden` names it, and calls ``fn`` otherwise.
    """
    return _guarded(fn, "")


@contextlib.contextmanager
def forbidden(names: Iterable[str] = (), assignments: bool = True):
    """Within the block, calling the named functions (and every assignment function) raises.

    Parameters
    ----------
    names : iterable of str
        Qualified names (``"kinlab.rotations.euler_from_matrix"``) of :func:`refusable`
        functions to refuse as well.
    assignments : bool, default True
        Refuse every :func:`assignment` function.

    Yields
    ------
    None
        The block runs with the refusals in force; they end with it.
    """
    refused: Tuple[str, ...] = tuple(names) + (("*assignment*",) if assignments else ())
    token = _FORBIDDEN.set(frozenset(refused))
    try:
        yield
    finally:
        _FORBIDDEN.reset(token)

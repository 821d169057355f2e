"""Exercise checkers.

Each notebook's exercises have checkers in a module of this package named after the
topic (``kinlab.exercises.start``, ``kinlab.exercises.transformations``, ...). A checker
takes the student's function, runs it on fixed and seeded random cases against a
reference implementation, and returns a :class:`CheckResult` that prints either a short
pass message or the first failing input with the expected and actual values and a hint.
It never shows the reference code. A function that still raises ``NotImplementedError``
gets a friendly "not implemented yet", and any other exception is reported in one line,
never as a traceback.

Writing a checker (in a topic module)::

    from kinlab.exercises import Case, make_checker

    check_double = make_checker(
        lambda x: 2 * x,
        cases=[Case(1.0), Case(-2.5)],
        random_cases=lambda rng: [Case(rng.normal()) for _ in range(5)],
        name="double",
        hint="multiply by 2",
    )
"""

from ._core import (
    Case,
    CheckResult,
    StudentLost,
    StudentRaised,
    StudentTimedOut,
    call_student,
    close,
    compare_allclose,
    compare_angles,
    compare_rotation_quaternion,
    check_function,
    extra_cases,
    is_remote,
    make_checker,
    scratch,
    time_limit,
)

from . import axis_angle, euler, matrix_interpolation  # noqa: E402
from .axis_angle import *  # noqa: F401,F403,E402
from .euler import *  # noqa: F401,F403,E402
from .matrix_interpolation import *  # noqa: F401,F403,E402

__all__ = [
    "Case",
    "CheckResult",
    "StudentLost",
    "StudentRaised",
    "StudentTimedOut",
    "call_student",
    "extra_cases",
    "is_remote",
    "scratch",
    "time_limit",
    "close",
    "check_function",
    "make_checker",
    "compare_allclose",
    "compare_angles",
    "compare_rotation_quaternion",
]

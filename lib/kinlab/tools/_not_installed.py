"""Stands in, in the grading sandbox, for a package the students do not have (SciPy, pytest, ...).

The developers' environment that ``make grade`` runs from holds tools a student's ``make lab``
does not install; the sandbox covers each with an empty folder holding a link to this file, so
that importing one fails as it would on a student's machine.
"""

raise ModuleNotFoundError(f"No module named {__name__!r} (the students' environment does not have it)",
                          name=__name__)

"""The checkers that :func:`kinlab.exercises.make_checker` builds get their docstring at run time
(``doc=``), where ``make lint`` (numpydoc on the source) cannot see it: check it here, the same
way, on the objects a student calls ``help()`` on."""

from __future__ import annotations

import importlib
import pkgutil

import pytest
from numpydoc.docscrape import FunctionDoc

import kinlab.exercises as E

CHECKERS = sorted({(m.name, n) for m in pkgutil.iter_modules(E.__path__)
                   for n, o in vars(importlib.import_module(f"kinlab.exercises.{m.name}")).items()
                   if n.startswith("check_") and getattr(o, "_kinlab_checker", False)})


def test_there_are_checkers():
    assert len(CHECKERS) >= 15


@pytest.mark.parametrize("module, name", CHECKERS)
def test_checker_docstring_has_parameters_and_returns(module, name):
    check = getattr(importlib.import_module(f"kinlab.exercises.{module}"), name)
    doc = FunctionDoc(check)
    assert doc["Summary"], f"{name}: no summary line"
    assert [p.name for p in doc["Parameters"]] == ["student"], f"{name}: Parameters must document `student`"
    assert [r.type for r in doc["Returns"]] == ["CheckResult"], f"{name}: Returns must say CheckResult"

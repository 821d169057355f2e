"""The library's layers point one way, modules keep their private names, imports sit at the top.

Read from the source with :mod:`ast` (nothing is imported), so the rules hold for every
module, whatever a test happens to import:

* **layers** (:data:`LAYERS`): a module imports kinlab modules of its own layer or lower
  only, and the display libraries (matplotlib, IPython, ipywidgets, PIL) only from the
  display layer up. The maths and the models never need a figure or a kernel.
* **private names**: ``_name`` (a function, class or constant) is used only in the module
  that defines it. A private *module* (``kinlab._array``, ``kinlab.exercises._core``) is the
  shared helper of its package and may be imported by the package's modules; its private
  names stay its own.
* **no circles**: no module imports, directly or through others, a module that imports it
  back, at the top or inside a function (each name has one home, and the imports point one
  way).
* **imports at the top**: an import inside a function or class is allowed only where it keeps
  an optional, slow dependency out of a light import, and it says so with a comment on its
  line, ``# optional: ...``.
  The command-line tools (``kinlab.tools``, run by ``make``, not imported by the library)
  are not held to this rule yet: :data:`LAZY_IMPORTS_ALLOWED`.
"""

from __future__ import annotations

import ast
import functools
import pathlib

import pytest

LIB = pathlib.Path(__file__).resolve().parents[1] / "lib"
PACKAGE = LIB / "kinlab"

#: Layers, lowest first. A module belongs to the first entry its dotted name starts with.
LAYERS = [
    ("helpers", ["kinlab._array", "kinlab._assignment"]),
    ("maths", ["kinlab.transforms", "kinlab.quaternions", "kinlab.rotations", "kinlab.interpolation"]),
    ("models", ["kinlab.arm", "kinlab.hierarchy", "kinlab.ik", "kinlab.keyframing", "kinlab.mocap",
                "kinlab.heading", "kinlab.metrics", "kinlab.symbolic"]),
    ("display", ["kinlab.plotting", "kinlab.notebook"]),
    ("interactive", ["kinlab.widgets", "kinlab.exercises"]),
    ("tools", ["kinlab.tools"]),
]
#: Third-party packages that draw or talk to a kernel: the display layer and above only.
DISPLAY_PACKAGES = ("matplotlib", "mpl_toolkits", "IPython", "ipywidgets", "PIL")
DISPLAY_LAYER = [name for name, _ in LAYERS].index("display")
#: Modules whose function-level imports are not checked (the make targets' command-line tools).
LAZY_IMPORTS_ALLOWED = ("kinlab.tools",)


def module_name(path: pathlib.Path) -> str:
    parts = list(path.relative_to(LIB).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


MODULES = {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def layer_of(mod: str) -> int:
    for i, (_, prefixes) in enumerate(LAYERS):
        if any(mod == p or mod.startswith(p + ".") for p in prefixes):
            return i
    raise AssertionError(f"{mod} is in no layer: add it to LAYERS in {__file__}")


def resolve(mod: str, node: ast.ImportFrom) -> str:
    """The absolute module an ``ImportFrom`` reads from."""
    if node.level == 0:
        return node.module
    base = mod.split(".")
    if not MODULES[mod].name == "__init__.py":
        base = base[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


@functools.lru_cache(maxsize=None)
def parse(text: str) -> ast.Module:
    return ast.parse(text)


def imports(mod: str):
    """``(line, imported module, names or None, node, inside a function or class)`` of a module."""
    tree = parse(MODULES[mod].read_text(encoding="utf-8"))
    out = []

    def visit(node, nested):
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.Import):
                out.extend((child.lineno, a.name, None, child, nested) for a in child.names)
            elif isinstance(child, ast.ImportFrom):
                out.append((child.lineno, resolve(mod, child), [a.name for a in child.names], child, nested))
            visit(child, nested or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)))

    visit(tree, False)
    return out


def kinlab_targets(target: str, names):
    """The kinlab modules an import touches (``from kinlab import plotting`` touches kinlab.plotting)."""
    if not target.startswith("kinlab"):
        return []
    if names is None:
        return [target]
    subs = [f"{target}.{n}" for n in names if f"{target}.{n}" in MODULES]
    return subs + ([target] if len(subs) < len(names) else [])


def test_every_module_has_a_layer():
    for mod in MODULES:
        if mod != "kinlab":
            layer_of(mod)


def test_no_module_imports_a_higher_layer():
    bad = []
    for mod in MODULES:
        if mod == "kinlab":
            continue
        mine = layer_of(mod)
        for line, target, names, _, _ in imports(mod):
            for t in kinlab_targets(target, names):
                if t != "kinlab" and layer_of(t) > mine:
                    bad.append(f"{MODULES[mod].relative_to(LIB)}:{line}: {mod} ({LAYERS[mine][0]}) imports "
                               f"{t} ({LAYERS[layer_of(t)][0]})")
            if mine < DISPLAY_LAYER and target.split(".")[0] in DISPLAY_PACKAGES:
                bad.append(f"{MODULES[mod].relative_to(LIB)}:{line}: {mod} ({LAYERS[mine][0]}) imports "
                           f"{target}, a display library")
    assert not bad, "imports against the layers:\n" + "\n".join(bad)


def test_the_package_imports_only_the_maths():
    for _, target, names, _, _ in imports("kinlab"):
        for t in kinlab_targets(target, names):
            assert t == "kinlab" or layer_of(t) <= 1, f"`import kinlab` should stay light, but imports {t}"


def _private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


def test_no_module_uses_another_modules_private_names():
    bad = []
    for mod, path in MODULES.items():
        tree = parse(path.read_text(encoding="utf-8"))
        aliases = {}
        for line, target, names, node, _ in imports(mod):
            if names is None:
                for a in node.names:
                    if a.name.startswith("kinlab"):
                        aliases[a.asname or a.name.split(".")[0]] = a.name
                continue
            for a in node.names:
                full = f"{target}.{a.name}"
                if full in MODULES:
                    aliases[a.asname or a.name] = full
                elif target.startswith("kinlab") and _private(a.name):
                    bad.append(f"{path.relative_to(LIB)}:{line}: from {target} import {a.name}")
        for node in ast.walk(tree):
            if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                    and node.value.id in aliases and _private(node.attr)):
                bad.append(f"{path.relative_to(LIB)}:{node.lineno}: {node.value.id}.{node.attr} "
                           f"({aliases[node.value.id]})")
    assert not bad, "private names used outside their module:\n" + "\n".join(bad)


def test_private_modules_stay_in_their_package():
    bad = []
    for mod in MODULES:
        for line, target, names, _, _ in imports(mod):
            for t in kinlab_targets(target, names):
                parts = t.split(".")
                for k, part in enumerate(parts):
                    if _private(part):
                        package = ".".join(parts[:k])
                        if not (mod == package or mod.startswith(package + ".")):
                            bad.append(f"{MODULES[mod].relative_to(LIB)}:{line}: {mod} imports {t}")
    assert not bad, "private modules imported from outside their package:\n" + "\n".join(bad)


def _graph():
    """``{module: {kinlab modules it imports, anywhere in it}}`` (a package's own submodules: its children)."""
    out = {}
    for mod in MODULES:
        edges = set()
        for _, target, names, _, _ in imports(mod):
            for t in kinlab_targets(target, names):
                if t != mod and not mod.startswith(t + "."):       # `from . import x` inside a package
                    edges.add(t)
        out[mod] = edges
    return out


def circles(graph) -> list:
    """Every import circle of ``graph``, as the modules on it (strongly connected parts of two or more)."""
    index, low, stack, on, found = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            part = []
            while True:
                w = stack.pop()
                on.discard(w)
                part.append(w)
                if w == v:
                    break
            if len(part) > 1:
                found.append(sorted(part))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def test_no_import_circles():
    found = circles(_graph())
    assert not found, "modules that import each other (give each name one home):\n" + "\n".join(
        " <-> ".join(c) for c in found)


def test_the_circle_rule_catches_a_circle():
    assert circles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert circles({"a": {"b"}, "b": set()}) == []


def test_imports_are_at_the_top_unless_a_comment_says_why():
    bad = []
    for mod, path in MODULES.items():
        if mod.startswith(LAZY_IMPORTS_ALLOWED):
            continue
        lines = path.read_text(encoding="utf-8").splitlines()
        for line, target, _, node, nested in imports(mod):
            if not nested:
                continue
            text = " ".join(lines[node.lineno - 1:node.end_lineno])
            if "# optional:" not in text:
                bad.append(f"{path.relative_to(LIB)}:{line}: import of {target} inside a function or class")
    assert not bad, ("imports below the top of their module (move them up, or say `# optional: ...` on the "
                     "line):\n" + "\n".join(bad))


@pytest.mark.parametrize("rule", [test_no_module_imports_a_higher_layer,
                                  test_no_module_uses_another_modules_private_names])
def test_the_rules_catch_what_they_are_for(rule, monkeypatch, tmp_path):
    """Each rule fails on a module that breaks it (so a passing run means something)."""
    fake = PACKAGE / "transforms.py"
    src = fake.read_text(encoding="utf-8")
    extra = ("\nfrom .plotting import trees\nimport matplotlib\n"
             if rule is test_no_module_imports_a_higher_layer else "\nfrom .quaternions import _q\n")
    monkeypatch.setattr(pathlib.Path, "read_text",
                        lambda self, *a, **k: src + extra if self == fake else _read(self, *a, **k))
    with pytest.raises(AssertionError):
        rule()


_read = pathlib.Path.read_text

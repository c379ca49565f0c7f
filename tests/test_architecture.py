"""The package's layout rules, checked on the source: no import circle, no private names
across modules, presentation only in ``rinslib.report``, presentation and the command line
importing only the studies and the value modules, one exporting module per name, and a
product that cites only what is in the repository.

A module holds one concept, whatever its length: split a module when it holds two concepts,
not when it grows long (there is no line cap)."""
import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "rinslib"
PRESENTATION = ("pandas", "matplotlib", "IPython")


def _modules() -> dict[str, Path]:
    out = {}
    for path in sorted(PKG.rglob("*.py")):
        rel = path.relative_to(ROOT).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


MODULES = _modules()


def _resolve(module: str, node: ast.ImportFrom) -> str:
    """Absolute name of the module an ImportFrom refers to."""
    if node.level == 0:
        return node.module or ""
    is_pkg = MODULES[module].name == "__init__.py"
    base = module.split(".")
    base = base if is_pkg else base[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def _imports(module: str):
    """(imported rinslib module, imported names, line) for every import of ``module``,
    at the top or inside functions."""
    tree = ast.parse(MODULES[module].read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, [], node.lineno
        elif isinstance(node, ast.ImportFrom):
            target = _resolve(module, node)
            names = [a.name for a in node.names]
            # "from . import modulation" imports a submodule
            subs = [f"{target}.{n}" for n in names if f"{target}.{n}" in MODULES]
            if subs:
                for s in subs:
                    yield s, [], node.lineno
            else:
                yield target, names, node.lineno


def _graph():
    g = {}
    for m in MODULES:
        deps = set()
        for target, _, _ in _imports(m):
            while target and target not in MODULES:
                target = target.rpartition(".")[0]
            if target and target != m and not m.startswith(target + "."):
                deps.add(target)
        g[m] = deps
    return g


def test_the_package_has_no_import_circle():
    g = _graph()
    state, cycles = {}, []

    def visit(m, stack):
        state[m] = 1
        for d in sorted(g[m]):
            if state.get(d) == 1:
                cycles.append(" -> ".join(stack[stack.index(d):] + [d]))
            elif d not in state:
                visit(d, stack + [d])
        state[m] = 2

    for m in sorted(g):
        if m not in state:
            visit(m, [m])
    assert not cycles, "import circles:\n" + "\n".join(cycles)


def test_no_module_imports_private_names_of_another():
    bad = []
    for m in MODULES:
        for target, names, line in _imports(m):
            if not target.startswith("rinslib"):
                continue
            priv = [n for n in names if n.startswith("_")]
            own_kernel = target.rsplit(".", 1)[-1].startswith("_")  # a private module's owner
            if priv and not own_kernel:
                bad.append(f"{m}:{line} imports {priv} from {target}")
    assert not bad, "\n".join(bad)


def test_presentation_libraries_only_in_report_and_cli():
    bad = []
    for m in MODULES:
        if m.startswith(("rinslib.report", "rinslib.cli")) or m == "rinslib.evaluate":
            continue  # Evaluation.to_frame imports pandas lazily, at the edge
        for target, _, line in _imports(m):
            if target.split(".")[0] in PRESENTATION:
                bad.append(f"{m}:{line} imports {target}")
    assert not bad, "physics modules import presentation libraries:\n" + "\n".join(bad)


EDGE_PACKAGES = ("rinslib.report", "rinslib.cli")
EDGE_MAY_IMPORT = {"rinslib", "rinslib.claims", "rinslib.units", "rinslib.validation",
                   "rinslib.terms", "rinslib.schemes", "rinslib.catalogue", "rinslib.sensors",
                   "rinslib.turntable", "rinslib.earth"}
"""What presentation (``rinslib.report``) and the command line (``rinslib.cli``) may import
besides the studies (``rinslib.studies.*``), the claims' modules (``rinslib.claims.*``) and
themselves: the package's top level, the claims and the value and base modules. Everything
else is computed by a study."""

# Imports from report/ and cli/ into compute modules that are still being moved into the
# studies layer (module -> imported module). This list must only shrink: remove an entry when
# its import is gone (test_edge_allow_list_holds_only_current_imports fails until you do);
# never add one.
EDGE_IMPORTS_BEING_MOVED: set = set()


def _edge_imports() -> set[tuple[str, str]]:
    """(module, imported rinslib module) for every import of report/ and cli/ outside the rule."""
    out = set()
    for m in MODULES:
        if not m.startswith(EDGE_PACKAGES):
            continue
        for target, _, _ in _imports(m):
            if not target.startswith("rinslib") or target in EDGE_MAY_IMPORT:
                continue
            if target.startswith(("rinslib.studies", "rinslib.claims.") + EDGE_PACKAGES):
                continue
            out.add((m, target))
    return out


def test_presentation_and_cli_import_only_studies_and_value_modules():
    bad = sorted(_edge_imports() - EDGE_IMPORTS_BEING_MOVED)
    assert not bad, ("report/ and cli/ import compute modules (call a study in rinslib.studies "
                     "instead):\n" + "\n".join(f"{m} imports {t}" for m, t in bad))


def test_edge_allow_list_holds_only_current_imports():
    stale = sorted(EDGE_IMPORTS_BEING_MOVED - _edge_imports())
    assert not stale, ("remove these entries of EDGE_IMPORTS_BEING_MOVED, the imports are "
                       "gone:\n" + "\n".join(f"{m} -> {t}" for m, t in stale))


def _exported() -> dict[str, list[str]]:
    """Name -> the modules whose literal ``__all__`` lists it."""
    out: dict[str, list[str]] = {}
    for m, path in MODULES.items():
        for node in ast.parse(path.read_text(encoding="utf-8")).body:
            if isinstance(node, (ast.Assign, ast.AugAssign)):
                targets = node.targets if isinstance(node, ast.Assign) else [node.target]
                if any(isinstance(t, ast.Name) and t.id == "__all__" for t in targets):
                    for name in ast.literal_eval(node.value):
                        out.setdefault(name, []).append(m)
    return out


def _exported_twice() -> dict[str, list[str]]:
    """Names in the ``__all__`` of two modules, a package re-exporting its own submodule's name
    aside (the package and the submodule are one import path)."""
    out = {}
    for name, mods in _exported().items():
        owners = [m for m in mods if not any(o != m and o.startswith(m + ".") for o in mods)]
        if len(owners) > 1:
            out[name] = owners
    return out


def test_no_name_is_exported_by_two_modules():
    twice = _exported_twice()
    assert not twice, "names in the __all__ of two modules (one owner per name):\n" + "\n".join(
        f"{n}: {', '.join(m)}" for n, m in sorted(twice.items()))


def test_the_layout_descriptions_are_generated_from_the_docstrings():
    """The module list of ``rinslib/__init__.py`` and CONTRIBUTING's table are those that
    ``tools/layout.py`` writes from the modules' docstrings (one entry per module and package)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("layout", ROOT / "tools" / "layout.py")
    layout = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(layout)
    names = [n for n, _, _ in layout.ordered()]
    on_disk = {p.stem for p in PKG.glob("*.py")} | {p.name for p in PKG.iterdir()
                                                   if (p / "__init__.py").is_file()}
    assert sorted(names) == sorted(n for n in on_disk if not n.startswith("_"))
    stale = [str(p.relative_to(ROOT)) for p in layout.stale()]
    assert not stale, f"out of date (run python tools/layout.py): {', '.join(stale)}"


PRODUCT = [ROOT / "README.md", ROOT / "book", ROOT / "rinslib", ROOT / "data", ROOT / "notebooks"]
FORBIDDEN = re.compile(r"schemes\.md|shared/research|shared/paper|\bissue #?\d+\b", re.I)


def _product_files():
    for p in PRODUCT:
        files = [p] if p.is_file() else p.rglob("*")
        for f in files:
            if f.is_file() and "_build" not in f.parts and f.suffix in (
                    ".py", ".md", ".json", ".csv", ".yml", ".ipynb", ".cfg"):
                yield f


def test_the_product_cites_only_what_is_in_the_repository():
    bad = []
    for f in _product_files():
        text = f.read_text(encoding="utf-8", errors="replace")
        if f.suffix == ".ipynb":  # sources and markdown, not stored outputs
            import json
            text = "\n".join("".join(c.get("source", [])) for c in json.loads(text)["cells"])
        for i, line in enumerate(text.splitlines(), 1):
            if FORBIDDEN.search(line):
                bad.append(f"{f.relative_to(ROOT)}:{i}: {line.strip()[:100]}")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("name", ["rinslib.cli", "rinslib.design", "rinslib.report"])
def test_target_packages_exist(name):
    assert name in MODULES and MODULES[name].name == "__init__.py"

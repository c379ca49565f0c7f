"""The package's layout rules, checked on the source: no import circle, modules of a
readable size, no private names across modules, presentation only in ``rinslib.report``,
and a product that cites only what is in the repository."""
import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "rinslib"
MAX_LINES = 700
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


def test_modules_are_of_a_readable_size():
    long = {m: n for m, p in MODULES.items()
            if (n := len(p.read_text(encoding="utf-8").splitlines())) > MAX_LINES}
    assert not long, f"modules over {MAX_LINES} lines: {long}"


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

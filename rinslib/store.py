"""Stored results: their registry, provenance digests, freshness check and recomputation.

A *stored result* is a file of the repository (``data/results/*``,
``book/_generated/findings.md``) written by a registered *study*: a callable
``producer(**params)`` that returns the file's content (or, for a study with several
files, ``{path: content}``). Registering one is an entry of :data:`rinslib.stored.STUDIES`::

    dict(name="design_spaces", producer="rinslib.studies.design:design_spaces",
         params={"objective": "lat_m"}),

stores ``data/results/design_spaces.json``; ``make results`` (``python -m rinslib.store``)
recomputes every study whose digest is stale, a chapter reads it with
``load("design_spaces")``, and ``tests/test_freshness.py`` fails while it is stale. A
producer given as ``"path/to/script.py:function"`` is loaded from that file of the
repository. A producer that takes ``executor=`` receives the executor of ``make results``
(local processes, or a Dask cluster's) and spreads its own tasks over it; the others run
as one task each on that executor.

**Digest** (:meth:`Store.digest`): sha256 over the *code* (every module of the study's
sources, default the producer's module, and every ``rinslib`` module they import at the top
or inside functions, transitively; each hashed on its syntax tree without docstrings, so
that a docstring or comment edit keeps a result fresh and any change of code stales it),
the *catalogue* (the CSV files of ``data_dir() / "schemes"``), the sensor *presets*
(:data:`rinslib.sensors.PRESETS`), the *params* and the content of the stored files
the study reads (*inputs*); the store's own modules (``rinslib.store``, ``rinslib.stored``)
are not followed. Machine, versions, commit and date are recorded, not digested.
All digests live in the manifest ``data/results/provenance.json`` (one entry per file, with
the parts of its digest, to say what changed, and the sha256 of its content: a file edited
by hand is stale); every file keeps its own format. A JSON result holds numpy arrays as
``{"__ndarray__": dtype, "shape", "data": flat list}`` with floats written by ``repr``, so
that :func:`load` returns them bit for bit; non-finite numbers are refused, naming the key.

A chapter reads a stored study back through the one loader :func:`load_study`: the stored
payload when it is fresh, else one :class:`StaleResultError` line naming the study and
``make results ONLY=<name>`` (computed here only when the caller says
``compute_if_stale=True``, which no chapter does); :func:`same_inputs` refuses a record
computed for other inputs than the reader's, and :func:`compare` is the one comparison of a
live spot check with the stored values. They live here because no digest follows this module:
a producer's module (which holds its chapter's reader and spot check) imports them without
their code entering its digest, and a change to them stales no stored result.
Details: CONTRIBUTING.md, "Stored results".
"""
from __future__ import annotations

import argparse
import ast
import contextlib
import datetime
import fnmatch
import hashlib
import importlib
import importlib.util
import inspect
import io
import json
import os
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np

from .catalogue import data_dir
from .stored import STUDIES

__all__ = ["ROOT", "Study", "Store", "StaleResultError", "REGISTRY", "register", "save", "load",
           "stale", "stored_files", "run", "encode", "decode", "serialize", "cli_json", "cli_text",
           "load_study", "same_inputs", "SPOT_RTOL", "relative_difference", "compare"]

ROOT = Path(__file__).resolve().parent.parent
"""The repository (stored paths are relative to it)."""
_PACKAGE = Path(__file__).resolve().parent
_MANIFEST = "data/results/provenance.json"
"""The manifest of digests, relative to the store's root."""
_TEXT_SUFFIXES = (".md", ".txt", ".svg")


class StaleResultError(RuntimeError):
    """A stored result that is absent or whose digest is not the current one."""


@dataclass(frozen=True)
class Study:
    """A registered study: what produces its stored files and how to regenerate them."""

    name: str
    producer: str
    params: dict = field(default_factory=dict)
    outputs: tuple = ()
    command: str = ""
    sources: tuple = ()
    inputs: tuple = ()
    note: str = ""

    @property
    def regenerate(self) -> str:
        """The command that recomputes this study."""
        return f"make results ONLY={self.name}"


# -- the digest -------------------------------------------------------------------------------
def _sha(data: bytes, n: int = 64) -> str:
    return hashlib.sha256(data).hexdigest()[:n]


def _canonical_json(obj) -> bytes:
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), allow_nan=False).encode()


def _text_bytes(path: Path) -> bytes:
    return path.read_bytes().replace(b"\r\n", b"\n")


def _dump(node) -> str:
    """A canonical dump of a syntax tree: no docstrings or bare strings, no empty fields."""
    if isinstance(node, ast.AST):
        parts = []
        for name in node._fields:
            value = getattr(node, name, None)
            if isinstance(value, list):
                value = [v for v in value if not (isinstance(v, ast.Expr) and isinstance(
                    v.value, ast.Constant) and isinstance(v.value.value, str))]
            if value is None or value == []:
                continue
            parts.append(f"{name}={_dump(value)}")
        return f"{type(node).__name__}({','.join(parts)})"
    if isinstance(node, list):
        return "[" + ",".join(_dump(v) for v in node) + "]"
    return repr(node)


def _rinslib_file(name: str) -> Path | None:
    """The source file of module ``rinslib...`` (None if there is none)."""
    base = _PACKAGE.joinpath(*name.split(".")[1:])
    for path in (base.with_suffix(".py"), base / "__init__.py"):
        if path.is_file() and path.name != "rinslib.py":
            return path
    return None


_MACHINERY = frozenset({"rinslib.store", "rinslib.stored", "rinslib.docparams"})
"""Modules that never compute a study, left out of every code digest. The store itself: a
study that reads stored results imports it, but its code and registry do not compute the
study (each study's own entry enters its digest as its params), so adding a study to the
registry leaves the others fresh. And :mod:`rinslib.docparams`, which only writes docstrings
(themselves dropped by the canonical dump), so rewording a shared parameter leaves every
result fresh."""


def _is_rinslib(name: str) -> bool:
    return name == "rinslib" or name.startswith("rinslib.")


def _imported(tree, package: str) -> set:
    """The rinslib modules a module's import statements name (``package``: for relative ones)."""
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = package.split(".") if package else []
            if node.level and node.level - 1 >= len(base):
                continue
            base = base[:len(base) - node.level + 1] if node.level else []
            target = ".".join(base + ([node.module] if node.module else []))
            subs = [f"{target}.{a.name}" for a in node.names
                    if _is_rinslib(target) and _rinslib_file(f"{target}.{a.name}")]
            names = subs if len(subs) == len(node.names) else [target, *subs]
        else:
            continue
        for n in filter(_is_rinslib, names):
            while n != "rinslib" and _rinslib_file(n) is None:
                n = n.rpartition(".")[0]
            if n not in _MACHINERY:
                out.add(n)
    return out


@lru_cache(maxsize=None)
def _parsed(text: bytes, package: str) -> tuple:
    """(hash of the canonical tree, rinslib modules imported) of one module's source."""
    tree = ast.parse(text)
    return _sha(_dump(tree).encode(), 16), frozenset(_imported(tree, package))


class Store:
    """Stored results under ``root``, registered in ``studies`` (name -> :class:`Study`)."""

    def __init__(self, root=ROOT, studies=None):
        self.root = Path(root)
        self.studies = REGISTRY if studies is None else studies

    # -- registry ---------------------------------------------------------------------------
    def study(self, name: str) -> Study:
        """The study ``name`` (ValueError naming the known ones otherwise)."""
        if name not in self.studies:
            raise ValueError(f"no stored study {name!r}; known: {', '.join(self.studies)}")
        return self.studies[name]

    def files(self) -> list:
        """Every registered stored file (paths relative to the root)."""
        return [p for s in self.studies.values() for p in s.outputs]

    def owner(self, path: str) -> Study:
        """The study that writes ``path``."""
        for s in self.studies.values():
            if path in s.outputs:
                return s
        raise ValueError(f"{path} is not a registered stored result")

    def _locate(self, source: str) -> tuple:
        """(file, package for relative imports) of a module name or a root-relative path."""
        if source.endswith(".py"):
            return self.root / source, ""
        if _is_rinslib(source):
            path = _rinslib_file(source)
        else:
            spec = importlib.util.find_spec(source)
            path = Path(spec.origin) if spec is not None and spec.origin else None
        if path is None or not path.is_file():
            raise ValueError(f"no source file for module {source!r}")
        return path, source if path.name == "__init__.py" else source.rpartition(".")[0]

    def code(self, sources) -> dict:
        """Hash of each module in the closure of ``sources`` under rinslib imports."""
        todo, seen = list(sources), {}
        while todo:
            key = todo.pop()
            if key in seen:
                continue
            path, package = self._locate(key)
            seen[key], imports = _parsed(path.read_bytes(), package)
            todo.extend(imports)
        return dict(sorted(seen.items()))

    def digest(self, name: str, params=None) -> tuple:
        """(digest, parts) of study ``name`` as the code, data and its inputs are now."""
        s = self.study(name)
        from .sensors import PRESETS

        folder = data_dir() / "schemes"
        cat = hashlib.sha256()
        for p in sorted(folder.glob("*.csv")):
            cat.update(p.name.encode() + b"\0" + _text_bytes(p) + b"\0")
        inputs = {p: (_sha(_text_bytes(self.root / p)) if (self.root / p).is_file() else "absent")
                  for p in s.inputs}
        parts = {"producer": s.producer,
                 "code": self.code(s.sources or (s.producer.partition(":")[0],)),
                 "catalogue": cat.hexdigest()[:16], "presets": _sha(_canonical_json(PRESETS), 16),
                 "params": _sha(_canonical_json(s.params if params is None else params), 16),
                 "inputs": inputs}
        return _sha(_canonical_json(parts)), parts

    # -- freshness ----------------------------------------------------------------------------
    def manifest(self) -> dict:
        """The manifest's entries, by stored path (empty when absent or of an older format)."""
        path = self.root / _MANIFEST
        try:
            files = json.loads(path.read_text(encoding="utf-8")).get("files")
        except (OSError, ValueError):
            return {}
        return files if isinstance(files, dict) else {}

    def stale(self, path: str, entries=None, now=None) -> list:
        """Why stored file ``path`` is stale (empty when fresh; absent is stale)."""
        s = self.owner(path)
        if not (self.root / path).is_file():
            return ["the file does not exist"]
        entry = (self.manifest() if entries is None else entries).get(path)
        if not entry or "digest" not in entry:
            return [f"no digest recorded in {_MANIFEST}"]
        why = []
        if entry.get("sha256") != _sha(_text_bytes(self.root / path)):
            why.append("the file was changed after its digest was recorded")
        digest, parts = now or self.digest(s.name)
        if digest != entry["digest"]:
            old = entry.get("parts", {})
            code, was = parts["code"], old.get("code", {})
            changed = sorted(m for m in code.keys() | was.keys() if code.get(m) != was.get(m))
            if changed:
                why.append("code changed: " + ", ".join(changed))
            for key in ("producer", "catalogue", "presets", "params"):
                if parts[key] != old.get(key):
                    why.append(f"{key} changed" + (f" (stored {entry.get('params')}, registered "
                                                   f"{s.params})" if key == "params" else ""))
            why += [f"input {p} changed" for p, h in parts["inputs"].items()
                    if old.get("inputs", {}).get(p) != h]
            why = why or ["digest differs"]
        return why

    def stale_studies(self, names=None) -> list:
        """The studies (of ``names``, default all) with at least one stale file."""
        entries = self.manifest()
        out = []
        for n in names or list(self.studies):
            now = self.digest(n)
            if any(self.stale(p, entries, now) for p in self.study(n).outputs):
                out.append(n)
        return out

    # -- writing and reading ------------------------------------------------------------------
    def _split(self, s: Study, result) -> dict:
        if len(s.outputs) == 1:
            return {s.outputs[0]: result}
        if not isinstance(result, dict) or set(result) != set(s.outputs):
            raise ValueError(f"study {s.name!r} must return {{path: content}} for "
                             f"{', '.join(s.outputs)}")
        return result

    def _write(self, s: Study, result, digest_parts, params) -> list:
        """Write the files of study ``s`` and their manifest entries."""
        outputs = {p: serialize(p, obj) for p, obj in self._split(s, result).items()}
        digest, parts = digest_parts
        entries = self.manifest()
        info = _environment()
        for p, text in outputs.items():
            _atomic_write(self.root / p, text)
            entries[p] = {"study": s.name, "producer": s.producer, "params": params,
                          "command": s.command, "regenerate": s.regenerate, "note": s.note,
                          "digest": digest, "parts": parts,
                          "sha256": _sha(text.encode("utf-8").replace(b"\r\n", b"\n")), **info}
        doc = {"about": "Provenance digests of the stored results (rinslib.store; see "
                        "CONTRIBUTING.md, 'Stored results').", "format": 2,
               "files": dict(sorted(entries.items()))}
        _atomic_write(self.root / _MANIFEST, json.dumps(doc, indent=1) + "\n")
        return [self.root / p for p in outputs]

    def save(self, name: str, result, params=None) -> list:
        """Store ``result`` of study ``name`` computed with ``params`` (default the
        registered ones); returns the paths written. A result saved with other parameters
        than the registered ones is stale."""
        s = self.study(name)
        params = s.params if params is None else params
        return self._write(s, result, self.digest(name, params), params)

    def load(self, name: str, check: bool = True):
        """The stored result of study ``name`` (``{path: content}`` for several files);
        ``check``: raise :class:`StaleResultError` (naming the file and the command that
        regenerates it) when a file is absent or stale."""
        s = self.study(name)
        if check:
            entries, now = self.manifest(), self.digest(name)
            for p in s.outputs:
                why = self.stale(p, entries, now)
                if why:
                    raise StaleResultError(f"{p} is stale ({'; '.join(why)}): regenerate it "
                                           f"with {s.regenerate}")
        out = {p: _deserialize(p, (self.root / p).read_text(encoding="utf-8"))
               for p in s.outputs}
        return out[s.outputs[0]] if len(out) == 1 else out

    def compute(self, name: str, executor=None):
        """The result of study ``name`` computed here, not stored (``{path: content}``)."""
        s = self.study(name)
        return self._split(s, _produce(str(self.root), s.producer, s.params, executor))

    # -- recomputation ------------------------------------------------------------------------
    def run(self, names=None, everything: bool = False, executor=None, log=None) -> list:
        """Recompute the stale studies of ``names`` (default all; ``everything``: also the
        fresh ones) on ``executor`` (default local processes) and store them, a study after
        those whose files it reads. Returns the names recomputed; raises RuntimeError
        naming the studies that failed (the others are stored)."""
        log = log or (lambda line: print(line, file=sys.stderr, flush=True))
        names = list(names or self.studies)
        pending = names if everything else self.stale_studies(names)
        writers = {p: n for n in pending for p in self.study(n).outputs}
        total, done, failed, t0 = len(pending), [], [], time.perf_counter()
        own = executor is None and bool(pending)
        executor = ProcessPoolExecutor(os.cpu_count() or 1) if own else executor

        def finish(n, dig, get):
            try:
                result, there = get()
                if there not in (None, dig[0]):
                    raise RuntimeError("the worker's code or data differ from this checkout")
                self._write(self.study(n), result, dig, self.study(n).params)
                done.append(n)
                log(f"[{len(done) + len(failed)}/{total}] {n}: stored "
                    f"({time.perf_counter() - t0:.0f} s)")
            except Exception as exc:  # noqa: BLE001 - reported; the others go on
                failed.append(n)
                log(f"{n}: failed ({type(exc).__name__}: {str(exc)[:300]})")

        try:
            while pending:
                blocked = {n for n in pending for p in self.study(n).inputs
                           if writers.get(p) in pending or writers.get(p) in failed}
                wave = [n for n in pending if n not in blocked]
                for n in [n for n in blocked if any(writers.get(p) in failed
                                                    for p in self.study(n).inputs)]:
                    failed.append(n)
                    log(f"{n}: not run (a study it reads failed)")
                if not wave and pending == [n for n in pending if n not in failed]:
                    raise ValueError(f"stored studies read each other: {', '.join(pending)}")
                pending = [n for n in pending if n not in wave and n not in failed]
                futures, root = {}, str(self.root)
                for n in wave:  # one task each, or in here for those that spread their own
                    s = self.study(n)
                    if not (s.inputs or _takes_executor(root, s.producer)):
                        futures[executor.submit(_task, root, s)] = (n, self.digest(n))
                for n in wave:
                    s = self.study(n)
                    if n not in (v[0] for v in futures.values()):
                        finish(n, self.digest(n),
                               lambda: (_produce(root, s.producer, s.params, executor), None))
                while futures:
                    finished, _ = wait(futures, return_when=FIRST_COMPLETED)
                    for fut in finished:
                        finish(*futures.pop(fut), fut.result)
        finally:
            if own:
                executor.shutdown(wait=False, cancel_futures=True)
        if failed:
            raise RuntimeError(f"{len(failed)} stored stud{'y' if len(failed) == 1 else 'ies'} "
                               f"failed: {', '.join(failed)}")
        return done


# -- producers and tasks ----------------------------------------------------------------------
def _callable(root: str, producer: str):
    """The function of ``"module:function"`` or ``"path/script.py:function"``."""
    where, _, func = producer.partition(":")
    if where.endswith(".py"):
        path = Path(root) / where
        name = f"_rinslib_study_{_sha(str(path).encode(), 8)}"
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
    else:
        module = importlib.import_module(where)
    return getattr(module, func)


def _takes_executor(root: str, producer: str) -> bool:
    try:
        return "executor" in inspect.signature(_callable(root, producer)).parameters
    except Exception:  # noqa: BLE001 - the task will fail and say why
        return False


def _produce(root: str, producer: str, params: dict, executor=None):
    """Run a producer (with ``executor`` when it takes one)."""
    fn = _callable(root, producer)
    extra = {"executor": executor} if "executor" in inspect.signature(fn).parameters else {}
    return fn(**params, **extra)


def _task(root: str, study: Study) -> tuple:
    """One study as a task: (result, the digest of its code and data where it ran)."""
    digest = Store(root, {study.name: study}).digest(study.name)[0]
    return _produce(root, study.producer, study.params), digest


_CLI_LOCK = threading.Lock()


def _run_cli(argv: list) -> str:
    """Run ``python -m rinslib ARGV`` in this process; its standard output."""
    cli = importlib.import_module("rinslib.cli")
    out, err = io.StringIO(), io.StringIO()
    with _CLI_LOCK, contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = cli.main(list(argv))  # one at a time: the streams are the process's
    if code != 0:
        raise RuntimeError(f"python -m rinslib {' '.join(argv)}: exit {code}: "
                           f"{err.getvalue().strip()[-500:]}")
    return out.getvalue()


def cli_json(argv: list) -> dict:
    """The JSON that ``python -m rinslib ARGV`` prints, with the provenance status of its
    ``--scheme`` added when the command does not print one."""
    obj = json.loads(_run_cli(argv))
    if "--scheme" in argv and "status" not in obj:
        from .catalogue import get_scheme
        obj["status"] = get_scheme(argv[argv.index("--scheme") + 1]).status
    return obj


def cli_text(argv: list) -> str:
    """The file that ``python -m rinslib ARGV`` writes where ARGV says ``{out}``."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "out"
        _run_cli([str(out) if a == "{out}" else a for a in argv])
        return out.read_text(encoding="utf-8")


# -- format -----------------------------------------------------------------------------------
def encode(obj, where: str = "result"):
    """``obj`` as plain JSON values (numpy arrays tagged); ValueError naming a non-finite
    number's key, TypeError an unsupported type's."""
    if isinstance(obj, np.ndarray):
        if obj.dtype.kind not in "biuf":
            raise TypeError(f"{where}: arrays of dtype {obj.dtype} cannot be stored")
        if obj.dtype.kind == "f" and not np.isfinite(obj).all():
            raise ValueError(f"{where}: non-finite values cannot be stored")
        return {"__ndarray__": obj.dtype.name, "shape": list(obj.shape),
                "data": obj.ravel().tolist()}
    if isinstance(obj, dict):
        bad = [k for k in obj if not isinstance(k, str)]
        if bad:
            raise TypeError(f"{where}: keys must be strings, got {bad[0]!r}")
        return {k: encode(v, f"{where}.{k}") for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [encode(v, f"{where}[{i}]") for i, v in enumerate(obj)]
    if obj is None or isinstance(obj, (bool, str, np.bool_)):
        return bool(obj) if isinstance(obj, np.bool_) else obj
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        if not np.isfinite(obj):
            raise ValueError(f"{where}: non-finite value {obj} cannot be stored")
        return float(obj)
    raise TypeError(f"{where}: {type(obj).__name__} cannot be stored")


def decode(obj):
    """The inverse of :func:`encode` (arrays restored with their dtype and shape)."""
    if isinstance(obj, dict):
        if set(obj) == {"__ndarray__", "shape", "data"}:
            return np.asarray(obj["data"], dtype=obj["__ndarray__"]).reshape(obj["shape"])
        return {k: decode(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [decode(v) for v in obj]
    return obj


def serialize(path: str, obj) -> str:
    """The text of stored file ``path`` holding ``obj``."""
    if path.endswith(_TEXT_SUFFIXES):
        if not isinstance(obj, str):
            raise TypeError(f"{path}: a text result must be a str, got {type(obj).__name__}")
        return obj
    return json.dumps(encode(obj, path), indent=1, allow_nan=False) + "\n"


def _deserialize(path: str, text: str):
    """The content of stored file ``path`` from its text."""
    return text if path.endswith(_TEXT_SUFFIXES) else decode(json.loads(text))


def _atomic_write(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(text, encoding="utf-8", newline="\n")
    os.replace(tmp, path)


def _environment() -> dict:
    """Where and with what a result was computed (recorded, not digested)."""
    import platform

    commit = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True,
                            cwd=ROOT).stdout.strip()
    return {"git_commit": commit or "unknown",
            "date_utc": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
            "rinslib": importlib.import_module("rinslib").__version__,
            "python": platform.python_version(),
            "numpy": np.__version__, "machine": platform.machine()}


# -- reading a stored study back -----------------------------------------------------------------
def load_study(name: str, *, compute_if_stale: bool = False, store=None) -> tuple:
    """A stored study read back: its payload when the stored files are fresh.

    Parameters
    ----------
    name : str
        The study (an entry of :data:`rinslib.stored.STUDIES`).
    compute_if_stale : bool
        When the stored files are absent or stale, compute the study here with its registered
        producer and parameters (the content ``make results`` would store, in its stored
        form) instead of raising.
        No chapter does: a chapter reads the store or says why it cannot.
    store : rinslib.store.Store, optional
        The store (default :data:`DEFAULT`, the repository's).

    Returns
    -------
    tuple
        ``(payload, source)``: what :meth:`Store.load` returns (arrays bit for bit;
        ``{path: content}`` for a study of several files) and ``"stored"``, or ``"computed"``
        when computed here.

    Raises
    ------
    StaleResultError
        One line naming the study, why its file is stale (absent, code or data changed) and
        ``make results ONLY=<name>``, unless ``compute_if_stale``.
    ValueError
        If no study ``name`` is registered.
    """
    store = store or DEFAULT
    try:
        return store.load(name), "stored"
    except StaleResultError as exc:
        if not compute_if_stale:
            raise StaleResultError(f"stored study {name!r}: {exc}") from None
    # in the stored form (what load would return once stored: JSON lists, arrays restored)
    out = {p: _deserialize(p, serialize(p, obj)) for p, obj in store.compute(name).items()}
    return (next(iter(out.values())) if len(out) == 1 else out), "computed"


def same_inputs(name: str, stored, given, what: str) -> None:
    """Refuse a stored record computed for other inputs than the reader's.

    Parameters
    ----------
    name : str
        The study.
    stored, given
        The inputs the record holds and those the reader gives, compared as JSON
        (:func:`encode`: arrays by dtype, shape and every value).
    what : str
        What the inputs are, for the message (e.g. ``"schemes or cycles"``).

    Raises
    ------
    ValueError
        One line naming the study, ``what`` and ``make results ONLY=<name>``.
    """
    if json.dumps(encode(stored), sort_keys=True) != json.dumps(encode(given), sort_keys=True):
        raise ValueError(f"stored study {name!r} was computed for other {what} than the "
                         f"given ones: regenerate it with make results ONLY={name}")


# -- the spot check: live values against the stored ones -----------------------------------------
SPOT_RTOL = 1e-9
"""Largest relative difference between a stored value and its live recomputation that counts
as agreement (the rounding of another CPU or BLAS kernel is about 1e-15)."""


def relative_difference(stored, live) -> float:
    """Largest ``|stored - live| / max(|stored|, |live|)`` over the elements (0 where both are
    0 or both NaN; infinity where one is NaN or the shapes differ)."""
    a, b = np.asarray(stored, dtype=float), np.asarray(live, dtype=float)
    if a.shape != b.shape:
        return float("inf")
    nan_a, nan_b = np.isnan(a), np.isnan(b)
    if np.any(nan_a != nan_b):
        return float("inf")
    a, b = a[~nan_a], b[~nan_a]
    scale = np.maximum(np.abs(a), np.abs(b))
    rel = np.where(scale > 0, np.abs(a - b) / np.where(scale > 0, scale, 1.0), 0.0)
    return float(rel.max()) if rel.size else 0.0


def compare(pairs, subject: str, mismatched: int = 0, **details) -> dict:
    """The spot check of a stored study: its values against their live recomputation.

    Parameters
    ----------
    pairs : iterable of (stored, live)
        Array-likes of equal shape, one pair per recomputed quantity.
    subject : str
        What was recomputed, for the reader (e.g. ``"4 of the 250 stored runs (runs 1, 5,
        9, 30 of option2)"``).
    mismatched : int
        Discrete stored values (verdicts, periods, realisability) that differ from their live
        recomputation, counted by the caller.
    **details
        Further keys of the result (what was drawn, for the chapter's sentence).

    Returns
    -------
    dict
        ``subject``, ``largest`` (the largest :func:`relative_difference` over the pairs, 0
        without pairs), ``tolerance`` (:data:`SPOT_RTOL`), ``mismatched``, ``agree``
        (``largest <= tolerance`` and nothing mismatched) and ``details``.
    """
    largest = max((relative_difference(s, v) for s, v in pairs), default=0.0)
    return {"subject": subject, "largest": largest, "tolerance": SPOT_RTOL,
            "mismatched": int(mismatched),
            "agree": bool(largest <= SPOT_RTOL and mismatched == 0), **details}


# -- the registry -----------------------------------------------------------------------------
REGISTRY: dict = {}
"""Every stored result's study, by name."""


def register(name: str, producer: str, params=None, outputs=None, command: str = "",
             sources=(), inputs=(), note: str = "") -> Study:
    """Register a stored study (default file ``data/results/<name>.json``; see the module's
    docstring); returns it."""
    if name in REGISTRY:
        raise ValueError(f"stored study {name!r} is registered twice")
    params = dict(params or {})
    _canonical_json(params)  # parameters must be JSON
    s = Study(name, producer, params, tuple(outputs or (f"data/results/{name}.json",)),
              command or f"python -m rinslib.store --all --only {name}", tuple(sources),
              tuple(inputs), note)
    REGISTRY[name] = s
    return s


DEFAULT = Store()


def save(name: str, result, params=None) -> list:
    """:meth:`Store.save` on the repository's store."""
    return DEFAULT.save(name, result, params)


def load(name: str, check: bool = True):
    """:meth:`Store.load` on the repository's store."""
    return DEFAULT.load(name, check)


def stale(path: str) -> list:
    """:meth:`Store.stale` on the repository's store: why ``path`` is stale (empty: fresh)."""
    return DEFAULT.stale(path)


def stored_files() -> list:
    """Every registered stored file of the repository."""
    return DEFAULT.files()


def run(names=None, everything: bool = False, executor=None) -> list:
    """:meth:`Store.run` on the repository's store."""
    return DEFAULT.run(names, everything, executor)


for _spec in STUDIES:
    register(**_spec)


# -- python -m rinslib.store ------------------------------------------------------------------
def _executor(scheduler: str | None, workers: int | None):
    """(executor, closer): a Dask cluster's when ``scheduler`` is given, else local processes."""
    if not scheduler:
        ex = ProcessPoolExecutor(max_workers=workers or os.cpu_count() or 1)
        return ex, lambda: ex.shutdown(wait=False, cancel_futures=True)
    from distributed import Client

    client = Client(scheduler, timeout="20s")
    return client.get_executor(), client.close


def main(argv=None, store: Store | None = None) -> int:
    """``python -m rinslib.store``: recompute the stale stored results (exit 0), list them
    (``--list``), or say which failed (exit 1); bad input is one line, exit 2."""
    store = store or DEFAULT
    p = argparse.ArgumentParser(prog="python -m rinslib.store",
                                description="recompute the stored results whose digest is stale")
    p.add_argument("--all", action="store_true", help="recompute every selected study")
    p.add_argument("--only", action="append", default=[], metavar="NAME",
                   help="only this study (a name or a glob such as 'simulate_*'; repeatable)")
    p.add_argument("--list", action="store_true", help="list the stored files, fresh or stale")
    p.add_argument("--scheduler", metavar="ADDRESS", default=os.environ.get(
        "DASK_SCHEDULER_ADDRESS") or None, help="a Dask scheduler (default: "
        "$DASK_SCHEDULER_ADDRESS; without either: local processes)")
    p.add_argument("--workers", type=int, help="local worker processes (default: CPU count)")
    opts = p.parse_args(argv)
    names = []
    for pattern in opts.only:
        hit = [n for n in store.studies if fnmatch.fnmatchcase(n, pattern)]
        if not hit:
            print(f"error: --only {pattern}: no such stored study (see --list)", file=sys.stderr)
            return 2
        names += [n for n in hit if n not in names]
    if opts.workers is not None and opts.workers < 1:
        print(f"error: --workers must be at least 1, got {opts.workers}", file=sys.stderr)
        return 2
    if opts.list:
        entries = store.manifest()
        try:
            for n in names or store.studies:
                s, now = store.study(n), store.digest(n)
                for path in s.outputs:
                    why = store.stale(path, entries, now)
                    print(f"{path}: {'stale (' + '; '.join(why) + ')' if why else 'fresh'}; "
                          f"{s.regenerate}", flush=True)
        except BrokenPipeError:  # the reader left (``| head``)
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    todo = list(names or store.studies) if opts.all else store.stale_studies(names or None)
    if not todo:
        print("every selected stored result is fresh", file=sys.stderr)
        return 0
    try:
        executor, close = _executor(opts.scheduler, opts.workers)
    except Exception as exc:  # noqa: BLE001 - an address the user gave
        where = "--scheduler" if "--scheduler" in (argv or sys.argv) else "DASK_SCHEDULER_ADDRESS"
        print(f"error: {where} {opts.scheduler}: cannot connect ({type(exc).__name__}: "
              f"{str(exc)[:200]})", file=sys.stderr)
        return 2
    try:
        store.run(todo, everything=True, executor=executor)
    except RuntimeError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    finally:
        close()
    return 0


if __name__ == "__main__":  # run the package's module, so that tasks pickle as rinslib.store
    from rinslib.store import main as _main

    raise SystemExit(_main())

"""Named plugins, one mechanism for every kind.

A :class:`Registry` maps a name to an :class:`Entry`: what to load (an object,
or ``"module:attr"`` imported only when it is used), a one-line description,
where it came from, and optionally the pydantic model of its parameters.

luxogp's own plugins are listed, as data, in :mod:`luxogp.plugins`.  Other
packages register through the entry-point group ``luxogp.plugins``: each entry
point names a function of no arguments that calls ``register`` on the
registries it fills, for example in the plugin's ``pyproject.toml``::

    [project.entry-points."luxogp.plugins"]
    my_lamp_tasks = "my_lamp_tasks:register"

The group is read the first time a name is looked up that no registry knows,
or a kind is listed: never on ``import luxogp`` (Gymnasium removed its
import-time plugin loading for the start-up cost and surprises it brought).
"""

from __future__ import annotations

import difflib
import importlib
import importlib.metadata
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import Any

from luxogp.errors import LuxoError

#: the entry-point group third-party packages register through
GROUP = "luxogp.plugins"
BUILTIN = "luxogp"


def did_you_mean(name: object, known) -> str:
    """``"; did you mean 'x'?"`` for the known name closest to ``name``, or "" if none is close."""
    close = difflib.get_close_matches(str(name), list(known), n=1)
    return f"; did you mean '{close[0]}'?" if close else ""


class RegistryError(LuxoError):
    """An unknown name, a clash of names, or a plugin that cannot be loaded."""


@dataclass(frozen=True)
class Entry:
    """One registered plugin."""

    kind: str  # what it is, in a message: "task", "selection method", ...
    name: str
    target: Any  # the object, or "module:attr"
    description: str
    origin: str  # "luxogp" for the built-ins, else the distribution that registered it
    params: Any = None  # a pydantic model of the plugin's own config parameters, if it has any
    base: str | None = None  # "module:attr" of the class every plugin of this kind subclasses (its contract)
    instances: bool = False  # its plugins are instances of ``base`` (a GP function), not subclasses

    def load(self) -> Any:
        """The plugin object (importing its module on first use), checked against its kind's contract."""
        if not isinstance(self.target, str):
            obj = self.target
        else:
            try:
                obj = _resolve(self.target)
            except (ImportError, AttributeError) as exc:
                raise RegistryError(f"{self.kind} '{self.name}' ({self.origin}) cannot be loaded from "
                                    f"{self.target}: {exc}") from None
        if self.base is not None:
            base = _resolve(self.base)
            ok = isinstance(obj, base) if self.instances else isinstance(obj, type) and issubclass(obj, base)
            if not ok:
                shown = self.target if isinstance(self.target, str) else repr(obj)
                raise RegistryError(f"{self.kind} '{self.name}' ({self.origin}): {shown} is not "
                                    f"{'an instance' if self.instances else 'a subclass'} of "
                                    f"{base.__module__.rsplit('.', 1)[0]}.{base.__name__} (its contract: "
                                    f"docs/plugins.md)")
        return obj

    def params_model(self) -> Any:
        """The pydantic model of the plugin's own parameters: ``params=`` at registration (a model or
        ``"module:attr"``), else the plugin object's ``Params`` attribute (a task class's, a selection
        function's...), else None: it takes none."""
        if self.params is not None:
            return _resolve(self.params) if isinstance(self.params, str) else self.params
        return getattr(self.load(), "Params", None)


def _resolve(target: str) -> Any:
    """The object a ``"module:attr"`` string names."""
    module, _, attr = target.partition(":")
    obj = importlib.import_module(module)
    for part in attr.split(".") if attr else ():
        obj = getattr(obj, part)
    return obj


class Registry:
    """The plugins of one kind, by name."""

    def __init__(self, kind: str, singular: str, base: str | None = None, instances: bool = False) -> None:
        self.kind, self.singular, self.base, self.instances = kind, singular, base, instances
        self._entries: dict[str, Entry] = {}

    def register(self, name: str, target: Any, description: str = "", *, params: Any = None) -> Entry:
        """Add a plugin; the same name from two origins is an error, not a silent override."""
        if not isinstance(name, str) or not name or name != name.strip():
            raise RegistryError(f"a {self.singular} name must be a non-empty string without spaces at the ends, "
                                f"got {name!r}")
        origin = _origin
        old = self._entries.get(name)
        if old is not None and (old.origin, old.target) != (origin, target):
            raise RegistryError(f"{self.singular} '{name}' is registered twice: by {old.origin} and by {origin}")
        entry = Entry(self.singular, name, target, description.strip().splitlines()[0] if description.strip() else "",
                      origin, params, self.base, self.instances)
        self._entries[name] = entry
        return entry

    def entry(self, name: str) -> Entry:
        """The entry called ``name``; unknown is one line listing the known ones, with a did-you-mean."""
        _builtins()
        if name not in self._entries:
            load_plugins()
        if name not in self._entries:
            raise RegistryError(self.unknown(name))
        return self._entries[name]

    def get(self, name: str) -> Any:
        """The plugin object called ``name``."""
        return self.entry(name).load()

    def check(self, name: str) -> str:
        """``name`` if it is known; a ``ValueError`` (for pydantic validators) if not."""
        try:
            self.entry(name)
        except RegistryError as exc:
            raise ValueError(exc.message) from None
        return name

    def unknown(self, name: str) -> str:
        _builtins()
        known = sorted(self._entries)
        return f"unknown {self.singular} {name!r} (known: {', '.join(known) or 'none'}){did_you_mean(name, known)}"

    def names(self) -> list[str]:
        _builtins()
        load_plugins()
        return sorted(self._entries)

    def builtin_entries(self) -> list[Entry]:
        """luxogp's own entries, without reading the entry points."""
        _builtins()
        return [self._entries[n] for n in sorted(self._entries) if self._entries[n].origin == BUILTIN]

    def entries(self) -> list[Entry]:
        _builtins()
        load_plugins()
        return [self._entries[n] for n in sorted(self._entries)]

    def __contains__(self, name: object) -> bool:
        _builtins()
        if name not in self._entries:
            load_plugins()
        return name in self._entries

    def __iter__(self) -> Iterator[str]:
        return iter(self.names())

    def unregister(self, name: str) -> None:
        """Remove a plugin (for tests that register throw-away ones)."""
        self._entries.pop(name, None)


characters = Registry("characters", "character")
tasks = Registry("tasks", "task", base="luxogp.tasks.base:Task")  # luxogp.tasks.Task is the contract
terms = Registry("terms", "style term", base="luxogp.tasks.base:TermSet")  # terms any task can take
selections = Registry("selections", "selection method")
phases = Registry("phases", "phase function")
samplers = Registry("samplers", "case sampler")
backends = Registry("backends", "physics backend", base="luxogp.sim.backend:World")  # luxogp.sim.World
exporters = Registry("exporters", "exporter")
#: the evaluation engines (parallel.engine): ``(spec, workers, parallel) -> Evaluator`` factories
engines = Registry("engines", "evaluation engine")
#: the functions a GP tree may use (gp.functions), each a luxogp.gp.primitives.Function
functions = Registry("functions", "GP function", base="luxogp.gp.primitives:Function", instances=True)

#: every kind, by the name ``luxogp list`` takes
REGISTRIES: dict[str, Registry] = {r.kind: r for r in (characters, tasks, terms, selections, phases, samplers,
                                                        backends, exporters, functions, engines)}

_origin = BUILTIN
_loaded = False
_loading = False
_have_builtins = False


def _builtins() -> None:
    """Register luxogp's own plugins (:data:`luxogp.plugins.BUILTINS`) on first use."""
    global _have_builtins
    if not _have_builtins:
        _have_builtins = True
        from luxogp.plugins import BUILTINS

        with registering_as(BUILTIN):
            for kind, name, target, description in BUILTINS:
                REGISTRIES[kind].register(name, target, description)


@contextmanager
def registering_as(origin: str) -> Iterator[None]:
    """Attribute the registrations made inside to ``origin``."""
    global _origin
    before, _origin = _origin, origin
    try:
        yield
    finally:
        _origin = before


def load_plugins(force: bool = False) -> None:
    """Call every ``luxogp.plugins`` entry point once (again with ``force``, as after installing one).

    A plugin that cannot be imported or fails to register is one line (:class:`RegistryError`, the first
    such plugin's), raised each time the plugins are needed, except inside :func:`tolerating`; the plugins
    that work are registered either way, and luxogp's own names never read the entry points.
    """
    global _loaded, _loading
    if _loading:
        return
    if not _loaded or force:
        _loading = True
        _failures.clear()
        try:
            for ep in sorted(importlib.metadata.entry_points(group=GROUP), key=lambda ep: ep.name):
                failure = _load_plugin(ep)
                if failure:
                    _failures.append(failure)
            _loaded = True
        finally:
            _loading = False
    if _failures and not _tolerant:
        raise RegistryError(_failures[0])


def _load_plugin(ep) -> str | None:
    """Import and register one entry point; what went wrong, in one line, or None."""
    dist = ep.dist.name if ep.dist is not None else ep.value
    try:
        register: Callable[[], Any] = ep.load()
    except Exception as exc:  # noqa: BLE001 - any failure of a third-party import is one line
        return f"plugin '{ep.name}' of {dist} cannot be imported ({ep.value}): {type(exc).__name__}: {exc}"
    with registering_as(dist):
        try:
            register()
        except RegistryError as exc:
            return exc.message
        except Exception as exc:  # noqa: BLE001
            return f"plugin '{ep.name}' of {dist} failed to register: {type(exc).__name__}: {exc}"
    return None


_failures: list[str] = []  # the plugins that could not be loaded, one line each
_tolerant = False


@contextmanager
def tolerating() -> Iterator[list[str]]:
    """Inside, a broken plugin does not stop what works (``luxogp list`` shows the rest): the lines saying
    what is broken are yielded, filled in as the plugins are loaded."""
    global _tolerant
    before, _tolerant = _tolerant, True
    try:
        yield _failures
    finally:
        _tolerant = before


def registry(kind: str) -> Registry:
    """The registry of ``kind`` ('tasks', 'terms', ...); unknown kinds with a did-you-mean."""
    if kind not in REGISTRIES:
        raise RegistryError(f"unknown kind of plugin {kind!r} (known: {', '.join(REGISTRIES)})"
                            f"{did_you_mean(kind, REGISTRIES)}")
    return REGISTRIES[kind]


def task_terms() -> list[Entry]:
    """Every style term: those the registered tasks declare (``layout.terms``), and any registered apart."""
    found = {e.name: e for e in terms.entries()}
    declared: dict[str, list] = {}  # term -> the tasks that declare it, and its help
    for task in tasks.entries():
        cls = task.load()
        for term in cls.layout.terms:
            declared.setdefault(term, []).append((task, cls.TERMS_HELP.get(term, "")))
    for term, by in declared.items():
        if term not in found:
            first = by[0][0]
            help_text = next((h for _, h in by if h), "")
            text = f"{help_text} ({', '.join(t.name for t, _ in by)})".strip()
            found[term] = Entry(terms.singular, term, first.target, text, first.origin)
    return [found[n] for n in sorted(found)]


__all__ = ["GROUP", "REGISTRIES", "Entry", "Registry", "RegistryError", "backends", "characters", "did_you_mean",
           "exporters", "load_plugins", "phases", "registering_as", "registry", "samplers", "selections", "task_terms",
           "tasks", "terms"]

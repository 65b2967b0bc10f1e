"""Registries: one table per kind of component, keyed by the `type` named in a scenario.

    from cosim import registry
    registry.register("controller", "pid", "mypkg.pid:make_pid", section="pid", config=PIDConfig)

An entry names its factory lazily ("module:function", imported only when the component is built),
the config section it reads (`controller.pid` above) and that section's frozen dataclass. The
factory is called as `factory(section_config, context)` with a `cosim.interfaces.BuildContext`.
Registering a new type needs no edit of the scenario module.
"""

from __future__ import annotations

import difflib
import importlib
from dataclasses import dataclass
from typing import Any, Callable, Optional, Union

from .errors import FieldError

KINDS = ("controller", "perception", "sensor", "dynamics")


@dataclass(frozen=True)
class Entry:
    kind: str
    name: str
    factory: Union[str, Callable]
    section: Optional[str] = None  # the config key under the component's mapping (None: no config)
    config: Optional[type] = None  # frozen dataclass of that section
    doc: str = ""

    def create(self, config: Any, context: Any):
        factory = self.factory
        if isinstance(factory, str):
            module, _, attr = factory.partition(":")
            factory = getattr(importlib.import_module(module), attr)
        return factory(config, context)


_TABLES: dict[str, dict[str, Entry]] = {kind: {} for kind in KINDS}
_builtins_loaded = False


def register(kind: str, name: str, factory: Union[str, Callable], *, section: Optional[str] = None,
             config: Optional[type] = None, doc: str = "", replace: bool = False) -> Entry:
    if kind not in _TABLES:
        raise ValueError(f"unknown component kind {kind!r}; expected one of {', '.join(KINDS)}")
    table = _TABLES[kind]
    if name in table and not replace:
        raise ValueError(f"{kind} type {name!r} is already registered")
    if (section is None) != (config is None):
        raise ValueError("section and config go together")
    entry = Entry(kind, name, factory, section, config, doc)
    table[name] = entry
    return entry


def _load_builtins() -> None:
    global _builtins_loaded
    if not _builtins_loaded:
        _builtins_loaded = True
        from . import components  # noqa: F401  (registers the built-in types)


def names(kind: str) -> tuple[str, ...]:
    _load_builtins()
    return tuple(_TABLES[kind])


def entries(kind: str) -> tuple[Entry, ...]:
    _load_builtins()
    return tuple(_TABLES[kind].values())


def get(kind: str, name: str, field: str = "type") -> Entry:
    """The entry, or a FieldError naming the field, the valid types and the nearest one."""
    _load_builtins()
    table = _TABLES[kind]
    if name in table:
        return table[name]
    valid = ", ".join(repr(n) for n in table)
    close = difflib.get_close_matches(str(name), list(table), n=1, cutoff=0.5)
    hint = f"; did you mean {close[0]!r}?" if close else ""
    raise FieldError(field, f"unknown {kind} {name!r}{hint} (registered: {valid})")


def sections(kind: str) -> dict[str, type]:
    """Config section name -> dataclass, over every registered type of that kind."""
    return {e.section: e.config for e in entries(kind) if e.section is not None}

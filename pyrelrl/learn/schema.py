"""Strict configuration tables: TOML -> frozen dataclasses, and back to TOML.

A configuration section is a frozen dataclass whose annotations say what each key holds
(``int``, ``float``, ``str``, ``bool``, ``tuple[str, ...]``, ``dict[str, float]``, another
section, or any of these ``| None``). :func:`build` turns a decoded TOML table into it and
refuses unknown keys, wrong types and values outside a field's ``choices``/``min``/``max``
(given in ``field(metadata=...)``), with a :class:`~pyrelrl.errors.ConfigError` that names the
file, the dotted key and its line. :func:`to_toml` writes a section back so that
``build(to_table(x)) == x``.
"""

from __future__ import annotations

import dataclasses
import json
import math
import re
import types
import typing
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from pyrelrl.errors import ConfigError

T = TypeVar("T")

_HEADER = re.compile(r"^\s*\[\[?\s*([^\]]+?)\s*\]\]?\s*(#.*)?$")
_PART = r"""(?:[A-Za-z0-9_-]+|"[^"]*"|'[^']*')"""
_KEY = re.compile(rf"^\s*({_PART}(?:\s*\.\s*{_PART})*)\s*=")
_INLINE_KEY = re.compile(r"([A-Za-z0-9_-]+)\s*=")


def _split_key(text: str) -> tuple[str, ...]:
    return tuple(part.strip().strip("\"'") for part in text.split("."))


class Locator:
    """Line numbers of the dotted keys and table headers of a TOML text (1-based)."""

    def __init__(self, text: str = "") -> None:
        self.lines: dict[tuple[str, ...], int] = {}
        table: tuple[str, ...] = ()
        for no, line in enumerate(text.splitlines(), 1):
            head = _HEADER.match(line)
            if head:
                table = _split_key(head.group(1))
                self.lines.setdefault(table, no)
                continue
            key = _KEY.match(line)
            if not key:
                continue
            path = table + _split_key(key.group(1))
            self.lines.setdefault(path, no)
            rest = line[key.end() :]
            if rest.lstrip().startswith("{"):  # an inline table: its keys are on this line
                for inner in _INLINE_KEY.finditer(rest):
                    self.lines.setdefault(path + (inner.group(1),), no)

    def line(self, path: tuple[str, ...]) -> int | None:
        """The line of ``path``, else of its nearest enclosing table that has one."""
        while path:
            if path in self.lines:
                return self.lines[path]
            path = path[:-1]
        return None


@dataclass(frozen=True)
class Source:
    """Where a table came from, for error messages."""

    path: Path | None = None
    locator: Locator = dataclasses.field(default_factory=Locator)

    def error(self, message: str, key: tuple[str, ...] = ()) -> ConfigError:
        return ConfigError(message, self.path or "<config>", self.locator.line(key))


def dotted(key: tuple[str, ...]) -> str:
    return ".".join(key)


_NAMES = {int: "an integer", float: "a number", str: "a string", bool: "true or false"}


def _describe(tp: Any) -> str:
    if tp in _NAMES:
        return _NAMES[tp]
    origin = typing.get_origin(tp)
    if origin is tuple:
        return f"an array of {_describe(typing.get_args(tp)[0]).removeprefix('an ')}s"
    if origin is dict:
        return "a table"
    if dataclasses.is_dataclass(tp):
        return "a table"
    return str(tp)


def _optional(tp: Any) -> tuple[Any, bool]:
    if typing.get_origin(tp) in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(tp) if a is not type(None)]
        if len(args) == 1 and len(typing.get_args(tp)) == 2:
            return args[0], True
    return tp, False


def convert(tp: Any, value: Any, key: tuple[str, ...], src: Source) -> Any:
    """``value`` checked (and normalised: ints for floats, lists to tuples) against ``tp``."""
    tp, _ = _optional(tp)
    if dataclasses.is_dataclass(tp) and isinstance(tp, type):
        if not isinstance(value, Mapping):
            raise src.error(f"key '{dotted(key)}' must be a table", key)
        return build(tp, value, src, key)
    if tp is bool:
        if isinstance(value, bool):
            return value
    elif tp is int:
        if isinstance(value, int) and not isinstance(value, bool):
            return value
    elif tp is float:
        if isinstance(value, int | float) and not isinstance(value, bool):
            return float(value)
    elif tp is str:
        if isinstance(value, str):
            return value
    elif tp is Any:
        return value
    elif typing.get_origin(tp) is tuple:
        item = typing.get_args(tp)[0]
        if isinstance(value, list):
            return tuple(convert(item, v, key + (str(i),), src) for i, v in enumerate(value))
    elif typing.get_origin(tp) is dict:
        _, item = typing.get_args(tp)
        if isinstance(value, Mapping):
            return {str(k): convert(item, v, key + (str(k),), src) for k, v in value.items()}
    else:  # pragma: no cover - a schema bug, not a user error
        raise TypeError(f"unsupported schema type {tp!r} for {dotted(key)}")
    raise src.error(
        f"key '{dotted(key)}' must be {_describe(tp)}, not {type(value).__name__} {value!r}", key
    )


def _check_metadata(meta: Mapping[str, Any], value: Any, key: tuple[str, ...], src: Source) -> None:
    if value is None:
        return
    choices = meta.get("choices")
    if choices is not None and value not in choices:
        raise src.error(
            f"key '{dotted(key)}' must be one of {', '.join(map(str, choices))}, not {value!r}",
            key,
        )
    low, high = meta.get("min"), meta.get("max")
    if isinstance(value, int | float) and not isinstance(value, bool):
        if not math.isfinite(value):
            raise src.error(f"key '{dotted(key)}' must be finite, not {value!r}", key)
        if low is not None and value < low:
            raise src.error(f"key '{dotted(key)}' must be >= {low}, not {value!r}", key)
        if high is not None and value > high:
            raise src.error(f"key '{dotted(key)}' must be <= {high}, not {value!r}", key)


def build(cls: type[T], table: Mapping[str, Any], src: Source, key: tuple[str, ...] = ()) -> T:
    """The ``cls`` section of ``table``: unknown keys and wrong types are errors; a missing
    key takes the field's default (an error for a field without one)."""
    fields = {f.name: f for f in dataclasses.fields(cls) if f.init}  # type: ignore[arg-type]
    hints = typing.get_type_hints(cls)
    for k in table:
        if k not in fields:
            known = ", ".join(sorted(fields)) or "none"
            raise src.error(f"unknown key '{dotted(key + (k,))}' (known here: {known})", key + (k,))
    values: dict[str, Any] = {}
    for name, f in fields.items():
        if name in table:
            values[name] = convert(hints[name], table[name], key + (name,), src)
        elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            raise src.error(f"missing key '{dotted(key + (name,))}'", key)
        else:
            continue
        _check_metadata(f.metadata, values[name], key + (name,), src)
    return cls(**values)


def to_table(section: Any) -> dict[str, Any]:
    """A section (or a plain mapping) as TOML-ready data: tuples become lists, ``None`` is
    left out (TOML has no null; the field's default gives it back), and so is a field marked
    ``omit_default`` at its default (a setting added later: older digests still hold)."""
    if dataclasses.is_dataclass(section) and not isinstance(section, type):
        items = [
            (f.name, getattr(section, f.name))
            for f in dataclasses.fields(section)
            if f.init
            and not (f.metadata.get("omit_default") and getattr(section, f.name) == f.default)
        ]
    else:
        items = list(section.items())
    out: dict[str, Any] = {}
    for name, value in items:
        if value is None:
            continue
        if dataclasses.is_dataclass(value) or isinstance(value, Mapping):
            out[name] = to_table(value)
        elif isinstance(value, tuple | list):
            out[name] = [to_table(v) if dataclasses.is_dataclass(v) else v for v in value]
        elif isinstance(value, Path):
            out[name] = str(value)
        else:
            out[name] = value
    return out


def _value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, list):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, Mapping):
        return "{ " + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + " }"
    raise TypeError(f"cannot write {v!r} as TOML")


def _key(k: str) -> str:
    return k if re.fullmatch(r"[A-Za-z0-9_-]+", k) else json.dumps(k)


def to_toml(table: Mapping[str, Any], header: str = "") -> str:
    """TOML text of nested mappings: scalars first, then one ``[a.b]`` table per mapping."""
    lines = [f"# {line}" if line else "#" for line in header.splitlines()]
    _emit(table, (), lines)
    return "\n".join(lines).strip("\n") + "\n"


def _emit(table: Mapping[str, Any], prefix: tuple[str, ...], lines: list[str]) -> None:
    scalars = {k: v for k, v in table.items() if not isinstance(v, Mapping)}
    if prefix and (scalars or not table):
        lines.append("")
        lines.append("[" + ".".join(_key(p) for p in prefix) + "]")
    for k, v in scalars.items():
        lines.append(f"{_key(k)} = {_value(v)}")
    for k, v in table.items():
        if isinstance(v, Mapping):
            _emit(v, prefix + (k,), lines)

"""Reading a user's file within a byte limit, and YAML within a limit on what its aliases expand to.

``st_size`` is not trusted (``/dev/zero`` and ``/proc`` files report 0): a file is read in
chunks up to the limit and refused past it; FIFOs, devices and sockets are refused before
they are opened, so that nothing blocks or streams without end.
"""

from __future__ import annotations

import os
import stat
from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml

#: the most nodes a YAML document may hold once its aliases are expanded (a config has a few hundred)
MAX_YAML_NODES = 100_000


class FileRefused(Exception):
    """A file that is not a regular file, or larger than the limit (the message says which)."""


class FileTooLarge(FileRefused):
    """A regular file larger than the limit."""


def read_limited(path: str | Path, limit: int) -> bytes:
    """The bytes of the regular file ``path``, at most ``limit`` of them (else :class:`FileRefused`).

    ``FileNotFoundError`` and other ``OSError`` pass through, for the caller to word.
    """
    path = Path(path)
    kind = _kind(os.stat(path).st_mode)
    if kind:
        raise FileRefused(f"is {kind}, not a regular file")
    fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0))
    try:
        info = os.fstat(fd)  # what was opened, should the path have changed since
        kind = _kind(info.st_mode)
        if kind:
            raise FileRefused(f"is {kind}, not a regular file")
        if info.st_size > limit:  # a regular file's size, at least what it holds: refused before reading
            raise FileTooLarge(f"is too large (over {limit:,} bytes)")
        chunks, size = [], 0
        while size <= limit:
            chunk = os.read(fd, min(1 << 20, limit + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
    finally:
        os.close(fd)
    if size > limit:
        raise FileTooLarge(f"is too large (over {limit:,} bytes)")
    return b"".join(chunks)


def read_text_limited(path: str | Path, limit: int) -> str:
    """:func:`read_limited`, decoded as UTF-8 with universal newlines (as ``Path.read_text``)."""
    return read_limited(path, limit).decode("utf-8").replace("\r\n", "\n").replace("\r", "\n")


def read_user_text(path: str | Path, limit: int, error: Callable[[str, Path], Exception]) -> str:
    """:func:`read_text_limited` of a file a user names, every way it can fail as one ``error(message, path)``:
    missing, refused (a FIFO, a device, too large), unreadable, or not UTF-8."""
    path = Path(path)
    try:
        return read_text_limited(path, limit)
    except FileNotFoundError:
        raise error("no such file", path) from None
    except FileRefused as exc:
        raise error(str(exc), path) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise error(f"cannot read: {exc}", path) from None


def _kind(mode: int) -> str:
    if stat.S_ISREG(mode):
        return ""
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a plain file"


class AliasBomb(yaml.YAMLError):
    """A YAML document whose aliases expand to more than :data:`MAX_YAML_NODES` nodes, or into itself."""


class LimitedLoader(yaml.SafeLoader):
    """``yaml.SafeLoader`` that refuses a document whose aliases would expand past :data:`MAX_YAML_NODES`.

    PyYAML shares an aliased node instead of copying it, so an 842-byte "billion laughs" loads
    in an instant, but whatever walks the result (validation, error messages, the dump of
    ``luxogp check``) meets every copy.  The expanded size is counted on the node graph,
    once per distinct node, before anything is constructed.
    """

    def compose_document(self):
        node = super().compose_document()
        expanded_size(node)
        return node


def expanded_size(root: yaml.Node) -> int:
    """The number of nodes ``root`` stands for with every alias expanded (:class:`AliasBomb` past the limit)."""
    sizes: dict[int, int] = {}
    open_nodes: set[int] = set()
    stack: list[tuple[yaml.Node, bool]] = [(root, False)]
    while stack:
        node, done = stack.pop()
        key = id(node)
        if done:
            open_nodes.discard(key)
            size = 1 + sum(sizes[id(child)] for child in _children(node))
            if size > MAX_YAML_NODES:
                raise AliasBomb(f"its aliases expand to more than {MAX_YAML_NODES:,} values")
            sizes[key] = size
            continue
        if key in sizes:
            continue
        if key in open_nodes:
            raise AliasBomb("an alias refers to the collection that contains it")
        open_nodes.add(key)
        stack.append((node, True))
        stack.extend((child, False) for child in _children(node) if id(child) not in sizes)
    return sizes[id(root)]


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    if isinstance(node, yaml.MappingNode):
        return [part for pair in node.value for part in pair]
    return []


def load_yaml(text: str) -> Any:
    """``yaml.safe_load`` with the alias limit of :class:`LimitedLoader`."""
    return yaml.load(text, Loader=LimitedLoader)  # noqa: S506 - a SafeLoader subclass

"""Exporters keyed by file suffix; every one returns bytes and writes only when given a path.

A writer is named ``"module:function"`` and imported when first used, so that
``import luxogp`` loads neither pxr nor the renderer.  Formats that hold one
clip (USD: one shot per file) write one file per clip when given several, the
clip's name added to the file's stem.
"""

from __future__ import annotations

import importlib
import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from luxogp.errors import LuxoError
from luxogp.export.motion import Motion


@dataclass(frozen=True)
class ExportOptions:
    """What goes into an exported file beside the character's motion."""

    physics: bool = False  # USD: UsdPhysics rigid bodies, masses, joints, articulation root
    ground: bool = True  # a ground plane, off the character's prim / node
    goal_marker: bool = True  # an X on the floor at the goal
    width: int = 480  # preview size, pixels
    height: int = 320
    #: glTF and USD: the links as a skeleton, the visuals bound rigidly to its joints (a Blender armature, to
    #: retarget) or, False, a node / Xform per link carrying its own meshes (what physics needs). None: a
    #: skeleton unless ``physics``
    skeleton: bool | None = None
    motion_set: bool = False  # USD: several clips in one file, a variant each (else a file per clip)
    up_axis: str = "z"  # USD: "z" (luxogp's world) or "y" (ARKit, and a Y-up Maya or Houdini scene)
    start_frame: int = 0  # USD: the time code of a clip's first frame (studios start shots at 1 or 1001)
    #: each exporter's own settings (``export.format_params``), by format name (the suffix without the dot)
    format_params: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)
    #: processes the previews are rendered on (the same pixels whatever the number)
    workers: int = 1

    def __post_init__(self) -> None:
        if self.skeleton is None:
            object.__setattr__(self, "skeleton", not self.physics)


@dataclass(frozen=True)
class Format:
    """An exporter (the ``exporters`` registry's contract, registered under its suffix without the dot)."""

    suffix: str
    writer: str  # "module:function" taking (motions, options) -> bytes, and its params as keywords
    many_clips: bool  # False: one clip per file
    description: str
    #: its own settings, a pydantic model (``export.format_params.<name>``), or None: it takes none
    Params: Any = None

    def to_bytes(self, motions: Sequence[Motion], options: ExportOptions) -> bytes:
        module, _, attr = self.writer.partition(":")
        fn: Callable[..., bytes] = getattr(importlib.import_module(module), attr)
        if self.Params is None:
            return fn(motions, options)
        params = self.Params.model_validate(dict(options.format_params.get(self.suffix.lstrip("."), {})))
        return fn(motions, options, **params.model_dump(mode="python"))


USDA = Format(".usda", "luxogp.export.usd:usda_bytes", False, "USD, text")
USDC = Format(".usdc", "luxogp.export.usd:usdc_bytes", False, "USD, binary crate")
USDZ = Format(".usdz", "luxogp.export.usd:usdz_bytes", False, "USD, zip package")
GLB = Format(".glb", "luxogp.export.gltf:glb_bytes", True, "glTF 2.0, binary")
GLTF = Format(".gltf", "luxogp.export.gltf:gltf_bytes", True, "glTF 2.0, JSON with the buffer embedded")
BVH = Format(".bvh", "luxogp.export.bvh:bvh_bytes", False, "BVH motion capture: the links as a skeleton, Y-up")
GIF = Format(".gif", "luxogp.export.preview:gif_bytes", True, "preview animation rendered on the CPU")
PNG = Format(".png", "luxogp.export.preview:filmstrip_bytes", True, "filmstrip of overlaid poses")


def exporters(plugins: bool = True) -> dict[str, Format]:
    """File suffix -> exporter, for every registered exporter (:data:`luxogp.registry.exporters`).

    An exporter plugin is a :class:`Format` registered under its suffix without the dot.
    ``plugins=False``: luxogp's own only, without reading the entry points (for help texts).
    """
    from luxogp.registry import exporters as registry

    entries = registry.entries() if plugins else registry.builtin_entries()
    return {f".{e.name}": e.load() for e in entries}


def format_for(path: str | Path) -> Format:
    from luxogp.registry import exporters as registry

    suffix = Path(path).suffix.lower()
    if not suffix or suffix[1:] not in registry:
        known = " ".join(f".{name}" for name in registry.names())
        shown = f"'{suffix}'" if suffix else "no suffix"
        raise LuxoError(f"cannot export to {shown}: the format comes from the suffix ({known})", path)
    return registry.get(suffix[1:])


def export_bytes(motions: Motion | Sequence[Motion], suffix: str, options: ExportOptions | None = None) -> bytes:
    """The file a suffix names, as bytes (single-clip formats take exactly one motion)."""
    motions = [motions] if isinstance(motions, Motion) else list(motions)
    fmt = format_for(f"x{suffix if suffix.startswith('.') else '.' + suffix}")
    if not fmt.many_clips and len(motions) != 1:
        raise LuxoError(f"{fmt.suffix} holds one clip; got {len(motions)}")
    return fmt.to_bytes(motions, options or ExportOptions())


def planned_paths(motions: Sequence[Motion], path: str | Path,
                  options: ExportOptions | None = None) -> list[tuple[Path, list[Motion]]]:
    """Which file(s) exporting ``motions`` to ``path`` writes, and the clips in each (a motion set: one USD)."""
    path = Path(path)
    fmt = format_for(path)
    sets = options is not None and options.motion_set and fmt.suffix in (".usda", ".usdc", ".usdz")
    if fmt.many_clips or len(motions) == 1 or sets:
        return [(path, list(motions))]
    return [(path.with_name(f"{path.stem}_{m.name}{path.suffix}"), [m]) for m in motions]


def check_writable(path: str | Path) -> None:
    """Refuse early (before simulating) an output whose folder cannot be made or written."""
    path = Path(path)
    format_for(path)
    if path.is_dir():
        raise LuxoError("is a folder; give a file name with a suffix", path)
    folder = path.parent
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise LuxoError(f"cannot create the output folder: {exc.strerror}", folder) from None
    if not os.access(folder, os.W_OK):
        raise LuxoError("output folder is not writable", folder)


def export(motions: Motion | Sequence[Motion], path: str | Path, options: ExportOptions | None = None) -> list[Path]:
    """Write ``motions`` in the format ``path``'s suffix names; return the files written.

    Every file is complete before it appears: bytes are built in memory, written
    to a temporary file beside the target and renamed over it.
    """
    motions = [motions] if isinstance(motions, Motion) else list(motions)
    if not motions:
        raise LuxoError("nothing to export (no clip)", path)
    options = options or ExportOptions()
    check_writable(path)
    payloads = [(target, format_for(target).to_bytes(clips, options))
                for target, clips in planned_paths(motions, path, options)]
    return [write_atomic(target, data) for target, data in payloads]


def write_atomic(path: Path, data: bytes) -> Path:
    from luxogp.results.folder import atomic_write

    try:
        return atomic_write(path, data)
    except OSError as exc:
        raise LuxoError(f"cannot write: {exc.strerror or exc}", path) from None

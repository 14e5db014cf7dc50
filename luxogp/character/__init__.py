"""URDF + sidecar -> Character: the articulated figure the animator hands in.

A Character is plain data (links, joints, limits, neutral pose, PD gains); it
holds no simulation state.  Everything is checked here, before a physics
engine sees the file: broken XML, non-physical masses and inertias, reversed
limits and mesh paths that leave the character's folder are refused with one
line naming the file.
"""

from __future__ import annotations

import hashlib
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np
import yaml
from defusedxml import ElementTree
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from luxogp import registry
from luxogp.core.files import FileRefused, load_yaml, read_limited, read_text_limited
from luxogp.core.schema import Quantity, describe
from luxogp.errors import CharacterError
from luxogp.registry import Entry

CHARACTER_FILE = "character.yaml"
MAX_SIDECAR_BYTES = 1 << 20  # a sidecar is a few hundred bytes
MAX_URDF_BYTES = 64 << 20  # a URDF of a robot with hundreds of links is well under a megabyte


@dataclass(frozen=True)
class Visual:
    """One visual shape of a link, in the link's frame (metres, radians)."""

    kind: str  # "box" | "cylinder" | "sphere" | "mesh"
    xyz: tuple[float, float, float]
    rpy: tuple[float, float, float]
    size: tuple[float, ...] = ()  # box: (x, y, z); cylinder: (radius, length); sphere: (radius,)
    mesh: Path | None = None
    scale: tuple[float, float, float] = (1.0, 1.0, 1.0)
    rgba: tuple[float, float, float, float] = (0.7, 0.7, 0.7, 1.0)
    material: str = ""
    name: str = ""  # the URDF's <visual name="...">, if it gives one


@dataclass(frozen=True)
class Link:
    name: str
    mass: float
    visuals: tuple[Visual, ...] = ()
    inertial_xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)  # centre of mass, in the link frame
    inertial_rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)  # principal axes, as the URDF gives them


@dataclass(frozen=True)
class Joint:
    name: str
    type: str
    parent: str
    child: str
    xyz: tuple[float, float, float]
    rpy: tuple[float, float, float]
    axis: tuple[float, float, float]
    lower: float
    upper: float
    effort: float
    velocity: float = 0.0  # rad/s, the URDF's <limit velocity> (0: none given)


@dataclass(frozen=True)
class Character:
    """An articulated figure with what the framework needs to drive it."""

    name: str  # the sidecar's name (what a config's character names)
    folder: Path  # the character's folder (its URDF and meshes are read from it alone)
    urdf: Path
    links: dict[str, Link]  # by name: mass, inertia, visuals and collision shapes
    joints: dict[str, Joint]  # by name: type, parent and child links, axis, limits
    root: str  # the URDF's root link
    base_link: str  # the link whose position is the character's (the goal is measured to it)
    actuated: tuple[str, ...]  # the joints a controller drives, in the order of its trees and its a0, a1... sensors
    neutral: np.ndarray  # rad, one per actuated joint: what a tree's 0 degrees means
    lower: np.ndarray  # rad, the joints' lower limits
    upper: np.ndarray  # rad, the joints' upper limits
    kp: np.ndarray  # N m / rad, the PD springs' stiffness, one per actuated joint
    kd: np.ndarray  # N m s / rad, their damping
    torque_limit: np.ndarray  # N m, the most a spring may apply
    fall_links: tuple[str, ...]  # links that must not touch the floor (one that does is a fall)
    max_tilt: float  # rad: the base tilted further than this is a fall
    start_position: tuple[float, float, float]  # m, where the base starts
    start_yaw: float  # rad, the heading it starts with (a goal lies ahead along it)
    digest: str = field(default="")  # of the URDF and the sidecar: a checkpoint and a controller file match it
    mujoco: dict[str, Any] = field(default_factory=dict)  # the sidecar's optional mujoco: settings
    #: rad/s per actuated joint: its motor's torque falls linearly to nothing at this speed (inf: no limit)
    velocity_limit: np.ndarray | None = None
    #: s: the longest sim.dt its springs are stable at (the sidecar's max_dt; None: any up to the config's limit)
    max_dt: float | None = None

    @property
    def n_joints(self) -> int:
        return len(self.actuated)

    @property
    def total_mass(self) -> float:
        return sum(link.mass for link in self.links.values())

    @property
    def passive(self) -> tuple[str, ...]:
        """The joints that move but the sidecar does not actuate: they swing freely on every backend."""
        return tuple(n for n, j in self.joints.items() if j.type != "fixed" and n not in self.actuated)

    def children(self, link: str) -> list[Joint]:
        return [j for j in self.joints.values() if j.parent == link]

    def link_order(self) -> list[str]:
        """Links parent-before-child, starting at the root."""
        order, stack = [], [self.root]
        while stack:
            name = stack.pop(0)
            order.append(name)
            stack[0:0] = [j.child for j in self.children(name)]
        return order


# --------------------------------------------------------------------------- sidecar schema


class _PD(BaseModel):
    model_config = ConfigDict(extra="forbid")
    kp: float | dict[str, float] = Field(...)
    kd: float | dict[str, float] = Field(...)
    torque_limit: float | dict[str, float] = Field(...)
    #: rad/s: a motor's torque falls to nothing at this speed (a torque-speed line); none: full torque at any
    velocity_limit: float | dict[str, float] | None = None


class _Start(BaseModel):
    model_config = ConfigDict(extra="forbid")
    base_position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    base_yaw_deg: float = 0.0


class _MuJoCo(BaseModel):
    """What the MuJoCo backend needs that a URDF cannot say (sim.backend: mujoco)."""

    model_config = ConfigDict(extra="forbid")
    solref: tuple[float, float] | None = None  # contact stiffness: (time constant s, damping ratio)
    solimp: tuple[float, float, float, float, float] | None = None  # contact impedance
    iterations: int | None = Field(default=None, ge=1, le=1000)
    integrator: Literal["euler", "implicitfast", "implicit", "rk4"] | None = None
    cone: Literal["pyramidal", "elliptic"] | None = None


class _Sidecar(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str
    description: str = ""
    urdf: str
    base_link: str
    actuated_joints: list[str] = Field(min_length=1)
    neutral_deg: dict[str, float] = Field(default_factory=dict)
    pd: _PD
    fall_links: list[str] = Field(default_factory=list)
    max_tilt_deg: float = Field(default=60.0, gt=0, le=180)
    start: _Start = _Start()
    mujoco: _MuJoCo = _MuJoCo()
    #: the longest sim.dt its explicit springs stand (light feet on stiff legs need a short step), e.g. 1/960
    max_dt: Quantity(0.0001, 0.05, "s") | None = None


# --------------------------------------------------------------------------- resolution


#: folders (separated by os.pathsep) searched for character names after ./characters
PATH_VARIABLE = "LUXOGP_CHARACTER_PATH"


def character_search_path() -> list[Path]:
    """Where character names are looked up: ./characters, then $LUXOGP_CHARACTER_PATH, then the bundled ones."""
    package = Path(__file__).resolve().parents[1]  # luxogp/ (this module is luxogp/character/__init__.py)
    extra = [Path(p) for p in os.environ.get(PATH_VARIABLE, "").split(os.pathsep) if p]
    paths = [Path.cwd() / "characters", *extra, package.parent / "characters", package / "_characters"]
    unique: list[Path] = []
    for p in paths:
        if p not in unique:
            unique.append(p)
    return unique


def available_characters() -> dict[str, Entry]:
    """Every character a name finds, first on the search path, then those plugins register.

    A registered character's target is the folder holding its ``character.yaml``.
    """
    found: dict[str, Entry] = {}
    for root in character_search_path():
        if not root.is_dir():
            continue
        for folder in sorted(root.iterdir()):
            sidecar = folder / CHARACTER_FILE
            if sidecar.is_file() and folder.name not in found:
                found[folder.name] = Entry("character", folder.name, folder, _description(sidecar), _shown(root))
    for entry in registry.characters.entries():
        found.setdefault(entry.name, entry)
    return found


def _shown(root: Path) -> str:
    """A search-path folder as ``luxogp list`` shows it: relative to the working directory when inside it."""
    try:
        return str(root.resolve().relative_to(Path.cwd().resolve())) or "."
    except ValueError:
        return str(root)


def _description(sidecar: Path) -> str:
    """The sidecar's one-line description, or '' (a broken sidecar is reported when it is loaded)."""
    try:
        raw = load_yaml(read_text_limited(sidecar, MAX_SIDECAR_BYTES))
    except (OSError, UnicodeDecodeError, yaml.YAMLError, FileRefused):
        return ""
    text = raw.get("description", "") if isinstance(raw, dict) else ""
    return str(text).strip().splitlines()[0] if str(text).strip() else ""


def resolve_character(spec: str, relative_to: Path | None = None) -> Path:
    """A character name ('lamp') or a path to its folder or sidecar -> sidecar path."""
    candidates: list[Path] = []
    roots = character_search_path()
    as_path = Path(spec)
    if relative_to is not None and not as_path.is_absolute():
        candidates.append(relative_to / as_path)
    candidates.append(as_path)
    by_name = "/" not in spec and "\\" not in spec
    if by_name:
        candidates += [root / spec for root in roots]
    for i, c in enumerate(candidates):
        found = c if c.is_file() else c / CHARACTER_FILE if c.is_dir() and (c / CHARACTER_FILE).is_file() else None
        if found is None:
            continue
        if by_name and i >= len(candidates) - len(roots):  # found by name on the character path
            _refuse_a_clash(spec, found)
        return found
    known = available_characters()
    if by_name and spec in known:
        folder = Path(known[spec].load())
        if (folder / CHARACTER_FILE).is_file():
            return folder / CHARACTER_FILE
        raise CharacterError(f"character '{spec}' ({known[spec].origin}) has no {CHARACTER_FILE} in its folder")
    raise CharacterError(f"no character '{spec}' (known: {', '.join(sorted(known)) or 'none'})"
                         f"{registry.did_you_mean(spec, known)}")


def _refuse_a_clash(name: str, sidecar: Path) -> None:
    """A name on the character path that a plugin also registers, for another folder, is an error (as two plugins
    registering one name are): which one a run would get must not depend on the working directory."""
    with registry.tolerating():  # a broken plugin elsewhere does not stop the lamp from loading
        entry = registry.characters.entry(name) if name in registry.characters else None
    if entry is None or Path(entry.load()).resolve() == sidecar.parent.resolve():
        return
    raise CharacterError(f"character '{name}' is both {sidecar.parent} (on the character path) and registered by "
                         f"{entry.origin} ({entry.load()}): rename one")


def load_character(spec: str | Path, relative_to: Path | None = None) -> Character:
    sidecar_path = resolve_character(str(spec), relative_to)
    try:
        raw = load_yaml(read_text_limited(sidecar_path, MAX_SIDECAR_BYTES)) or {}
    except FileRefused as exc:
        raise CharacterError(f"cannot read character file: it {exc}", sidecar_path) from None
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        raise CharacterError(f"cannot read character file: {str(exc).splitlines()[0]}", sidecar_path) from None
    try:
        side = _Sidecar.model_validate(raw)
    except ValidationError as exc:
        raise CharacterError(describe(exc, raw, _Sidecar), sidecar_path) from None
    folder = sidecar_path.parent.resolve()
    urdf_path = _confined(folder, side.urdf, sidecar_path)
    links, joints, root = parse_urdf(urdf_path)
    return _assemble(side, sidecar_path, folder, urdf_path, links, joints, root)


def _assemble(side: _Sidecar, sidecar_path: Path, folder: Path, urdf_path: Path,
              links: dict[str, Link], joints: dict[str, Joint], root: str) -> Character:
    def fail(msg: str) -> CharacterError:
        return CharacterError(msg, sidecar_path)

    if side.base_link not in links:
        raise fail(f"base_link '{side.base_link}' is not a link of {urdf_path.name}")
    if side.base_link != root:
        raise fail(f"base_link '{side.base_link}' must be the URDF's root link ('{root}')")
    for name in side.actuated_joints:
        if name not in joints:
            raise fail(f"actuated joint '{name}' is not a joint of {urdf_path.name}")
        if joints[name].type not in ("revolute", "continuous"):
            raise fail(f"actuated joint '{name}' is {joints[name].type}; only revolute joints are driven")
    if len(set(side.actuated_joints)) != len(side.actuated_joints):
        raise fail("actuated_joints lists a joint twice")
    for name in side.neutral_deg:
        if name not in side.actuated_joints:
            raise fail(f"neutral_deg names '{name}', which is not an actuated joint")
    for name in side.fall_links:
        if name not in links:
            raise fail(f"fall link '{name}' is not a link of {urdf_path.name}")

    act = [joints[n] for n in side.actuated_joints]
    neutral = np.radians([side.neutral_deg.get(n, 0.0) for n in side.actuated_joints])
    lower = np.array([j.lower for j in act])
    upper = np.array([j.upper for j in act])
    for j, q in zip(act, neutral, strict=True):
        if not (j.lower <= q <= j.upper):
            raise fail(f"neutral angle of '{j.name}' ({math.degrees(q):g} deg) is outside its limits")

    def per_joint(value: float | dict[str, float], what: str) -> np.ndarray:
        if isinstance(value, dict):
            missing = [n for n in side.actuated_joints if n not in value]
            if missing:
                raise fail(f"pd.{what} has no value for joint '{missing[0]}'")
            out = np.array([value[n] for n in side.actuated_joints], dtype=float)
        else:
            out = np.full(len(act), float(value))
        if not np.all(np.isfinite(out)) or np.any(out < 0):
            raise fail(f"pd.{what} must be finite and non-negative")
        return out

    kp = per_joint(side.pd.kp, "kp")
    kd = per_joint(side.pd.kd, "kd")
    tau = per_joint(side.pd.torque_limit, "torque_limit")
    speed = np.full(len(act), math.inf)
    if side.pd.velocity_limit is not None:
        speed = per_joint(side.pd.velocity_limit, "velocity_limit")
        if np.any(speed <= 0):
            raise fail("pd.velocity_limit must be positive")
    digest = hashlib.sha256(urdf_path.read_bytes() + sidecar_path.read_bytes()).hexdigest()[:16]
    return Character(
        name=side.name, folder=folder, urdf=urdf_path, links=links, joints=joints, root=root,
        base_link=side.base_link, actuated=tuple(side.actuated_joints), neutral=neutral,
        lower=lower, upper=upper, kp=kp, kd=kd, torque_limit=tau, velocity_limit=speed,
        fall_links=tuple(side.fall_links), max_tilt=math.radians(side.max_tilt_deg),
        start_position=side.start.base_position, start_yaw=math.radians(side.start.base_yaw_deg),
        digest=digest, mujoco=side.mujoco.model_dump(exclude_none=True), max_dt=side.max_dt,
    )


def _confined(folder: Path, relative: str, source: Path) -> Path:
    """A file path from a character file, refused if it leaves the character's folder."""
    if relative.startswith(("package://", "file://")) or Path(relative).is_absolute():
        raise CharacterError(f"path '{relative}' must be relative to the character's folder", source)
    target = (folder / relative).resolve()
    if not target.is_relative_to(folder):
        raise CharacterError(f"path '{relative}' leaves the character's folder", source)
    if not target.is_file():
        what = "is not a regular file" if target.exists() else "does not exist"
        raise CharacterError(f"file '{relative}' {what}", source)
    return target


# --------------------------------------------------------------------------- URDF


def parse_urdf(path: Path) -> tuple[dict[str, Link], dict[str, Joint], str]:
    """Read and check a URDF; return its links, joints and root link."""
    try:
        robot = ElementTree.fromstring(read_limited(path, MAX_URDF_BYTES))
    except FileRefused as exc:
        raise CharacterError(f"cannot read it: it {exc}", path) from None
    except Exception as exc:  # defusedxml raises several types for hostile XML
        raise CharacterError(f"not a valid URDF (XML): {str(exc).splitlines()[0]}", path) from None
    if robot.tag != "robot":
        raise CharacterError(f"root element is <{robot.tag}>, expected <robot>", path)
    materials = {m.get("name"): _rgba(m, path) for m in robot.findall("material")}

    links: dict[str, Link] = {}
    for el in robot.findall("link"):
        name = _name(el, "link", path)
        if name in links:
            raise CharacterError(f"link '{name}' is defined twice", path)
        inertial = el.find("inertial")
        com = _origin(inertial, f"link '{name}' inertial", path) if inertial is not None else ((0.0,) * 3,) * 2
        links[name] = Link(name, _mass(el, name, path), tuple(_visuals(el, name, path, materials)), *com)
    if not links:
        raise CharacterError("has no links", path)

    joints: dict[str, Joint] = {}
    for el in robot.findall("joint"):
        joint = _joint(el, path, links)
        if joint.name in joints:
            raise CharacterError(f"joint '{joint.name}' is defined twice", path)
        joints[joint.name] = joint

    children = [j.child for j in joints.values()]
    dup = {c for c in children if children.count(c) > 1}
    if dup:
        raise CharacterError(f"link '{sorted(dup)[0]}' has more than one parent joint", path)
    roots = [n for n in links if n not in children]
    if len(roots) != 1:
        raise CharacterError(f"links must form one tree; found roots {roots or 'none (a cycle)'}", path)
    # A link without <inertial> is a frame (a sensor's, a tool's) only where nothing moves it: pybullet would
    # give it 1 kg, MuJoCo nothing, and the two would simulate two different figures.
    if links[roots[0]].mass == 0:
        raise CharacterError(f"root link '{roots[0]}' has no <inertial>: a floating base needs its mass and inertia",
                             path)
    for joint in joints.values():
        if joint.type != "fixed" and links[joint.child].mass == 0:
            raise CharacterError(f"link '{joint.child}' has no <inertial> but moves ({joint.type} joint "
                                 f"'{joint.name}'): give it its mass and inertia", path)
    return links, joints, roots[0]


def _name(el: Any, what: str, path: Path) -> str:
    name = el.get("name")
    if not name:
        raise CharacterError(f"a <{what}> has no name", path)
    return name


def _floats(text: str | None, n: int, what: str, path: Path, default: tuple[float, ...] | None = None):
    if text is None:
        if default is None:
            raise CharacterError(f"{what} is missing", path)
        return default
    try:
        values = tuple(float(v) for v in text.split())
    except ValueError:
        raise CharacterError(f"{what} is not a list of numbers: {text!r}", path) from None
    if len(values) != n or not all(math.isfinite(v) for v in values):
        raise CharacterError(f"{what} needs {n} finite numbers, got {text!r}", path)
    return values


def _origin(el: Any, what: str, path: Path):
    origin = el.find("origin")
    if origin is None:
        return (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
    xyz = _floats(origin.get("xyz"), 3, f"{what} origin xyz", path, (0.0, 0.0, 0.0))
    rpy = _floats(origin.get("rpy"), 3, f"{what} origin rpy", path, (0.0, 0.0, 0.0))
    return xyz, rpy


def _rgba(material: Any, path: Path) -> tuple[float, float, float, float] | None:
    color = material.find("color")
    if color is None:
        return None
    return _floats(color.get("rgba"), 4, f"material '{material.get('name')}' rgba", path)


def _mass(el: Any, name: str, path: Path) -> float:
    inertial = el.find("inertial")
    if inertial is None:
        return 0.0  # a frame link, allowed on a fixed joint only (parse_urdf); the backends give it no mass
    mass_el = inertial.find("mass")
    mass = _floats(mass_el.get("value") if mass_el is not None else None, 1, f"link '{name}' mass", path)[0]
    if mass <= 0:
        raise CharacterError(f"link '{name}' has non-positive mass {mass:g}", path)
    inertia = inertial.find("inertia")
    if inertia is None:
        raise CharacterError(f"link '{name}' has a mass but no inertia", path)
    keys = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
    vals = {}
    for k in keys:
        vals[k] = _floats(inertia.get(k, "0"), 1, f"link '{name}' inertia {k}", path)[0]
    tensor = np.array([[vals["ixx"], vals["ixy"], vals["ixz"]],
                       [vals["ixy"], vals["iyy"], vals["iyz"]],
                       [vals["ixz"], vals["iyz"], vals["izz"]]])
    eig = np.linalg.eigvalsh(tensor)
    if eig[0] <= 0:
        raise CharacterError(f"link '{name}' inertia is not positive definite", path)
    # Principal moments of a real body obey the triangle inequality.
    a, b, c = eig
    if c > a + b + 1e-12 * c:
        raise CharacterError(f"link '{name}' inertia violates the triangle inequality (not a real body)", path)
    return mass


def _visuals(el: Any, name: str, path: Path, materials: dict[str, Any]):
    for vis in el.findall("visual"):
        xyz, rpy = _origin(vis, f"link '{name}' visual", path)
        geometry = vis.find("geometry")
        if geometry is None or len(geometry) == 0:
            raise CharacterError(f"link '{name}' has a visual without geometry", path)
        shape = geometry[0]
        rgba, material_name = (0.7, 0.7, 0.7, 1.0), ""
        mat = vis.find("material")
        if mat is not None:
            material_name = mat.get("name", "")
            rgba = _rgba(mat, path) or materials.get(material_name) or rgba
        common = dict(xyz=xyz, rpy=rpy, rgba=rgba, material=material_name, name=vis.get("name", ""))
        where = f"link '{name}' {shape.tag}"
        if shape.tag == "box":
            size = _floats(shape.get("size"), 3, f"{where} size", path)
            yield Visual("box", size=size, **common)
        elif shape.tag == "cylinder":
            size = (_floats(shape.get("radius"), 1, f"{where} radius", path)[0],
                    _floats(shape.get("length"), 1, f"{where} length", path)[0])
            yield Visual("cylinder", size=size, **common)
        elif shape.tag == "sphere":
            yield Visual("sphere", size=_floats(shape.get("radius"), 1, f"{where} radius", path), **common)
        elif shape.tag == "mesh":
            mesh = _confined(path.parent.resolve(), shape.get("filename") or "", path)
            scale = _floats(shape.get("scale"), 3, f"{where} scale", path, (1.0, 1.0, 1.0))
            yield Visual("mesh", mesh=mesh, scale=scale, **common)
        else:
            raise CharacterError(f"{where}: unsupported geometry <{shape.tag}>", path)
        if any(v <= 0 for v in (common.get("size") or ())):
            raise CharacterError(f"{where} has a non-positive size", path)
    # Collision meshes must stay inside the folder too: pybullet would load them.
    for col in el.findall("collision"):
        for mesh in col.iter("mesh"):
            _confined(path.parent.resolve(), mesh.get("filename") or "", path)


def _joint(el: Any, path: Path, links: dict[str, Link]) -> Joint:
    name = _name(el, "joint", path)
    jtype = el.get("type", "")
    if jtype not in ("revolute", "continuous", "prismatic", "fixed"):
        raise CharacterError(f"joint '{name}' has unsupported type '{jtype}'", path)
    parent, child = el.find("parent"), el.find("child")
    if parent is None or child is None:
        raise CharacterError(f"joint '{name}' needs <parent> and <child>", path)
    p, c = parent.get("link"), child.get("link")
    for role, link in (("parent", p), ("child", c)):
        if link not in links:
            raise CharacterError(f"joint '{name}' {role} link '{link}' is not defined", path)
    xyz, rpy = _origin(el, f"joint '{name}'", path)
    axis_el = el.find("axis")
    axis = _floats(axis_el.get("xyz") if axis_el is not None else None, 3, f"joint '{name}' axis",
                   path, (1.0, 0.0, 0.0))
    norm = math.sqrt(sum(a * a for a in axis))
    if norm == 0:
        raise CharacterError(f"joint '{name}' has a zero axis", path)
    axis = tuple(a / norm for a in axis)
    lower, upper, effort = -math.pi, math.pi, 0.0
    limit = el.find("limit")
    if jtype in ("revolute", "prismatic"):
        if limit is None:
            raise CharacterError(f"joint '{name}' ({jtype}) needs a <limit>", path)
        lower = _floats(limit.get("lower", "0"), 1, f"joint '{name}' lower limit", path)[0]
        upper = _floats(limit.get("upper", "0"), 1, f"joint '{name}' upper limit", path)[0]
        if upper <= lower:
            raise CharacterError(f"joint '{name}' limits are reversed or empty "
                                 f"(lower {lower:g} >= upper {upper:g})", path)
    velocity = 0.0
    if limit is not None:
        effort = _floats(limit.get("effort", "0"), 1, f"joint '{name}' effort", path)[0]
        velocity = _floats(limit.get("velocity", "0"), 1, f"joint '{name}' velocity", path)[0]
    return Joint(name, jtype, p, c, xyz, rpy, axis, lower, upper, effort, velocity)

"""Write characters/lamp/lamp.urdf from the lamp's dimensions and materials.

Masses and inertias are computed from the geometry (solid primitives of a given
density), so the model is physically consistent by construction.  Run it again
after changing a dimension:  python tools/make_lamp.py
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "characters" / "lamp" / "lamp.urdf"


@dataclass(frozen=True)
class Cylinder:
    radius: float
    length: float  # along the local z axis

    def volume(self) -> float:
        return math.pi * self.radius**2 * self.length

    def inertia(self, mass: float) -> tuple[float, float, float]:
        side = mass * (3 * self.radius**2 + self.length**2) / 12
        return side, side, mass * self.radius**2 / 2

    def urdf(self) -> str:
        return f'<cylinder radius="{self.radius:g}" length="{self.length:g}"/>'


@dataclass(frozen=True)
class Box:
    x: float
    y: float
    z: float

    def volume(self) -> float:
        return self.x * self.y * self.z

    def inertia(self, mass: float) -> tuple[float, float, float]:
        return (
            mass * (self.y**2 + self.z**2) / 12,
            mass * (self.x**2 + self.z**2) / 12,
            mass * (self.x**2 + self.y**2) / 12,
        )

    def urdf(self) -> str:
        return f'<box size="{self.x:g} {self.y:g} {self.z:g}"/>'


@dataclass(frozen=True)
class Link:
    name: str
    shape: Cylinder | Box
    density: float  # kg/m^3, an effective density for hollow parts
    origin_xyz: tuple[float, float, float]  # shape centre in the link frame
    origin_rpy: tuple[float, float, float]
    colour: tuple[float, float, float, float]
    material: str


BASE_RADIUS, BASE_HEIGHT = 0.075, 0.025
ARM_LENGTH, ARM_WIDTH = 0.20, 0.018
SHADE_RADIUS, SHADE_LENGTH = 0.05, 0.09
PIVOT_HEIGHT = BASE_HEIGHT / 2 + 0.01

LINKS = [
    Link("base", Cylinder(BASE_RADIUS, BASE_HEIGHT), 1100.0, (0, 0, 0), (0, 0, 0),
         (0.20, 0.22, 0.25, 1.0), "base_grey"),
    Link("lower_arm", Box(ARM_WIDTH, ARM_WIDTH, ARM_LENGTH), 1200.0, (0, 0, ARM_LENGTH / 2),
         (0, 0, 0), (0.85, 0.85, 0.82, 1.0), "arm_white"),
    Link("upper_arm", Box(ARM_WIDTH, ARM_WIDTH, ARM_LENGTH), 1200.0, (0, 0, ARM_LENGTH / 2),
         (0, 0, 0), (0.85, 0.85, 0.82, 1.0), "arm_white"),
    # The shade points along the head's local +x axis, hinged at its back.
    Link("head", Cylinder(SHADE_RADIUS, SHADE_LENGTH), 280.0, (SHADE_LENGTH / 2, 0, 0),
         (0, math.pi / 2, 0), (0.95, 0.75, 0.20, 1.0), "shade_yellow"),
]

# (name, parent, child, origin xyz in the parent frame, lower, upper [deg], effort, velocity)
JOINTS = [
    ("j0", "base", "lower_arm", (0, 0, PIVOT_HEIGHT), -60.0, 85.0),
    ("j1", "lower_arm", "upper_arm", (0, 0, ARM_LENGTH), -165.0, 0.0),
    ("j2", "upper_arm", "head", (0, 0, ARM_LENGTH), 0.0, 170.0),
]
EFFORT, VELOCITY = 6.0, 30.0


def rotated_inertia(diag: tuple[float, float, float], rpy: tuple[float, float, float]):
    """Inertia tensor of a principal-axis body rotated by a pitch about y only."""
    ixx, iyy, izz = diag
    pitch = rpy[1]
    c, s = math.cos(pitch), math.sin(pitch)
    # R = Ry(pitch); I' = R diag R^T
    return (
        c * c * ixx + s * s * izz,  # xx
        iyy,  # yy
        s * s * ixx + c * c * izz,  # zz
        c * s * (izz - ixx),  # xz
    )


def link_xml(link: Link) -> str:
    mass = link.density * link.shape.volume()
    ixx, iyy, izz, ixz = rotated_inertia(link.shape.inertia(mass), link.origin_rpy)
    xyz = " ".join(f"{v:.6g}" for v in link.origin_xyz)
    rpy = " ".join(f"{v:.9g}" for v in link.origin_rpy)
    geometry = link.shape.urdf()
    return f"""  <link name="{link.name}">
    <inertial>
      <origin xyz="{xyz}" rpy="0 0 0"/>
      <mass value="{mass:.6g}"/>
      <inertia ixx="{ixx:.6g}" ixy="0" ixz="{ixz:.6g}" iyy="{iyy:.6g}" iyz="0" izz="{izz:.6g}"/>
    </inertial>
    <visual>
      <origin xyz="{xyz}" rpy="{rpy}"/>
      <geometry>{geometry}</geometry>
      <material name="{link.material}"/>
    </visual>
    <collision>
      <origin xyz="{xyz}" rpy="{rpy}"/>
      <geometry>{geometry}</geometry>
    </collision>
  </link>
"""


def joint_xml(name, parent, child, xyz, lower, upper, axis=(0, 1, 0), effort=EFFORT, velocity=VELOCITY) -> str:
    """A revolute joint; limits in degrees, the axis in the parent frame (pitch by default, as the lamp's)."""
    origin = " ".join(f"{v:.6g}" for v in xyz)
    return f"""  <joint name="{name}" type="revolute">
    <parent link="{parent}"/>
    <child link="{child}"/>
    <origin xyz="{origin}" rpy="0 0 0"/>
    <axis xyz="{' '.join(str(a) for a in axis)}"/>
    <limit lower="{math.radians(lower):.9g}" upper="{math.radians(upper):.9g}"
           effort="{effort:g}" velocity="{velocity:g}"/>
    <dynamics damping="0" friction="0"/>
  </joint>
"""


def main() -> None:
    materials = {link.material: link.colour for link in LINKS}
    parts = ['<?xml version="1.0"?>', "<!-- Generated by tools/make_lamp.py: edit that, not this. -->",
             '<robot name="lamp">']
    for name, rgba in materials.items():
        colour = " ".join(f"{v:g}" for v in rgba)
        parts.append(f'  <material name="{name}"><color rgba="{colour}"/></material>')
    parts += [link_xml(link) for link in LINKS]
    parts += [joint_xml(*joint) for joint in JOINTS]
    parts.append("</robot>\n")
    OUT.write_text("\n".join(parts))
    total = sum(link.density * link.shape.volume() for link in LINKS)
    print(f"wrote {OUT.name}: total mass {total:.3f} kg")


if __name__ == "__main__":
    main()

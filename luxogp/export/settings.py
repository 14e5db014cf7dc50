"""The ``export:`` section of a run config."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from luxogp.schema import NonNegFloat, PositiveFloat, Section

Format = Literal["usda", "usdc", "usdz", "glb", "gltf"]


class ExportConfig(Section):
    enabled: bool = True
    formats: list[Format] = Field(default_factory=lambda: ["usda", "glb"])
    fps: PositiveFloat = 24.0
    clips: Literal["cases"] | list[NonNegFloat] = "cases"
    physics: bool = False
    ground: bool = True
    goal_marker: bool = True
    preview: bool = True

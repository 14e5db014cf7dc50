"""The ``export:`` section of a run config: what ``luxogp run`` writes into the run folder at the end."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import AfterValidator, Field, field_validator

from luxogp import registry
from luxogp.schema import Float, NonNegFloat, PositiveFloat, Section

#: an exporter's name (:data:`luxogp.registry.exporters`), its file suffix without the dot
Format = Annotated[str, AfterValidator(registry.exporters.check)]


class ExportConfig(Section):
    enabled: bool = True
    formats: list[Format] = Field(default_factory=lambda: ["usda", "glb"])
    fps: PositiveFloat = 24.0
    # "cases": one clip per fitness case of the run; or a list of goal distances (m), or for a task whose
    # cases have several parameters a list of them ([[0.3, 45], ...]: goal_in_plane's distance and bearing)
    clips: Literal["cases"] | Annotated[list[NonNegFloat | tuple[Float, ...]], Field(min_length=1)] = "cases"
    physics: bool = False  # USD: UsdPhysics rigid bodies, masses, joints, articulation root
    ground: bool = True
    goal_marker: bool = True
    preview: bool = True  # preview.gif and filmstrip.png
    preview_size: tuple[Annotated[int, Field(ge=64, le=4096)], Annotated[int, Field(ge=64, le=4096)]] = (480, 320)
    basename: Annotated[str, Field(pattern=r"^[A-Za-z0-9_][A-Za-z0-9_.-]*$", max_length=100)] = "best_motion"

    @field_validator("formats")
    @classmethod
    def _unique(cls, formats: list[str]) -> list[str]:
        if len(set(formats)) != len(formats):
            raise ValueError("formats lists a format twice")
        return formats

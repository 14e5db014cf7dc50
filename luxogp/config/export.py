"""The ``export:`` section of a run config: what ``luxogp run`` writes into the run folder at the end."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import AfterValidator, Field, field_validator, model_validator

from luxogp import registry
from luxogp.core.schema import MAX_GOAL, Count, Quantity, Section

#: an exporter's name (:data:`luxogp.registry.exporters`), its file suffix without the dot
Format = Annotated[str, AfterValidator(registry.exporters.check)]
#: frames per second of an export (the physics runs at 240 Hz by default: more frames would repeat steps)
MAX_FPS = 240.0
#: pixels a side of a preview: a 4096 x 4096 GIF took minutes and 2 GB (a 1280 x 720 frame renders in ~0.6 s)
MAX_PREVIEW_SIDE = 1280
Fps = Quantity(1.0, MAX_FPS, "frames/s")
PreviewSide = Count(64, MAX_PREVIEW_SIDE, "pixels")
#: a clip's parameter: checked against the task's own rules (its ranges, in its units) when the run is checked
ClipParameter = Quantity(-1e6, 1e6)


class ExportConfig(Section):
    enabled: bool = True
    formats: list[Format] = Field(default_factory=lambda: ["usda", "glb"])
    fps: Fps = 24.0
    # "cases": one clip per fitness case of the run; or a list of goal distances (m), or for a task whose
    # cases have several parameters a list of them ([[0.3, 45], ...]: goal_in_plane's distance and bearing)
    clips: Literal["cases"] | Annotated[list[Quantity(0.0, MAX_GOAL, "m") | tuple[ClipParameter, ...]],
                                        Field(min_length=1, max_length=100)] = "cases"
    physics: bool = False  # USD: UsdPhysics rigid bodies, masses, joints, articulation root
    ground: bool = True
    goal_marker: bool = True
    # USD: the stage's up axis ("y": the character and its environment turned -90 degrees about x, as ARKit and
    # a Y-up Maya or Houdini scene expect) and the time code of a clip's first frame
    # glTF and USD: the links as a skeleton (a glTF skin, a UsdSkel Skeleton with its SkelAnimation) and the
    # visuals meshes bound rigidly to its joints (an armature in Blender, to retarget); false: a node or Xform
    # per link carrying its own meshes (what physics needs). Unset (null): a skeleton, unless physics is on
    skeleton: bool | None = None
    up_axis: Literal["z", "y"] = "z"
    start_frame: Count(-1_000_000, 1_000_000) = 0
    preview: bool = True  # preview.gif and filmstrip.png
    preview_size: tuple[PreviewSide, PreviewSide] = (480, 320)
    basename: Annotated[str, Field(pattern=r"^[A-Za-z0-9_][A-Za-z0-9_.-]*$", max_length=100)] = "best_motion"
    # an exporter's own settings, by format (a plugin's exporter with a ``Params`` model): {fmt: {key: value}}
    format_params: dict[str, dict[str, Any]] = Field(default_factory=dict)

    @model_validator(mode="after")
    def _physics_z_up(self) -> ExportConfig:
        if self.physics and self.up_axis != "z":
            raise ValueError("export.up_axis: a USD with physics is Z-up only (its rigid bodies carry world "
                             "transforms); leave up_axis at z or physics off")
        if self.physics and self.skeleton:
            raise ValueError("export.skeleton: a USD skeleton and physics do not go together (physics needs a rigid "
                             "body per link); turn one off")
        return self

    @model_validator(mode="after")
    def _own_format_params(self) -> ExportConfig:
        from luxogp.config import plugin_params

        checked = {}
        for fmt, params in self.format_params.items():
            if fmt not in self.formats:
                raise ValueError(f"export.format_params.{fmt}: '{fmt}' is not among export.formats "
                                 f"({', '.join(self.formats) or 'none'})")
            checked[fmt] = plugin_params(registry.exporters, fmt, params, f"export.format_params.{fmt}")
        object.__setattr__(self, "format_params", checked)
        return self

    @field_validator("formats")
    @classmethod
    def _unique(cls, formats: list[str]) -> list[str]:
        if len(set(formats)) != len(formats):
            raise ValueError("formats lists a format twice")
        return formats

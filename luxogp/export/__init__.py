"""Export: motion recording, USD and glTF writers keyed by suffix, previews.

    >>> from luxogp.export import export_controller
    >>> export_controller("runs/quick", ["lamp.glb", "lamp.usda"], goals=[0.2, 0.35, 0.5])  # doctest: +SKIP

pxr and the renderer are imported only when a USD file or a preview is written.
"""

from luxogp.export.cli import export_controller
from luxogp.export.formats import ExportOptions, export, export_bytes, exporters
from luxogp.export.motion import Motion, record_motions
from luxogp.export.run import export_run

__all__ = ["ExportOptions", "Motion", "export", "export_bytes", "exporters", "export_controller", "export_run",
           "record_motions"]

"""The one exception type a user's own mistake turns into.

The CLI prints ``str(error)`` as a single line and exits non-zero; the library
raises it so that a notebook gets the same message.
"""

from __future__ import annotations

from pathlib import Path


class LuxoError(Exception):
    """A problem with the user's input (config, character, controller file...)."""

    exit_code = 2

    def __init__(self, message: str, source: str | Path | None = None) -> None:
        self.message = message
        self.source = str(source) if source is not None else None
        super().__init__(f"{self.source}: {message}" if self.source else message)


class ConfigError(LuxoError):
    """A run configuration that does not validate."""


class CharacterError(LuxoError):
    """A URDF or character sidecar that cannot be used."""


class ControllerFormatError(LuxoError):
    """Controller text that does not parse against the primitive set."""


class OutputError(LuxoError):
    """The run folder cannot be written (disk full, no permission, gone)."""

    exit_code = 1


class Interrupted(Exception):
    """A run stopped on request (SIGINT / SIGTERM) after saving its checkpoint."""

    def __init__(self, next_generation: int) -> None:
        self.next_generation = next_generation
        super().__init__(f"stopped before generation {next_generation}")

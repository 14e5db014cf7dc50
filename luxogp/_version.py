"""luxogp's version, in a module of its own: any module may import it without importing the package's API."""

__version__ = "0.1.0"

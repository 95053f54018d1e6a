"""Argument helpers shared by the submodules (paths and class lists)."""

import os

_ALL = ["Car", "Pedestrian", "Cyclist"]


def path_arg(value, name):
    """A str or os.PathLike as str; TypeError otherwise."""
    if isinstance(value, (str, os.PathLike)):
        return os.fspath(value)
    raise TypeError(f"{name} must be a path (str or os.PathLike), got {type(value).__name__}")


def categories_arg(value, name):
    """'Car', 'all', 'Car,Cyclist' or a list of names -> list of names (checked in C++)."""
    if isinstance(value, str):
        return list(_ALL) if value == "all" else [c for c in value.split(",") if c]
    if isinstance(value, (list, tuple)) and all(isinstance(c, str) for c in value):
        return list(value)
    raise TypeError(f"{name} must be a class name, 'all', or a list of names, got {type(value).__name__}")

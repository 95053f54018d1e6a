"""Argument helpers shared by the submodules (paths and class lists)."""

import os

_ALL = ["Car", "Pedestrian", "Cyclist"]


def path_arg(value, name):
    """A str or os.PathLike as str; TypeError otherwise."""
    if isinstance(value, (str, os.PathLike)):
        return os.fspath(value)
    raise TypeError(f"{name} must be a path (str or os.PathLike), got {type(value).__name__}")


def number_arg(value, name, low, high, *, low_open=False):
    """A real number in [low, high] ((low, high] with low_open) as float: TypeError for a
    non-number (bool included), ValueError for NaN or a value outside, naming the argument."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) and not hasattr(value, "__float__"):
        raise TypeError(f"{name} must be a number, got {type(value).__name__}")
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a number, got {type(value).__name__}") from None
    if not (low < x if low_open else low <= x) or not x <= high:
        raise ValueError(f"{name} must be in {'(' if low_open else '['}{low}, {high}], got {x!r}")
    return x


def categories_arg(value, name):
    """'Car', 'all', 'Car,Cyclist' or a list of names -> list of names (checked in C++)."""
    if isinstance(value, str):
        return list(_ALL) if value == "all" else [c for c in value.split(",") if c]
    if isinstance(value, (list, tuple)) and all(isinstance(c, str) for c in value):
        return list(value)
    raise TypeError(f"{name} must be a class name, 'all', or a list of names, got {type(value).__name__}")

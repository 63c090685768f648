"""Where the installed orca and its dependencies live."""

from pathlib import Path


def orca_prefix():
    """The prefix holding orca's headers, library and CMake package."""
    return Path(__file__).resolve().parent


def cmeel_prefix():
    """The prefix of the cmeel wheels (Pinocchio, Eigen, ...) orca depends on."""
    import cmeel

    return Path(cmeel.__file__).resolve().parent.parent / "cmeel.prefix"


def cmake_prefix_path():
    """orca's prefix and its dependencies', for CMAKE_PREFIX_PATH."""
    return [str(orca_prefix()), str(cmeel_prefix())]

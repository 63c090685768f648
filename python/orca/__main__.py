"""Command line of the orca package: ``python -m orca --cmake-prefix-path``."""

import argparse
import sys

from . import _paths


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m orca", description=__doc__)
    parser.add_argument(
        "--cmake-prefix-path",
        action="store_true",
        help="print what a C++ project puts on CMAKE_PREFIX_PATH to find_package(orca)",
    )
    args = parser.parse_args(argv)
    if args.cmake_prefix_path:
        print(";".join(_paths.cmake_prefix_path()))
        return 0
    parser.print_help()
    return 0


if __name__ == "__main__":
    sys.exit(main())

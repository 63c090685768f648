"""``python -m orca``: the same command line as ``orca`` (see orca.cli)."""

import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main())

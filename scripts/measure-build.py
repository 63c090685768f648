#!/usr/bin/env python3
"""Compile time and peak memory of every translation unit of the library and
the Python bindings, one at a time, printed as a Markdown table (slowest
first) with the totals.

    python3 scripts/measure-build.py [--build-dir build/measure]

It configures a Release build of the project with the bindings (as pip
builds it) and its compile commands exported, then runs each compile
command alone, without a compiler cache, under /usr/bin/time. Linking is
left out. Run it on an otherwise idle machine: the figures are wall-clock
seconds and the compiler's largest resident set.
"""

import argparse
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def configure(build_dir):
    prefix = subprocess.run(
        [sys.executable, "-m", "cmeel", "cmake"], check=True, capture_output=True, text=True
    ).stdout.strip()
    subprocess.run(
        [
            "cmake", "-S", str(ROOT), "-B", str(build_dir),
            "-DCMAKE_BUILD_TYPE=Release",
            "-DCMAKE_EXPORT_COMPILE_COMMANDS=ON",
            "-DORCA_BUILD_PYTHON=ON",
            f"-DCMAKE_PREFIX_PATH={prefix}",
            f"-DPython_EXECUTABLE={sys.executable}",
            "-DORCA_CCACHE=ORCA_CCACHE-NOTFOUND",  # measure the compiler, not the cache
        ],
        check=True,
        stdout=subprocess.DEVNULL,
    )


def is_precompiled_header(entry):
    return entry["file"].endswith("cmake_pch.hxx.cxx")


def measure(entry):
    """(seconds, peak MiB) of one compile command. An object file is thrown
    away; a precompiled header is kept, for the units that use it."""
    args = shlex.split(entry["command"]) if "command" in entry else list(entry["arguments"])
    # Without the compiler launcher (cmake -E env ... ccache): the compiler alone.
    compiler = next(i for i, arg in enumerate(args) if re.search(r"(\+\+|cc)(-[0-9]+)?$", arg) and "ccache" not in arg)
    args = args[compiler:]
    with tempfile.TemporaryDirectory() as scratch:
        if "-o" in args and not is_precompiled_header(entry):
            args[args.index("-o") + 1] = os.path.join(scratch, "unit.o")
        report = os.path.join(scratch, "time")
        result = subprocess.run(
            ["/usr/bin/time", "-f", "%e %M", "-o", report] + args,
            cwd=entry["directory"],
            capture_output=True,
            text=True,
        )
        if result.returncode != 0:
            sys.exit(f"compiling {entry['file']} failed:\n{result.stderr}")
        seconds, kilobytes = open(report).read().split()[-2:]
    return float(seconds), int(kilobytes) / 1024.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build-dir", default=str(ROOT / "build" / "measure"))
    options = parser.parse_args()
    build_dir = Path(options.build_dir)
    configure(build_dir)
    entries = json.loads((build_dir / "compile_commands.json").read_text())
    # Each target's precompiled header first: its units include it.
    entries.sort(key=lambda entry: not is_precompiled_header(entry))
    rows = []
    for entry in entries:
        path = os.path.relpath(entry["file"], ROOT)
        if is_precompiled_header(entry):
            target = Path(entry["file"]).parent.name.removesuffix(".dir")
            path = f"precompiled header of {target}"
        elif not re.match(r"^(src|python/src)/", path):
            path = "nanobind: " + os.path.basename(entry["file"])  # its library, built with the bindings
        seconds, mib = measure(entry)
        rows.append((seconds, mib, path))
        print(f"{path}: {seconds:.1f} s, {mib:.0f} MiB", file=sys.stderr)
    rows.sort(reverse=True)
    print("| translation unit | seconds | peak memory [MiB] |")
    print("|---|---|---|")
    for seconds, mib, path in rows:
        print(f"| `{path}` | {seconds:.1f} | {mib:.0f} |")
    def of_library(path):
        return path.startswith("src/") or path in ("precompiled header of orca", "precompiled header of orca_dense")

    library = sum(s for s, _, p in rows if of_library(p))
    bindings = sum(s for s, _, p in rows if not of_library(p))
    print(f"\n{len(rows)} translation units: {library:.0f} s for the library, {bindings:.0f} s for the "
          f"bindings and nanobind, {library + bindings:.0f} s in all one at a time; "
          f"the largest peak {max(m for _, m, _ in rows):.0f} MiB.")


if __name__ == "__main__":
    main()

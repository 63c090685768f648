#!/usr/bin/env python3
"""Checks that each module of the library includes only itself and the modules
before it in MODULES, and prints every include that does not.

A module is a folder: include/orca/<module>/ (public headers), src/<module>/
(sources and private headers, included as "<module>/..."), and python/src/
(the bindings, module "python"). Usage: check-module-order.py [--root DIR]
"""

import argparse
import re
import sys
from pathlib import Path

# The dependency order, bottom first: a module may include itself and the
# modules before it, never one after it. A new module is placed here.
MODULES = [
    "common",  # orca::Error, the one type every module throws
    "math",  # weighted norms, constraint functions, SE3 errors, small kernels
    "robot",  # RobotModel: description loading, state, kinematics, dynamics
    "collision",  # convex collision shapes on the robot and in the world, their distances (Coal)
    "servo",  # PID and Cartesian servos turning references into accelerations
    "trajectory",  # reference generators (min-jerk, ...)
    "formulation",  # the optimisation vector's layout and the plain rows objects produce
    "task",  # the task base, its lifecycle, and the concrete tasks
    "constraint",  # the constraint base, the concrete constraints and contacts
    "optim",  # the QP assembler, the reduction, the solver backends
    "strategy",  # the resolution strategies (one level, levels, generalized)
    "controller",  # the Controller: the cycle's order, the registry, the output stage
    "locomotion",  # footstep plans, CoM patterns, walking on top of the controller
    "runtime",  # the real-time loop, the robot interface, the simulated robot
    "configuration",  # YAML: ConfigurationNode, the factory, ControllerConfiguration
    "python",  # the nanobind bindings, python/src
]

SOURCE_SUFFIXES = {".h", ".hh", ".hpp", ".cc", ".cpp", ".cxx"}
UMBRELLA = "include/orca/orca.h"
UMBRELLA_INCLUDE = "orca/orca.h"

PUBLIC_INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*<(orca/([^>]*))>')
PRIVATE_INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*"(([^"/]+)/[^"]*)"')
PRAGMA_ONCE = re.compile(r"^#[ \t]*pragma[ \t]+once$")


def blank_comments(text):
    """The text with its comments replaced by spaces (newlines kept, so line
    numbers stay), string and character literals left as they are."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            end = text.find("\n", i)
            end = n if end < 0 else end
            out.append(" " * (end - i))
            i = end
        elif text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
        elif text.startswith('R"', i) and is_raw_string_prefix(text, i):
            # A raw string: its delimiter, then anything up to )delimiter".
            m = re.match(r'R"([^ ()\\\t\n]{0,16})\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            close = ")" + m.group(1) + '"'
            end = text.find(close, i + m.end())
            end = n if end < 0 else end + len(close)
            out.append(text[i:end])
            i = end
        elif c in "\"'":
            if c == "'" and is_digit_separator(text, i):
                out.append(c)
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            end = min(j + 1, n)
            out.append(text[i:end])
            i = end
        else:
            out.append(c)
            i += 1
    return "".join(out)


def is_raw_string_prefix(text, i):
    """Whether the R at i opens a raw string (R"(...)", also u8R, uR, UR, LR)."""
    j = i
    while j > 0 and (text[j - 1].isalnum() or text[j - 1] == "_"):
        j -= 1
    return text[j:i] in ("", "u8", "u", "U", "L")


def is_digit_separator(text, i):
    """Whether the ' at i separates digits (1'000) rather than opening a character."""
    j = i
    while j > 0 and (text[j - 1].isalnum() or text[j - 1] in "_.'"):
        j -= 1
    return j < i and text[j].isdigit()


def module_of(rel):
    """The module of a file by its path relative to the root, None when it is
    not in a module folder."""
    parts = rel.parts
    if parts[:2] == ("python", "src"):
        return "python"
    if parts[:2] == ("include", "orca") and len(parts) >= 4:
        return parts[2]
    if parts[0] == "src" and len(parts) >= 3:
        return parts[1]
    return None


def forwarded_include(text):
    """The <orca/...> path a forwarding header includes, or None when the
    header holds anything else."""
    lines = [line.strip() for line in blank_comments(text).splitlines()]
    lines = [line for line in lines if line and not PRAGMA_ONCE.match(line)]
    if len(lines) != 1:
        return None
    m = PUBLIC_INCLUDE.match(lines[0])
    return m.group(1) if m and m.group(2).count("/") >= 1 else None


def source_files(root):
    for top in (root / "include" / "orca", root / "src", root / "python" / "src"):
        if top.is_dir():
            yield from sorted(p for p in top.rglob("*") if p.is_file() and p.suffix in SOURCE_SUFFIXES)


def included_module(line, resolve, root, rank):
    """The module an include line reaches and the include as written (with
    where it forwards to), or None when the line includes no module."""
    m = PUBLIC_INCLUDE.match(line)
    if m:
        written, target = f"<{m.group(1)}>", resolve(m.group(1))
        if target != m.group(1):
            written += f", which forwards to <{target}>"
        if target == UMBRELLA_INCLUDE:
            # It brings every module of the library: only the top may use it.
            return MODULES[-2], written
        parts = target.split("/")
        return (parts[1] if len(parts) >= 3 else target), written
    m = PRIVATE_INCLUDE.match(line)
    # A quoted include names a module when it is a path relative to src/.
    if m and m.group(2) not in (".", "..") and (m.group(2) in rank or (root / "src" / m.group(2)).is_dir()):
        return m.group(2), f'"{m.group(1)}"'
    return None


def main(argv=None):
    parser = argparse.ArgumentParser(description="Checks the modules' include order (see MODULES).")
    parser.add_argument("--root", type=Path, default=Path(__file__).resolve().parent.parent,
                        help="the repository root (default: the one holding this script)")
    root = parser.parse_args(argv).root.resolve()
    rank = {m: i for i, m in enumerate(MODULES)}

    files = {}
    for path in source_files(root):
        rel = path.relative_to(root)
        if rel.as_posix() != UMBRELLA:
            files[rel] = path.read_text(encoding="utf-8", errors="replace")

    # Forwarding headers, by include path: the include path they forward to.
    forwards = {}
    for rel, text in files.items():
        if rel.parts[:2] == ("include", "orca"):
            target = forwarded_include(text)
            if target is not None:
                forwards[rel.relative_to("include").as_posix()] = target

    def is_forwarding(rel):
        return rel.parts[0] == "include" and rel.relative_to("include").as_posix() in forwards

    def resolve(include):
        seen = {include}
        while include in forwards and forwards[include] not in seen:
            include = forwards[include]
            seen.add(include)
        return include

    # A folder not in MODULES must be placed in the order. Forwarding headers
    # are left out: they belong to the module they forward to.
    errors = []
    unknown = {}
    for rel in files:
        module = module_of(rel)
        if is_forwarding(rel):
            continue
        if module is None:
            errors.append(f"{rel.as_posix()}: not in a module folder; expected include/orca/<module>/ or src/<module>/")
        elif module not in rank:
            folder = rel.parts[:3] if rel.parts[0] == "include" else rel.parts[:2]
            unknown.setdefault("/".join(folder), module)
    for folder, module in sorted(unknown.items()):
        errors.append(f"{folder}/: module {module} is not in the order; place it in MODULES of "
                      f"scripts/check-module-order.py")

    checked_files = checked_includes = 0
    for rel, text in sorted(files.items()):
        module = module_of(rel)
        if module not in rank or is_forwarding(rel):
            continue
        checked_files += 1
        for number, line in enumerate(blank_comments(text).splitlines(), 1):
            found = included_module(line, resolve, root, rank)
            if found is None:
                continue
            checked_includes += 1
            included, written = found
            where = f"{rel.as_posix()}:{number}: {module} includes {included} ({written})"
            if included not in rank:
                errors.append(f"{where}, which is not a module in the order")
            elif rank[included] > rank[module]:
                errors.append(f"{where}; {module} may include: {', '.join(MODULES[: rank[module] + 1])}")

    summary = (f"{checked_files} files checked, {checked_includes} includes checked, "
               f"{len(forwards)} forwarding headers")
    if errors:
        print("\n".join(errors))
        print(f"module order: {len(errors)} errors ({summary})")
        return 1
    print(f"module order: ok ({summary})")
    return 0


if __name__ == "__main__":
    sys.exit(main())

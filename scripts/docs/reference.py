"""The reference pages of the documentation site, generated at build time:
the YAML types from the registry, the Python API from the bindings'
docstrings, the C++ API from the public headers' comments (cpp_headers.py).

Each function returns {page path under docs/: markdown}; the site's hook
(hooks.py) adds them to the build, the tests read them."""

import enum
import inspect
import re

from cpp_headers import parse_header, public_headers

# The Python modules of the reference: those mirroring the C++ modules, in
# their order, then those written in Python.
BOUND_MODULES = ("math", "robot", "common", "trajectory", "task", "constraint", "optim", "locomotion", "runtime")
PYTHON_ONLY_MODULES = ("scenario", "mujoco_bridge", "log", "viewer")
PYTHON_MODULES = BOUND_MODULES + PYTHON_ONLY_MODULES


def cell(text):
    """Text for one cell of a Markdown table."""
    return text.replace("|", "\\|").replace("\n", " ")


def key_table(keys):
    rows = ["| key | example | default | meaning |", "|---|---|---|---|"]
    for key in keys:
        rows.append(f"| `{cell(key.name)}` | `{cell(key.example)}` | {cell(key.fallback)} | {cell(key.meaning)} |")
    return "\n".join(rows)


def yaml_reference():
    """Every task and constraint type the registry knows, with its keys."""
    from orca.common import Factory

    factory = Factory.instance()
    out = [
        "# YAML reference: tasks and constraints",
        "",
        "Generated from the registry (`orca::common::Factory`): every type a configuration can name in "
        "`type:` under `controller.tasks` or `controller.constraints`, and each key its loader reads. "
        "The `robot` and `controller` keys are in [Configuration](../configuration.md), the scenario's "
        "in [the command line](../cli.md). A test loads every type from the examples below and checks "
        "that its loader reads exactly the keys listed.",
        "",
        "A key written `servo.kp` is `kp` in the map under `servo`. Per-joint lists have one entry per "
        "degree of freedom, in the order of `RobotModel::getJointNames()`; quaternions are `[qw, qx, qy, qz]`.",
        "",
    ]
    for title, types, describe, common in (
        ("Tasks", factory.getTaskTypes(), factory.getTaskDescription, Factory.getCommonTaskKeys()),
        ("Constraints", factory.getConstraintTypes(), factory.getConstraintDescription,
         Factory.getCommonConstraintKeys()),
    ):
        out += [f"## {title}", "", f"Keys every one of the {title.lower()} has, read before its type's own:", "",
                key_table(common), ""]
        for type_name in types:
            description = describe(type_name)
            out += [f"### {type_name}", "", description.summary or "(no description registered)", ""]
            out += [key_table(description.keys) if description.keys else "No keys of its own.", ""]
    return "\n".join(out)


def docstring_lines(doc):
    """A nanobind docstring split into its signature lines and its text."""
    signatures, text = [], []
    lines = (doc or "").splitlines()
    i = 0
    while i < len(lines) and re.match(r"^[A-Za-z_][\w.]*\(.*\)( -> .*)?$", lines[i]):
        signatures.append(lines[i])
        i += 1
    text = "\n".join(lines[i:]).strip()
    # An overloaded function repeats each signature in its numbered list: keep the list.
    return signatures, text


def python_member(name, member, owner):
    """One method, property or function of the Python reference."""
    if isinstance(member, property) or type(member).__name__ == "nb_property" or hasattr(member, "fget"):
        doc = inspect.getdoc(member) or ""
        return [f"- `{name}` (attribute){': ' + cell(doc) if doc else ''}"]
    doc = getattr(member, "__doc__", None) or ""
    if getattr(member, "__module__", "").startswith("orca") and not type(member).__name__.startswith("nb_"):
        try:
            signature = f"{name}{inspect.signature(member)}"
        except (TypeError, ValueError):
            signature = name + "(...)"
        signatures, text = [signature], inspect.getdoc(member) or ""
    else:
        signatures, text = docstring_lines(doc)
        if not signatures:
            signatures = [name + "(...)"]
    out = ["```python"] + signatures + ["```"]
    if text:
        out += ["", text]
    return [f"#### {owner}.{name}".replace("_", "\\_"), ""] + out + [""]


def is_enum(cls):
    return isinstance(cls, type) and (issubclass(cls, enum.Enum) or hasattr(cls, "__members__"))


def python_class(module_name, name, cls):
    full = f"orca.{module_name}.{name}"
    out = [f"### {full}", ""]
    bases = [b.__name__ for b in cls.__bases__ if b.__name__ not in ("object", "nb_object")]
    if bases:
        out += ["Derives from " + ", ".join(f"`{b}`" for b in bases) + ".", ""]
    doc = inspect.getdoc(cls)
    if doc:
        out += [doc, ""]
    if is_enum(cls):
        members = getattr(cls, "__members__", {})
        out += ["Values: " + ", ".join(f"`{m}`" for m in members) + ".", ""]
        return out
    for member_name, member in sorted(vars(cls).items()):
        if member_name.startswith("_") and member_name != "__init__":
            continue
        if not (callable(member) or isinstance(member, (property, staticmethod, classmethod))
                or hasattr(member, "fget")):
            continue
        if isinstance(member, (staticmethod, classmethod)):
            member = member.__func__
        out += python_member(member_name, member, full)
    return out


def public_names(module):
    names = getattr(module, "__all__", None)
    if names is None:
        names = [n for n in dir(module) if not n.startswith("_")]
    return sorted(names)


def python_reference():
    """One page per module of the `orca` package: its classes, their methods
    and the module's functions, with the bindings' docstrings."""
    import importlib

    pages = {}
    python_only = ", ".join(f"`{name}`" for name in PYTHON_ONLY_MODULES)
    index = ["# Python API", "", "The `orca` package: the bound submodules mirror the C++ namespaces "
             f"(`orca.task.CartesianTask` is `orca::task::CartesianTask`); {python_only} are Python. "
             "Generated from the docstrings.", ""]
    for module_name in PYTHON_MODULES:
        module = importlib.import_module(f"orca.{module_name}")
        out = [f"# orca.{module_name}", ""]
        if module.__doc__:
            out += [inspect.cleandoc(module.__doc__), ""]
        classes, functions = [], []
        for name in public_names(module):
            value = getattr(module, name)
            if isinstance(value, type):
                if module_name in PYTHON_ONLY_MODULES and value.__module__ != module.__name__:
                    continue
                classes.append((name, value))
            elif callable(value) and (getattr(value, "__module__", "") or "").startswith(("orca", "_orca")):
                functions.append((name, value))
        for name, cls in classes:
            out += python_class(module_name, name, cls)
        if functions:
            out += ["## Functions", ""]
            for name, function in functions:
                out += python_member(name, function, f"orca.{module_name}")
        pages[f"reference/python/{module_name}.md"] = "\n".join(out)
        summary = inspect.cleandoc(module.__doc__).split("\n\n")[0].replace("\n", " ") if module.__doc__ else ""
        index.append(f"- [orca.{module_name}]({module_name}.md): {summary}")
    pages["reference/python/index.md"] = "\n".join(index) + "\n"
    return pages


def cpp_reference(include_dir):
    """One page per module of the public headers (include/orca/<module>/):
    each class with its header, bases, comment and public members."""
    pages = {}
    modules = {}
    for header in public_headers(include_dir):
        entities = parse_header(header)
        if entities:
            modules.setdefault(header.parent.name, []).append((header, entities))
    index = ["# C++ API", "", "The public headers, `include/orca/<module>/<Class>.h`, module by module "
             "(the order of [the architecture](../../architecture.md)). Generated from the headers' comments; "
             "`#include <orca/orca.h>` brings everything.", ""]
    for module, headers in sorted(modules.items()):
        out = [f"# {module}", ""]
        for header, entities in headers:
            include = header.relative_to(include_dir).as_posix()
            for entity in entities:
                out += [f"## {entity.name}", "", f"`#include <{include}>`", ""]
                out += ["```cpp", entity.declaration, "```", ""]
                if entity.comment:
                    out += [comment_markdown(entity.comment), ""]
                if entity.declaration.startswith("enum"):
                    out += [f"- `{v.declaration}`" + (f": {v.comment}" if v.comment else "") for v in entity.members]
                    out += [""]
                    continue
                out += member_blocks(entity.members)
        pages[f"reference/cpp/{module}.md"] = "\n".join(out)
        names = ", ".join(e.name.split("::")[-1] for _, entities in headers for e in entities)
        index.append(f"- [{module}]({module}.md): {names}")
    pages["reference/cpp/index.md"] = "\n".join(index) + "\n"
    return pages


def member_blocks(members):
    """The public members: those without a comment gathered in one block, each
    commented one in a block of its own followed by its comment."""
    out, plain = [], []

    def flush():
        if plain:
            out.extend(["```cpp"] + plain + ["```", ""])
            plain.clear()

    for member in members:
        if member.comment:
            flush()
            out += ["```cpp", member.declaration, "```", "", comment_markdown(member.comment), ""]
        else:
            plain.append(member.declaration)
    flush()
    return out


def comment_markdown(comment):
    """A header comment as Markdown: indented lines (formulas, examples) as
    preformatted blocks, the rest as paragraphs."""
    out, block = [], []
    for line in comment.splitlines() + [""]:
        if line.startswith("  "):
            block.append(line)
            continue
        if block:
            out += ["", "```text"] + [b[2:] for b in block] + ["```", ""]
            block = []
        out.append(line)
    return "\n".join(out).strip()

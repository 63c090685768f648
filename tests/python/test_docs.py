"""The documentation site's pages and reference.

Every ```python block of a page runs (the blocks of one page in order, in
one namespace, from the repository's root); every ```cpp block that is a
whole program (it has a main) is compiled against the installed package and
run; every ```yaml block with a robot and a controller loads. A block meant
as a fragment is fenced ```text, or ```c++ / ```py to keep its colours. The
references must list every type of the registry and every class of the
public headers and of the Python package."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs"
sys.path.insert(0, str(ROOT / "scripts" / "docs"))
import reference  # noqa: E402

PAGES = sorted(DOCS.rglob("*.md"))
SNIPPET = re.compile(r'^--8<-- "([^"]+)"$', re.M)  # a file of the repository, included by the site
FENCE = re.compile(r"^```(\w[\w+-]*)[^\n]*\n(.*?)^```", re.S | re.M)


def blocks(page, language):
    """The bodies of a page's blocks in `language`, each preceded by as many
    blank lines as the page has above it, so that errors give page lines."""
    text = SNIPPET.sub(lambda m: (ROOT / m.group(1)).read_text(), page.read_text())
    return ["\n" * text.count("\n", 0, m.start(2)) + m.group(2) for m in FENCE.finditer(text)
            if m.group(1) == language]


def page_id(page):
    return page.relative_to(DOCS).as_posix()


PYTHON_PAGES = [p for p in PAGES if blocks(p, "python")]
CPP_PROGRAMS = [(p, i, b) for p in PAGES for i, b in enumerate(blocks(p, "cpp")) if "int main" in b]
YAML_BLOCKS = [(p, i, b) for p in PAGES for i, b in enumerate(blocks(p, "yaml"))]


@pytest.mark.parametrize("page", PYTHON_PAGES, ids=[page_id(p) for p in PYTHON_PAGES])
def test_the_python_of_every_page_runs(page, monkeypatch):
    monkeypatch.chdir(ROOT)
    namespace = {"__name__": "__main__"}  # a page runs like a script
    try:
        for block in blocks(page, "python"):
            exec(compile(block, str(page), "exec"), namespace)
    finally:
        namespace.clear()  # what a page registers in the Factory keeps no controller alive


@pytest.mark.parametrize("page,index,block", YAML_BLOCKS,
                         ids=[f"{page_id(p)}[{i}]" for p, i, _ in YAML_BLOCKS])
def test_the_yaml_of_every_page_loads(page, index, block, tmp_path):
    from orca.common import ConfigurationDocument
    from orca.scenario import Scenario

    document = ConfigurationDocument.fromString(block, page_id(page))
    assert document.problems() == []
    if re.search(r"^robot:", block, re.M) and re.search(r"^controller:", block, re.M):
        path = tmp_path / "page.yaml"
        path.write_text(block)
        assert Scenario.check_file(path) == []


@pytest.mark.skipif(not CPP_PROGRAMS, reason="no C++ program in the pages")
def test_the_cpp_programs_of_the_pages_build_and_run(tmp_path):
    prefix = subprocess.run([sys.executable, "-m", "orca", "--cmake-prefix-path"], check=True,
                            capture_output=True, text=True).stdout.strip()
    cmake = ["cmake_minimum_required(VERSION 3.22)", "project(docs_examples CXX)",
             "set(CMAKE_CXX_STANDARD 17)", "find_package(orca REQUIRED)"]
    names = []
    for page, index, block in CPP_PROGRAMS:
        name = re.sub(r"\W", "_", page_id(page).removesuffix(".md")) + f"_{index}"
        (tmp_path / f"{name}.cc").write_text(block.lstrip("\n"))
        cmake += [f"add_executable({name} {name}.cc)", f"target_link_libraries({name} PRIVATE orca::orca)"]
        names.append(name)
    (tmp_path / "CMakeLists.txt").write_text("\n".join(cmake) + "\n")
    build = tmp_path / "build"
    subprocess.run(["cmake", "-S", str(tmp_path), "-B", str(build), f"-DCMAKE_PREFIX_PATH={prefix}",
                    "-DCMAKE_BUILD_TYPE=Release"], check=True, capture_output=True)
    result = subprocess.run(["cmake", "--build", str(build), "-j", "2"], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout[-4000:] + result.stderr[-4000:]
    for name in names:
        run = subprocess.run([str(build / name)], capture_output=True, text=True, cwd=ROOT, timeout=120)
        assert run.returncode == 0, f"{name}: {run.stdout[-2000:]}{run.stderr[-2000:]}"


def header_classes():
    """Every class and struct defined (not only declared) in a public header,
    found by a pattern independent of the reference's reader."""
    definition = re.compile(r"^\s*(?:template\s*<[^;{]*>\s*)?(?:class|struct)\s+(\w+)\s*(?:final\s*)?(?::[^;{]*)?\{",
                            re.M)
    found = {}
    for header in sorted((ROOT / "include" / "orca").glob("*/*.h")):
        text = re.sub(r"//[^\n]*", "", header.read_text())
        for name in definition.findall(text):
            found.setdefault(name, header)
    return found


def test_every_public_class_is_in_the_cpp_reference():
    pages = reference.cpp_reference(ROOT / "include")
    headings = {line.split("::")[-1] for text in pages.values() for line in text.splitlines()
                if line.startswith("## ")}
    classes = header_classes()
    assert len(classes) > 50
    missing = {name: str(header.relative_to(ROOT)) for name, header in classes.items() if name not in headings}
    assert missing == {}


def test_every_public_python_class_is_in_the_python_reference():
    import importlib

    pages = reference.python_reference()
    for module_name in reference.BOUND_MODULES:
        module = importlib.import_module(f"orca.{module_name}")
        page = pages[f"reference/python/{module_name}.md"]
        for name in dir(module):
            if not name.startswith("_") and isinstance(getattr(module, name), type):
                assert f"### orca.{module_name}.{name}\n" in page, f"orca.{module_name}.{name}"


def test_the_yaml_reference_lists_every_type_and_key_of_the_registry():
    from orca.common import Factory

    factory = Factory.instance()
    page = reference.yaml_reference()
    sections = re.split(r"^### ", page, flags=re.M)
    by_type = {s.split("\n", 1)[0]: s for s in sections[1:]}
    for types, describe in ((factory.getTaskTypes(), factory.getTaskDescription),
                            (factory.getConstraintTypes(), factory.getConstraintDescription)):
        for type_name in types:
            assert type_name in by_type, type_name
            for key in describe(type_name).keys:
                assert f"| `{key.name}` |" in by_type[type_name], f"{type_name}.{key.name}"
    for key in Factory.getCommonTaskKeys() + Factory.getCommonConstraintKeys():
        assert f"| `{key.name}` |" in page


def test_every_key_the_scenarios_read_is_documented():
    """The robot, controller and scenario keys the readers ask for, over
    every scenario that ships, each named in the pages that document them."""
    from orca.scenario import Scenario

    documented = {
        "robot": (DOCS / "configuration.md").read_text(),
        "controller": (DOCS / "configuration.md").read_text(),
        "scenario": (DOCS / "cli.md").read_text(),
    }
    for path in sorted((ROOT / "examples").glob("*.yaml")):
        document = Scenario.from_file(path).document
        for section, page in documented.items():
            assert len(document.knownKeys(section)) >= 5, section
            for key in document.knownKeys(section):
                assert f"`{key}`" in page, f"{section}.{key} (read for {path.name})"

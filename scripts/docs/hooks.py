"""MkDocs hooks of the documentation site (mkdocs.yml): the generated pages
(the references, the changelog), and the equations, written as TeX between
$...$ or $$...$$, rendered by KaTeX at build time (render-math.js), so that
the site shows them with neither a network nor JavaScript."""

import html
import json
import logging
import re
import subprocess
import sys
from pathlib import Path

from mkdocs.exceptions import PluginError
from mkdocs.structure.files import File

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import reference  # noqa: E402

LOG = logging.getLogger("mkdocs.plugins.orca")  # its warnings fail a --strict build
# A page that would fetch a script, a style sheet, a font or a picture from the network.
EXTERNAL = re.compile(r'<(?:script|link|img|iframe)\b[^>]*\b(?:src|href)="(https?:)?//[^"]*"')
KATEX = HERE / "node_modules" / "katex" / "dist"
# What pymdownx.arithmatex (generic mode) leaves of $...$ and $$...$$.
MATH = re.compile(r'<span class="arithmatex">\\\((.*?)\\\)</span>|<div class="arithmatex">\\\[(.*?)\\\]</div>', re.S)


def on_files(files, config):
    root = Path(config["config_file_path"]).parent
    pages = {"reference/yaml.md": reference.yaml_reference(), "changelog.md": changelog(root)}
    pages.update(reference.python_reference())
    pages.update(reference.cpp_reference(root / "include"))
    for path, content in pages.items():
        files.append(File.generated(config, path, content=content))
    if not KATEX.is_dir():
        raise PluginError(f"KaTeX is not installed in {KATEX.parent.parent}: run  npm ci --prefix {HERE}")
    for asset in [KATEX / "katex.min.css"] + sorted((KATEX / "fonts").glob("*.woff2")):
        files.append(File.generated(config, f"assets/katex/{asset.relative_to(KATEX).as_posix()}",
                                    abs_src_path=str(asset)))
    return files


def changelog(root):
    """CHANGELOG.md as a page of the site: its links to docs/ made relative to it."""
    return (root / "CHANGELOG.md").read_text().replace("](docs/", "](")


def on_page_markdown(markdown, page, config, files):
    # The pages of docs/ link the changelog where a reader of the repository finds it.
    return markdown.replace("](../CHANGELOG.md", "](changelog.md")


def on_page_content(content, page, config, files):
    equations = [(html.unescape(m.group(1) or m.group(2)), m.group(2) is not None) for m in MATH.finditer(content)]
    if not equations:
        return content
    result = subprocess.run(["node", str(HERE / "render-math.js")], input=json.dumps(equations),
                            capture_output=True, text=True)
    if result.returncode != 0:
        raise PluginError(f"{page.file.src_uri}: {result.stderr.strip()}")
    rendered = iter(json.loads(result.stdout))
    return MATH.sub(lambda m: next(rendered), content)


def on_post_page(output, page, config):
    for match in EXTERNAL.finditer(output):
        LOG.warning(f"{page.file.src_uri}: the page loads {match.group(0)}; the site must work offline")
    return output

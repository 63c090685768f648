"""The public surface of orca's C++ headers, read for the API reference: each
class, struct, enum and documented free function with its `///` comment and
its public members with theirs.

The headers are clang-formatted and keep to a small subset of C++ at their
surface (namespaces, classes, enums, declarations, inline bodies), which is
all this reader understands; comments keep their line breaks, so that the
formulas they lay out survive."""

import re
from dataclasses import dataclass, field
from pathlib import Path

ACCESS = ("public", "protected", "private")


@dataclass
class Member:
    declaration: str
    comment: str = ""


@dataclass
class Entity:
    name: str  # qualified: orca::task::CartesianTask
    declaration: str  # its head: "class CartesianTask : public GenericTask"
    comment: str = ""
    members: list = field(default_factory=list)


@dataclass
class Scope:
    kind: str  # "namespace", "class" or "enum"
    name: str
    access: str = "public"
    entity: Entity = None


def public_headers(include_dir):
    """Every header under include/orca/<module>/, in order."""
    return sorted(Path(include_dir).glob("orca/*/*.h"))


def strip_body(declaration):
    return re.sub(r"\s+", " ", declaration).strip()


def enum_values(body):
    """An enum's values, each with its comment (/// above it or ///< after it)."""
    values, above = [], []
    for line in body.splitlines():
        code, _, trailing = line.partition("//")
        if not code.strip() and trailing.startswith("/") and not trailing.startswith("/<"):
            above.append(trailing[1:].strip())
            continue
        names = [strip_body(v) for v in code.split(",") if v.strip()]
        for name in names:
            values.append(Member(name, " ".join(above)))
            above = []
        if names and trailing.startswith("/<"):
            values[-1].comment = trailing[2:].strip()
    return values


class Reader:
    def __init__(self, text):
        self.text = text
        self.i = 0
        self.scopes = [Scope("namespace", "")]
        self.entities = []
        self.buffer = ""
        self.pending = []  # the /// lines before the statement being read
        self.comment = ""  # the comment of the statement being read
        self.last_member = None

    # -- helpers ---------------------------------------------------------
    def qualified(self, name):
        parts = [s.name for s in self.scopes if s.name] + [name]
        return "::".join(parts)

    def in_class(self):
        return self.scopes[-1].kind == "class"

    def start_statement(self):
        if not self.buffer.strip():
            self.comment = "\n".join(self.pending)
            self.pending = []

    def skip_braces(self):
        """From just after a '{', to just after its matching '}'; returns the body."""
        depth, start = 1, self.i
        while self.i < len(self.text) and depth:
            c = self.text[self.i]
            if c == "{":
                depth += 1
            elif c == "}":
                depth -= 1
            elif c == "/" and self.text.startswith("//", self.i):
                self.i = self.text.find("\n", self.i)
                continue
            elif c in "\"'":
                end = self.i + 1
                while self.text[end] != c:
                    end += 2 if self.text[end] == "\\" else 1
                self.i = end
            self.i += 1
        return self.text[start:self.i - 1]

    # -- emitting --------------------------------------------------------
    def emit(self, declaration, body=None):
        declaration = strip_body(declaration)
        comment, self.comment = self.comment, ""
        if not declaration or declaration.startswith(("friend ", "static_assert", "extern template")):
            return
        scope = self.scopes[-1]
        if scope.kind == "class":
            if scope.access != "public":
                return
            if re.match(r"^(class|struct)\s+\w+$", declaration):  # a forward declaration
                return
            member = Member(declaration + ";", comment)
            scope.entity.members.append(member)
            self.last_member = member
        elif scope.kind == "namespace" and not re.match(r"^(template\s*<.*>\s*)?(class|struct)\s+\w+$", declaration):
            name = re.sub(r"\(.*", "", declaration).split()[-1].lstrip("*&")
            if declaration.startswith("using "):
                name = declaration.split()[1]
            self.entities.append(Entity(self.qualified(name), declaration + ";", comment))

    def open_scope(self):
        head = strip_body(self.buffer)
        self.buffer = ""
        namespace = re.match(r"^namespace\s*([\w:]*)$", head)
        if namespace:
            self.comment = ""
            self.scopes.append(Scope("namespace", namespace.group(1)))
            return
        kind = re.match(r"^(?:template\s*<.*>\s*)?(enum\s+class|enum|class|struct|union)\s+(\w+)", head)
        if kind and "(" not in head.split(":")[0]:
            name = kind.group(2)
            public = self.in_class() and self.scopes[-1].access != "public"
            if kind.group(1).startswith("enum"):
                entity = Entity(self.qualified(name), head, self.comment)
                entity.members = enum_values(self.skip_braces())
                self.skip_spaces_and(";")
                self.comment = ""
                if not public:
                    self.add_entity(entity)
                return
            entity = Entity(self.qualified(name), head, self.comment)
            self.comment = ""
            if not public:
                self.add_entity(entity)
            default = "private" if kind.group(1) == "class" else "public"
            self.scopes.append(Scope("class", name, default if not public else "hidden", entity))
            return
        # A function body (or a brace initialiser): its declaration is what came before.
        body = self.skip_braces()
        if "(" in head and not re.search(r"=\s*$", head):
            self.emit(head)
            self.skip_spaces_and(";")
        else:
            self.buffer = head + "{" + strip_body(body) + "}"

    def add_entity(self, entity):
        if self.in_class():
            self.scopes[-1].entity.members.append(Member(entity.declaration + " (see below)", ""))
        self.entities.append(entity)

    def skip_spaces_and(self, char):
        j = self.i
        while j < len(self.text) and self.text[j] in " \t":
            j += 1
        if j < len(self.text) and self.text[j] == char:
            self.i = j + 1

    # -- the loop --------------------------------------------------------
    def read(self):
        text = self.text
        while self.i < len(text):
            c = text[self.i]
            if text.startswith("///<", self.i):
                end = text.find("\n", self.i)
                if self.last_member is not None:
                    self.last_member.comment = text[self.i + 4:end].strip()
                self.i = end
            elif text.startswith("///", self.i):
                end = text.find("\n", self.i)
                line = text[self.i + 3:end]
                self.pending.append(line[1:] if line.startswith(" ") else line)
                self.i = end
            elif text.startswith("//", self.i):
                self.i = text.find("\n", self.i)
            elif c == "#" and not self.buffer.strip():
                self.i = text.find("\n", self.i)
            elif c == "\n":
                if not self.buffer.strip() and text.startswith("\n", self.i + 1):
                    self.pending = []  # a blank line: the comment above belongs to no declaration
                self.buffer += " "
                self.i += 1
            elif c == "{":
                self.i += 1
                self.open_scope()
            elif c == "}":
                self.i += 1
                scope = self.scopes.pop()
                self.buffer = ""
                if scope.kind == "class":
                    self.skip_spaces_and(";")
            elif c == ";":
                self.i += 1
                self.emit(self.buffer)
                self.buffer = ""
            elif c == ":" and self.in_class() and self.buffer.strip() in ACCESS and not text.startswith("::", self.i):
                if self.scopes[-1].access != "hidden":
                    self.scopes[-1].access = self.buffer.strip()
                self.buffer = ""
                self.pending = []
                self.i += 1
            else:
                if not c.isspace():
                    self.start_statement()
                    self.last_member = None
                self.buffer += c
                self.i += 1
        return self.entities


def parse_header(path):
    """The entities of one header (none for a forwarding header)."""
    return Reader(Path(path).read_text()).read()

"""The one YAML reader of scenarios, suites and `--set` values.

Safe YAML (PyYAML's SafeLoader) with three guards that plain `yaml.safe_load` lacks:
- a key written twice in one mapping is an error naming the key and both lines (not last-one-wins);
- aliases may not expand the document beyond MAX_EXPANDED_NODES nodes (a few hundred bytes of nested
  aliases otherwise stand for billions of values: the "billion laughs");
- files larger than MAX_FILE_BYTES, folders, devices and unreadable files are one-line errors.
Every failure is a ScenarioError (exit 2) whose message stays short whatever the input.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from .errors import ScenarioError, brief

MAX_EXPANDED_NODES = 100_000  # a scenario has about 100 nodes; the largest suite about 2,000
MAX_FILE_BYTES = 1_000_000


class YamlInputError(Exception):
    """Raised by the loader; turned into a ScenarioError that names the file."""

    def __init__(self, message: str, line: int | None = None):
        super().__init__(message)
        self.line = line


class MalformedYaml(ScenarioError):
    """The text is not YAML at all (as opposed to YAML that breaks a guard)."""


class _Loader(yaml.SafeLoader):
    def compose_document(self):
        node = super().compose_document()
        _check_expansion(node)
        return node

    def compose_mapping_node(self, anchor):
        node = super().compose_mapping_node(anchor)
        first_line: dict = {}
        for key_node, _ in node.value:  # as written: before merge keys (`<<: *base`) are flattened
            if not isinstance(key_node, yaml.ScalarNode) or key_node.tag == "tag:yaml.org,2002:merge":
                continue  # a list or mapping as key: the scenario loader rejects it by type
            key = (key_node.tag, key_node.value)
            mark = key_node.start_mark
            if key in first_line:
                (line, column) = first_line[key]
                where = (f"lines {line} and {mark.line + 1}" if line != mark.line + 1
                         else f"line {line}, columns {column} and {mark.column + 1}")
                raise YamlInputError(f"key {brief(key_node.value)} is written twice ({where}); keep one",
                                     mark.line + 1)
            first_line[key] = (mark.line + 1, mark.column + 1)
        return node


def _check_expansion(root) -> None:
    """Count the nodes the document stands for with aliases expanded, without expanding them; an
    alias inside its own anchor (a value that contains itself) is refused too."""
    if root is None:
        return
    size: dict[int, int] = {}
    open_nodes: set[int] = set()  # on the current path: meeting one again is a cycle
    stack = [(root, False)]
    while stack:
        node, children_done = stack.pop()
        key = id(node)
        if key in size:
            continue
        children = []
        if isinstance(node, yaml.SequenceNode):
            children = node.value
        elif isinstance(node, yaml.MappingNode):
            children = [n for pair in node.value for n in pair]
        if children_done:
            open_nodes.discard(key)
            total = 1 + sum(size[id(c)] for c in children)
            size[key] = total
            if total > MAX_EXPANDED_NODES:
                raise YamlInputError(f"aliases expand the document beyond {MAX_EXPANDED_NODES} values "
                                     "(an alias bomb?); write the values out", node.start_mark.line + 1)
            continue
        if key in open_nodes:
            raise YamlInputError("an alias refers to a value that contains it (a recursive alias)",
                                 node.start_mark.line + 1)
        open_nodes.add(key)
        stack.append((node, True))
        for child in children:
            if id(child) in open_nodes:
                raise YamlInputError("an alias refers to a value that contains it (a recursive alias)",
                                     child.start_mark.line + 1)
            if id(child) not in size:
                stack.append((child, False))


def loads(text: str, where: str = "<text>") -> Any:
    """Parse YAML text with the guards; errors are ScenarioError lines starting with `where`."""
    try:
        return yaml.load(text, Loader=_Loader)  # noqa: S506 (a SafeLoader subclass)
    except YamlInputError as exc:
        at = f" (line {exc.line})" if exc.line else ""
        raise ScenarioError(f"{where}{at}: {exc}") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        at = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        problem = getattr(exc, "problem", None) or "invalid YAML"
        raise MalformedYaml(f"{where}: malformed YAML{at}: {brief(problem, 120)}") from None
    except RecursionError:
        raise ScenarioError(f"{where}: YAML nested too deeply") from None
    except ValueError as exc:  # e.g. an integer of more than 4300 digits
        raise ScenarioError(f"{where}: a value cannot be read ({brief(str(exc), 120)})") from None


def read_text(path: Path, what: str) -> str:
    """The file's text, or a ScenarioError saying why it cannot be read."""
    path = Path(path)
    try:
        if path.is_dir():
            raise ScenarioError(f"{path}: is a folder, not a {what} file")
        if not path.exists():
            raise ScenarioError(f"{path}: {what} file not found")
        if not path.is_file():
            raise ScenarioError(f"{path}: not a regular file (a device or pipe?); give a {what} YAML file")
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise ScenarioError(f"{path}: {size} bytes; a {what} file may have at most {MAX_FILE_BYTES}")
        raw = path.read_bytes()
    except OSError as exc:  # PermissionError, a name too long, a broken mount...
        raise ScenarioError(f"{path}: cannot read the {what} file ({exc.strerror or type(exc).__name__})") from None
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError:
        raise ScenarioError(f"{path}: not a text file (UTF-8 YAML expected)") from None


def read_yaml_mapping(path: Path, what: str, expected: str) -> dict:
    """Parse a YAML file whose top level must be a mapping; every failure is one ScenarioError line."""
    path = Path(path)
    data = loads(read_text(path, what), str(path))
    if not isinstance(data, dict):
        raise ScenarioError(f"{path}: expected a mapping of {expected}")
    return data

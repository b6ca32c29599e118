"""The glGet state table (registry/gl_state.xml): which state a context answers, how it is
asked and how many values it has, checked against the registry model it names."""

import os
from dataclasses import dataclass

from .errors import GenError
from .xmltree import parse_file

# How each type is asked (the glGet command) and printed.
STATE_TYPES = {
    "bool": "glGetBooleanv",
    "int": "glGetIntegerv",
    "enum": "glGetIntegerv",
    "bitmask": "glGetIntegerv",
    "name": "glGetIntegerv",
    "int64": "glGetInteger64v",
    "float": "glGetFloatv",
}

# The most values one state may have: the shim asks into a buffer this large.
MAX_COUNT = 64
# The most indices a state may name as a number (indexed="3": the compute work group's axes).
MAX_INDICES = 32


@dataclass
class StateEntry:
    name: str
    value: int
    type: str
    count: int          # 0: the value of count_state
    count_state: str | None
    table: str
    line: int
    indexed_by: str | None = None  # the single int state that holds how many indices it has
    index_count: int = 0           # else a fixed number of indices (0: not indexed so)
    plain: bool = True             # False: asked only per index (glGet*v alone refuses it)


def parse_state_table(path, registry):
    """The entries of `path` in file order. Every name must be a GL enum of `registry`;
    a count is a number (1 to MAX_COUNT) or an int state of an earlier entry."""
    display = os.path.basename(path)
    root = parse_file(path, display)
    if root.tag != "states":
        raise GenError(f"the root element is <{root.tag}>, not <states>", file=display, line=root.line)
    entries, seen = [], {}
    for table in root.findall("table"):
        title = table.get("name")
        if not title or '"' in title or "\\" in title:
            raise GenError("<table> needs a name without quotes or backslashes (it becomes a C string)",
                           file=display, line=table.line)
        for node in table.findall("state"):
            entries.append(_entry(node, title, registry, seen, display))
            seen[entries[-1].name] = entries[-1]
    if not entries:
        raise GenError("no <state> in any <table>", file=display, line=root.line)
    for entry in entries:  # an index limit may be listed anywhere in the table
        if entry.index_count:
            continue
        limit = seen.get(entry.indexed_by) if entry.indexed_by else None
        if entry.indexed_by and (limit is None or limit.type != "int" or limit.count != 1):
            raise GenError(f"indexed {entry.indexed_by!r} is no single int state of the table",
                           file=display, line=entry.line, element=f"<state {entry.name}>")
    return entries


def _entry(node, table, registry, seen, display):
    name, type_, count = node.get("name"), node.get("type"), node.get("count")
    where = dict(file=display, line=node.line, element=f"<state {name}>")
    if not name or not type_ or not count:
        raise GenError("<state> needs name, type and count", **where)
    if name in seen:
        raise GenError(f"{name} is listed twice (first on line {seen[name].line})", **where)
    enum = registry.enum(name, "gl")
    value = enum.int_value() if enum else None
    if value is None:
        raise GenError(f"{name} is no GL enum of the registry", **where)
    if type_ not in STATE_TYPES:
        raise GenError(f"unknown type {type_!r} (expected one of {', '.join(STATE_TYPES)})", **where)
    indexed, plain = node.get("indexed"), node.get("plain", "yes")
    if plain not in ("yes", "no"):
        raise GenError(f"plain is yes or no, not {plain!r}", **where)
    if plain == "no" and not indexed:
        raise GenError("a state asked only per index (plain=\"no\") needs indexed", **where)
    index_count = 0
    if indexed and indexed.isdigit():
        index_count, indexed = int(indexed), None
        if not 1 <= index_count <= MAX_INDICES:
            raise GenError(f"indexed {index_count} is not between 1 and {MAX_INDICES}", **where)
    if count.isdigit():
        if not 1 <= int(count) <= MAX_COUNT:
            raise GenError(f"count {count} is not between 1 and {MAX_COUNT}", **where)
        return StateEntry(name, value, type_, int(count), None, table, node.line, indexed, index_count, plain == "yes")
    if indexed or index_count:
        raise GenError("an indexed state needs a count that is a number", **where)
    counted_by = seen.get(count)
    if counted_by is None or counted_by.type != "int" or counted_by.count != 1:
        raise GenError(f"count {count!r} is neither a number nor a single int state listed before", **where)
    return StateEntry(name, value, type_, 0, count, table, node.line)

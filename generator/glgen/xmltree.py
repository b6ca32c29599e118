"""A small XML tree with line numbers, built on expat.

ElementTree does not keep source lines, and every error message must name one.
"""

import xml.parsers.expat

from .errors import GenError


class Node:
    __slots__ = ("tag", "attrib", "children", "text", "tail", "line")

    def __init__(self, tag, attrib, line):
        self.tag = tag
        self.attrib = attrib
        self.children = []
        self.text = ""
        self.tail = ""
        self.line = line

    def get(self, key, default=None):
        return self.attrib.get(key, default)

    def find(self, tag):
        for child in self.children:
            if child.tag == tag:
                return child
        return None

    def findall(self, tag):
        return [child for child in self.children if child.tag == tag]

    def itertext(self):
        """All character data below this node, in document order."""
        yield self.text
        for child in self.children:
            yield from child.itertext()
            yield child.tail


def parse_file(path, display_name=None):
    """Parses `path`; raises GenError naming the file and line on bad XML."""
    name = display_name or path
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise GenError(f"cannot read: {e.strerror}", file=name)
    return parse_bytes(data, name)


def parse_bytes(data, name):
    parser = xml.parsers.expat.ParserCreate()
    stack = []
    root = []

    def start(tag, attrib):
        node = Node(tag, attrib, parser.CurrentLineNumber)
        if stack:
            stack[-1].children.append(node)
        else:
            root.append(node)
        stack.append(node)

    def end(_tag):
        stack.pop()

    def chars(data):
        if not stack:
            return
        top = stack[-1]
        if top.children:
            top.children[-1].tail += data
        else:
            top.text += data

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = chars
    parser.buffer_text = True
    try:
        parser.Parse(data, True)
    except xml.parsers.expat.ExpatError as e:
        what = xml.parsers.expat.ErrorString(e.code)
        if stack:
            open_node = stack[-1]
            raise GenError(f"truncated or malformed XML ({what}); <{open_node.tag}> opened "
                           f"at line {open_node.line} is not closed",
                           file=name, line=e.lineno, element=f"<{open_node.tag}>")
        raise GenError(f"not XML ({what})", file=name, line=e.lineno)
    except (LookupError, ValueError) as e:  # an encoding expat does not know
        raise GenError(f"not XML ({e})", file=name, line=parser.CurrentLineNumber)
    return root[0]

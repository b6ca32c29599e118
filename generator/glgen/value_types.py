"""The typed parameter model: what each parameter and return value of a command holds.

The registry spells types as C text (`const GLchar *const*string`); this reads each one once,
after parsing, into a ValueType that says what the value is (an enum of a group, a bitmask,
a float, a string, strings counted by another parameter, a pointer, ...), so that no emitter
classifies C text itself: the tracer's argument kinds (emit_spyglass), glremote's calls and
the debugger's conditions on named arguments all read the same model.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

FLOATS = {"GLfloat", "GLclampf", "float"}
DOUBLES = {"GLdouble", "GLclampd", "double"}
BOOLEANS = {"GLboolean", "EGLBoolean", "Bool"}
ENUMS = {"GLenum", "EGLenum"}
BITFIELDS = {"GLbitfield"}
SIGNED = {"GLint", "GLsizei", "GLshort", "GLbyte", "GLint64", "GLint64EXT", "GLintptr",
          "GLintptrARB", "GLsizeiptr", "GLsizeiptrARB", "GLfixed", "GLclampx", "EGLint",
          "EGLAttrib", "EGLAttribKHR", "int", "int32_t", "int64_t", "long", "Status",
          "GLvdpauSurfaceNV", "short", "signed char"}
UNSIGNED = {"GLuint", "GLubyte", "GLushort", "GLuint64", "GLuint64EXT", "GLhalfNV",
            "GLhandleARB", "EGLTime", "unsigned int", "unsigned long", "unsigned",
            "uint32_t", "uint64_t", "unsigned char", "unsigned short"}
CHARS = {"GLchar", "GLcharARB", "char", "GLubyte"}

# The kinds of value, in the order they are tried.
KINDS = ("void", "bitmask", "enum", "bool", "float", "double", "enum_int", "int", "uint",
         "pointer", "opaque", "string", "strings")


@dataclass(frozen=True)
class ValueType:
    """What one parameter or return value holds."""
    kind: str                 # one of KINDS: "enum_int" is an integer type that holds a
                              # group's enums (glTexImage2D's internalformat); "opaque" a
                              # scalar of a type the model cannot read (Window, XID)
    base: str                 # the named type: GLenum, GLchar, Window
    pointer_depth: int
    const: bool               # const anywhere in the declaration
    group: str | None         # the registry's enum group, if any
    count_index: int | None = None  # "strings": the parameter that counts them


def value_type(registry, text, ptype, group, length=None, param_names=()):
    """The ValueType of a declaration without its name (`text`), given its <ptype>, its
    group and its len attribute; `param_names` are the command's parameters, in order."""
    if text.strip() == "void":
        return ValueType("void", "void", 0, False, None)
    depth = text.count("*")
    words = re.sub(r"\bconst\b", "", text).replace("struct", "").replace("*", " ").split()
    base = ptype or " ".join(words)
    const = "const" in text
    return ValueType(_kind(registry, depth, ptype, base, text, group, length, param_names), base, depth,
                     const, group, _count_index(depth, base, text, length, param_names))


def _kind(registry, depth, ptype, base, text, group, length, param_names):
    if depth == 0:
        bitmask_group = group and registry.groups.get(group) and registry.groups[group].bitmask
        if ptype in BITFIELDS or (bitmask_group and ptype in ENUMS | SIGNED | UNSIGNED):
            return "bitmask"
        if ptype in ENUMS:
            return "enum"
        if ptype in BOOLEANS:
            return "bool"
        if base in FLOATS:
            return "float"
        if base in DOUBLES:
            return "double"
        if group and (ptype in SIGNED or ptype in UNSIGNED):
            return "enum_int"
        if base in SIGNED:
            return "int"
        if base in UNSIGNED:
            return "uint"
        if ptype and _is_pointer_type(registry, ptype):
            return "pointer"
        return "opaque"
    if depth == 1 and "const" in text and base in CHARS:
        return "string"
    if _count_index(depth, base, text, length, param_names) is not None:
        return "strings"
    return "pointer"


def _count_index(depth, base, text, length, param_names):
    """Strings (const char *const *) counted by another parameter: its index."""
    if depth == 2 and text.count("const") >= 1 and base in CHARS and length in param_names:
        return list(param_names).index(length)
    return None


def _is_pointer_type(registry, ptype):
    t = registry.type_named(ptype)
    return t is not None and ("*" in t.text or "(" in t.text or t.placeholder
                              and ptype.startswith("EGLNative"))


def attach_value_types(registry):
    """Gives every parameter its `value` and every command its `return_value`."""
    for cmd in registry.commands.values():
        names = [p.name for p in cmd.params]
        for p in cmd.params:
            p.value = value_type(registry, p.text[: p.text.rfind(p.name)] if p.name else p.text, p.ptype,
                                 p.group, p.length, names)
        cmd.return_value = value_type(registry, cmd.return_type, cmd.return_ptype, cmd.return_group)

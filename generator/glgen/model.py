"""The normalized API model that every emitter reads.

Plain data classes only; parse.py builds them, select.py filters them.
Everything keeps its source location so later checks can report it.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class Location:
    file: str
    line: int

    def __str__(self):
        return f"{self.file}:{self.line}"


@dataclass
class Type:
    name: str
    text: str                 # the C declaration, with <apientry/> as APIENTRY
    api: str | None           # None: every API
    requires: str | None
    loc: Location
    is_include: bool = False  # a "#include <...>" or other preprocessor block
    placeholder: bool = False  # declared elsewhere (X11 types, khrplatform)


@dataclass
class Enum:
    name: str
    value: str                # as spelled in the registry
    groups: list[str]
    api: str | None
    namespace: str
    suffix: str | None        # "u", "ull": a typed literal
    alias: str | None
    loc: Location

    def int_value(self):
        """The numeric value, or None for expressions like EGL_CAST(...)."""
        text = self.value
        try:
            return int(text, 0)
        except ValueError:
            pass
        if text.startswith("((") or "CAST" in text:
            import re
            m = re.search(r"(-?(?:0x[0-9A-Fa-f]+|\d+))\)*$", text)
            if m:
                return int(m.group(1), 0)
        return None


@dataclass
class Param:
    name: str
    text: str                 # full C declaration of the parameter
    ptype: str | None         # the registry type named by <ptype>, if any
    group: str | None
    length: str | None        # the registry's len attribute
    cls: str | None           # the registry's class attribute (object kind)
    value: object = None      # what it holds: a value_types.ValueType, set after parsing

    @property
    def base_type(self):
        """The declaration without the parameter name."""
        return self.text[: self.text.rfind(self.name)].strip() if self.name else self.text

    @property
    def pointer_depth(self):
        return self.text.count("*")


@dataclass
class Command:
    name: str
    return_type: str          # C text, e.g. "const GLubyte *"
    return_ptype: str | None
    return_group: str | None
    params: list[Param]
    namespace: str            # "GL", "GLX", "EGL", "OSMesa"
    alias: str | None
    loc: Location
    return_value: object = None  # a value_types.ValueType, set after parsing


@dataclass
class Requirement:
    """One <require> or <remove> block of a feature or extension."""
    kind: str                 # "require" or "remove"
    profile: str | None
    api: str | None
    commands: list[str]
    enums: list[str]
    types: list[str]
    conditional: bool         # "Supported only if ..." blocks: not needed for the flag
    loc: Location


@dataclass
class Feature:
    name: str                 # GL_VERSION_4_6
    api: str                  # gl, glx, egl, osmesa, gles2, ...
    number: tuple[int, int]
    requirements: list[Requirement]
    loc: Location


@dataclass
class Extension:
    name: str
    supported: list[str]      # APIs, e.g. ["gl", "glcore"]
    requirements: list[Requirement]
    loc: Location

    @property
    def api_prefix(self):
        return self.name.split("_", 1)[0]


@dataclass
class EnumGroup:
    name: str
    bitmask: bool
    members: list[str] = field(default_factory=list)


@dataclass
class Registry:
    """The whole model: everything parsed from every registry file."""
    types: dict[tuple[str, str | None], Type] = field(default_factory=dict)
    type_order: list[Type] = field(default_factory=list)
    enums: dict[tuple[str, str | None], Enum] = field(default_factory=dict)
    enum_order: list[Enum] = field(default_factory=list)
    groups: dict[str, EnumGroup] = field(default_factory=dict)
    commands: dict[str, Command] = field(default_factory=dict)
    features: list[Feature] = field(default_factory=list)
    extensions: dict[str, Extension] = field(default_factory=dict)
    files: list[str] = field(default_factory=list)

    def enum(self, name, api=None):
        """The enum definition for `api`, falling back to the API-neutral one."""
        return self.enums.get((name, api)) or self.enums.get((name, None))

    def type_named(self, name, api=None):
        return self.types.get((name, api)) or self.types.get((name, None))

"""The registry read independently of glgen, with xml.etree only and no code of
the generator: per version and extension, the commands a context of one
profile needs for it (the loader oracle), and the value of each enum name (the
trace oracles).

Rules, from the registry's schema (readme.pdf of the Khronos registry):
- a <feature> requires its own commands; <remove profile="core"> takes commands
  out of a core context from that version on, and a later <require> may bring
  them back (GL 4.3 restores glGetPointerv);
- a <require>/<remove> with api= or profile= applies only to that API/profile;
- an <extension> belongs to the APIs its supported="a|b" names ("glcore" is
  the GL core profile);
- a <require> whose comment says it is "supported only if" another extension
  is present (or "depends on" one) is part of that other extension's support,
  not of this one's, so it does not decide this one.
And the project's two additions, for the units of GLEW 2.2:
- an extension gl.xml lists for GL ES only (supported="gles2", ...) is a GL
  unit too, needing what its ES requirements name, as GLEW 2.2 counts it;
- a supplement's <extension name="X" extends="true"> adds its requirements to
  the X an earlier file defines.
"""
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

PROFILE_NAMES = {"compat": "compatibility", "core": "core"}
_CONDITIONAL = re.compile(r"supported only if|depends on", re.IGNORECASE)


@dataclass
class Unit:
    name: str
    api: str
    version: tuple | None          # (major, minor) for a feature, None for an extension
    commands: list = field(default_factory=list)


def _applies(element, api, profile):
    return (element.get("api") in (None, api)
            and element.get("profile") in (None, PROFILE_NAMES[profile]))


def _commands(block):
    return [c.get("name") for c in block.findall("command")]


GLES_APIS = {"gles1", "gles2", "glsc2"}


def _extensions(roots):
    """name -> (supported APIs, [require/remove blocks]), extending blocks included."""
    out = {}
    for root in roots:
        for ext in root.iter("extension"):
            name, blocks = ext.get("name"), list(ext)
            if ext.get("extends") == "true":
                out[name][1].extend(blocks)
            else:
                out[name] = (set((ext.get("supported") or "").split("|")), blocks)
    return out


def read_units(paths, api, profile, context_version):
    """Units of `api` ("gl", "glx", "egl") for a context of `profile`
    ("compat"|"core") and `context_version`, each with the commands its flag
    needs in such a context. `paths`: one registry file, or several merged."""
    roots = [ET.parse(p).getroot() for p in ([paths] if isinstance(paths, str) else paths)]
    units = {}
    features = sorted((f for root in roots for f in root.iter("feature") if f.get("api") == api),
                      key=lambda f: tuple(int(x) for x in f.get("number").split(".")))

    # What a context of this version and profile has: requires add, removes take away.
    present = set()
    for f in features:
        if tuple(int(x) for x in f.get("number").split(".")) > context_version:
            break
        for block in f:
            if block.tag in ("require", "remove") and _applies(block, api, profile):
                names = set(_commands(block))
                present = present | names if block.tag == "require" else present - names

    for f in features:
        version = tuple(int(x) for x in f.get("number").split("."))
        own = []
        for block in f.findall("require"):
            if _applies(block, api, profile):
                own += [c for c in _commands(block) if c not in own]
        if version <= context_version:
            own = [c for c in own if c in present]
        units[f.get("name")] = Unit(f.get("name"), api, version, own)

    tags = {"gl": {"gl", "glcore"}}.get(api, {api})
    for name, (supported, blocks) in _extensions(roots).items():
        if tags & supported:
            applies = lambda block: _applies(block, api, profile)  # noqa: E731
        elif api == "gl" and GLES_APIS & supported:
            applies = lambda block: block.get("api") in (None, *GLES_APIS)  # noqa: E731
        else:
            continue
        own = []
        for block in blocks:
            if (block.tag == "require" and applies(block)
                    and not _CONDITIONAL.search(block.get("comment") or "")):
                own += [c for c in _commands(block) if c not in own]
        units[name] = Unit(name, api, None, own)
    return units


def read_enum_values(*paths):
    """Every <enum name= value=> of the given registry files: name -> int."""
    values = {}
    for path in paths:
        for enum in ET.parse(path).getroot().iter("enum"):
            name, value = enum.get("name"), enum.get("value")
            if name and value:
                try:
                    values.setdefault(name, int(value, 0))
                except ValueError:
                    pass  # a value written as an expression (none in use)
    return values

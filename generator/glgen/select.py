"""select: the part of the model that one product needs.

A Selection names the API set, the GL version and profile, and the extension
list; it resolves which commands, enums and types that brings in, honouring
per-profile <require>/<remove> blocks and per-API requirements.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .errors import GenError

# Desktop-GL window-system APIs that travel with the GL API in one product.
DEFAULT_APIS = ("gl", "glx", "egl", "osmesa")

# The command line says compat; the registry's profile attribute says compatibility.
REGISTRY_PROFILE = {"compat": "compatibility", "core": "core"}

# The GL ES APIs of gl.xml. GLEW 2.2 includes the extensions gl.xml lists for
# them only among its GL units (a desktop context may report some), and so
# does a selection asked for with gles_extensions.
GLES_APIS = ("gles1", "gles2", "glsc2")


@dataclass
class Unit:
    """A selected feature or extension, with its effective requirements."""
    name: str
    api: str
    is_feature: bool
    number: tuple[int, int] | None
    commands: list[str]           # every command this unit brings in
    flag_commands: list[str]      # the ones that must resolve for its flag
    enums: list[str]
    types: list[str]


@dataclass
class Selection:
    registry: object
    apis: list[str]
    gl_version: tuple[int, int]
    profile: str
    features: list[Unit] = field(default_factory=list)
    extensions: list[Unit] = field(default_factory=list)
    commands: list[str] = field(default_factory=list)    # sorted, unique
    removed: set[str] = field(default_factory=set)

    def units(self, api=None):
        return [u for u in self.features + self.extensions if api is None or u.api == api]

    def command(self, name):
        return self.registry.commands[name]


def parse_version(text):
    try:
        major, minor = text.split(".")
        return int(major), int(minor)
    except ValueError:
        raise GenError(f"bad version {text!r}, expected MAJOR.MINOR", element="--version")


def select(registry, apis=None, version=None, profile="compat", extensions=None, gles_extensions=False):
    present = {f.api for f in registry.features}
    apis = [a for a in (apis or DEFAULT_APIS) if a in present or apis]
    for api in apis:
        if api not in present:
            raise GenError(f"no feature of API '{api}' in the registry "
                           f"(known: {', '.join(sorted(present))})", element="--api")
    if profile not in ("compat", "core"):
        raise GenError(f"unknown profile {profile!r}, expected compat or core", element="--profile")

    gl_versions = sorted(f.number for f in registry.features if f.api == "gl")
    gl_version = gl_versions[-1] if gl_versions else (0, 0)
    if version is not None:
        gl_version = parse_version(version) if isinstance(version, str) else version
        if "gl" in apis and gl_version not in gl_versions:
            raise GenError(f"GL {gl_version[0]}.{gl_version[1]} is not in the registry",
                           element="--version")

    sel = Selection(registry=registry, apis=apis, gl_version=gl_version, profile=profile)

    # Features apply in version order: a later one may require again what an
    # earlier one removed from the profile (GL 4.3 core brings glGetPointerv back).
    ever, present = set(), set()
    for f in sorted(registry.features, key=lambda f: (f.api, f.number)):
        if f.api not in apis or (f.api == "gl" and f.number > gl_version):
            continue
        sel.features.append(_unit(f.name, f.api, True, f.number, f.requirements, profile))
        for req in f.requirements:
            if not _applies(req, f.api, profile):
                continue
            names = set(req.commands) | set(req.enums)
            if req.kind == "require":
                ever |= names
                present |= names
            else:
                present -= names
    sel.removed = ever - present

    wanted = None if extensions is None else set(extensions)
    if wanted is not None:
        unknown = sorted(wanted - registry.extensions.keys())
        if unknown:
            raise GenError(f"unknown extension '{unknown[0]}'", element="--extensions")
    for name in sorted(registry.extensions):
        ext = registry.extensions[name]
        api = _extension_api(ext, apis, profile)
        requirement_apis = None  # those of the unit's own API
        # Only extensions of no GL profile at all: a gl-only one stays out of a core selection.
        es_only = not {"gl", "glcore"} & set(ext.supported) and bool(set(GLES_APIS) & set(ext.supported))
        if api is None and gles_extensions and "gl" in apis and es_only:
            api, requirement_apis = "gl", GLES_APIS
        if api is None or (wanted is not None and name not in wanted):
            if wanted is not None and name in wanted and api is None:
                raise GenError(f"extension '{name}' is not supported by the selected "
                               f"API/profile", element="--extensions")
            continue
        sel.extensions.append(_unit(name, api, False, None, ext.requirements, profile, requirement_apis))

    # Extensions bring back what they require, even if a version removed it.
    sel.removed -= {n for u in sel.extensions for n in u.commands + u.enums}
    for unit in sel.units():
        unit.commands = [c for c in unit.commands if c not in sel.removed]
        unit.flag_commands = [c for c in unit.flag_commands if c not in sel.removed]
        unit.enums = [e for e in unit.enums if e not in sel.removed]
    sel.commands = sorted({c for u in sel.units() for c in u.commands})
    return sel


def _extension_api(ext, apis, profile):
    """The selected API this extension belongs to, or None."""
    for api in apis:
        tags = {"gl": ("glcore",) if profile == "core" else ("gl",)}.get(api, (api,))
        if any(t in ext.supported for t in tags):
            return api
    return None


def _applies(req, api, profile):
    return req.profile in (None, REGISTRY_PROFILE[profile]) and req.api in (None, api)


def _unit(name, api, is_feature, number, requirements, profile, requirement_apis=None):
    """requirement_apis: for a GL ES extension taken as a GL unit, the ES APIs
    whose requirements (of any ES profile) it brings in."""
    commands, flag_commands, enums, types = [], [], [], []
    for req in requirements:
        applies = (req.api in (None, *requirement_apis) if requirement_apis
                   else _applies(req, api, profile))
        if req.kind != "require" or not applies:
            continue
        for c in req.commands:
            if c not in commands:
                commands.append(c)
            if not req.conditional and c not in flag_commands:
                flag_commands.append(c)
        enums += [e for e in req.enums if e not in enums]
        types += [t for t in req.types if t not in types]
    return Unit(name=name, api=api, is_feature=is_feature, number=number, commands=commands,
                flag_commands=flag_commands, enums=enums, types=types)

"""parse: registry XML files -> one Registry model.

Any number of files in the Khronos registry schema are merged; names must be
unique across them (per API for enums and types). References are checked once
all files are read, so a supplement may use types from gl.xml.
"""

import os
import re

from . import model as m
from .errors import GenError
from .value_types import attach_value_types
from .xmltree import parse_file

# A <require> with such a comment only applies when another extension is
# present, so its commands must not decide the extension's own flag.
_CONDITIONAL = re.compile(r"\b(only if|depends on)\b", re.IGNORECASE)


class _FileParser:
    def __init__(self, registry, path, name):
        self.reg = registry
        self.path = path
        self.name = name

    def loc(self, node):
        return m.Location(self.name, node.line)

    def fail(self, node, element, message):
        raise GenError(message, file=self.name, line=node.line, element=element)

    def run(self):
        root = parse_file(self.path, self.name)
        if root.tag != "registry":
            self.fail(root, f"<{root.tag}>", "root element must be <registry>")
        # The sections <registry> may hold; anything else (comments, vendor
        # ids, or a <command> out of its <commands>) is skipped, as before,
        # but never handed to the parser of an inner element.
        sections = {"types": self._types, "enums": self._enums, "groups": self._groups,
                    "commands": self._commands, "feature": self._feature, "extensions": self._extensions}
        for child in root.children:
            handler = sections.get(child.tag)
            if handler:
                handler(child)

    # --- types -------------------------------------------------------------

    def _types(self, node):
        for t in node.findall("type"):
            self._type(t)

    def _type(self, node):
        pieces = [node.text]
        name = node.get("name")
        for child in node.children:
            if child.tag == "apientry":
                pieces.append("APIENTRY")
            else:
                pieces.append("".join(child.itertext()))
                if child.tag == "name":
                    name = name or "".join(child.itertext())
            pieces.append(child.tail)
        if not name:
            self.fail(node, "<type>", "type has no name")
        text = "".join(pieces).strip()
        api = node.get("api")
        t = m.Type(name=name, text=text, api=api, requires=node.get("requires"),
                   loc=self.loc(node), is_include=text.startswith("#"),
                   placeholder=not text)
        # A placeholder only says "declared elsewhere"; it never conflicts
        # with the real definition, whichever file comes first.
        first = self.reg.types.get((name, api))
        if first is not None and (t.placeholder or first.placeholder):
            if first.placeholder and not t.placeholder:
                self.reg.types[(name, api)] = t
                self.reg.type_order.append(t)
            return
        self._define(self.reg.types, (name, api), t, node, f"<type {name}>")
        self.reg.type_order.append(t)

    # --- enums -------------------------------------------------------------

    def _enums(self, node):
        namespace = node.get("namespace", "")
        block_group = node.get("group")
        bitmask = node.get("type") == "bitmask"
        if block_group:
            self._group(block_group).bitmask |= bitmask
        for e in node.findall("enum"):
            name, value = e.get("name"), e.get("value")
            if not name or value is None:
                self.fail(e, "<enum>", "enum needs both name and value")
            groups = [g for g in (e.get("group") or "").split(",") if g]
            enum = m.Enum(name=name, value=value, groups=groups, api=e.get("api"),
                          namespace=namespace, suffix=e.get("type"),
                          alias=e.get("alias"), loc=self.loc(e))
            self._define(self.reg.enums, (name, enum.api), enum, e, f"<enum {name}>")
            self.reg.enum_order.append(enum)
            for g in groups:
                self._group(g).members.append(name)
            if bitmask and not groups and block_group:
                self._group(block_group).members.append(name)

    def _groups(self, node):
        """The older schema: <groups><group name><enum name/></group></groups>."""
        for g in node.findall("group"):
            group = self._group(g.get("name"))
            for e in g.findall("enum"):
                if e.get("name") not in group.members:
                    group.members.append(e.get("name"))

    def _group(self, name):
        group = self.reg.groups.get(name)
        if group is None:
            group = self.reg.groups[name] = m.EnumGroup(name=name, bitmask=False)
        return group

    # --- commands ----------------------------------------------------------

    def _commands(self, node):
        namespace = node.get("namespace", "")
        for c in node.findall("command"):
            self._command(c, namespace)

    def _command(self, node, namespace):
        proto = node.find("proto")
        if proto is None:
            self.fail(node, "<command>", "command has no <proto>")
        name, ret, ret_ptype = self._declaration(proto, "<command>")
        params = []
        for p in node.findall("param"):
            pname, text, ptype = self._declaration(p, f"<command {name}>")
            params.append(m.Param(name=pname, text=text, ptype=ptype, group=p.get("group"),
                                  length=p.get("len"), cls=p.get("class")))
        alias = node.find("alias")
        cmd = m.Command(name=name, return_type=ret, return_ptype=ret_ptype,
                        return_group=proto.get("group"), params=params,
                        namespace=namespace, alias=alias.get("name") if alias is not None else None,
                        loc=self.loc(node))
        cmd._param_lines = [p.line for p in node.findall("param")]
        self._define(self.reg.commands, name, cmd, node, f"<command {name}>")

    def _declaration(self, node, element):
        """(name, C text without the name for a proto / with it for a param, ptype)."""
        name = ptype = None
        pieces = [node.text]
        for child in node.children:
            inner = "".join(child.itertext())
            if child.tag == "name":
                name = inner
            elif child.tag == "ptype":
                ptype = inner
            pieces.append(inner)
            pieces.append(child.tail)
        if not name:
            self.fail(node, element, f"<{node.tag}> has no <name>")
        text = " ".join("".join(pieces).split())
        if node.tag == "proto":
            text = text[: text.rfind(name)].strip()
        return name, text, ptype

    # --- features and extensions -------------------------------------------

    def _feature(self, node):
        name, api, number = node.get("name"), node.get("api"), node.get("number")
        if not name or not api:
            self.fail(node, f"<feature {name or ''}>".replace(" >", ">"),
                      "feature needs both name and api")
        try:
            major, minor = (int(x) for x in number.split("."))
        except (AttributeError, ValueError):
            self.fail(node, f"<feature {name}>", f"bad version number {number!r}")
        self.reg.features.append(m.Feature(name=name, api=api, number=(major, minor),
                                           requirements=self._requirements(node),
                                           loc=self.loc(node)))

    def _extensions(self, node):
        for e in node.findall("extension"):
            name = e.get("name")
            if not name:
                self.fail(e, "<extension>", "extension has no name")
            if e.get("extends") == "true":
                self._extend(e, name)
                continue
            ext = m.Extension(name=name, supported=(e.get("supported") or "").split("|"),
                              requirements=self._requirements(e), loc=self.loc(e))
            self._define(self.reg.extensions, name, ext, e, f"<extension {name}>")

    def _extend(self, node, name):
        """<extension name="X" extends="true">: a supplement adds requirements
        to an extension an earlier file defines (where Debian's gl.xml is older
        than the extension's specification), and changes nothing else."""
        ext = self.reg.extensions.get(name)
        if ext is None:
            self.fail(node, f"<extension {name}>", "extends an extension no earlier file defines")
        ext.requirements.extend(self._requirements(node))

    def _requirements(self, node):
        out = []
        for r in node.children:
            if r.tag not in ("require", "remove"):
                continue
            req = m.Requirement(kind=r.tag, profile=r.get("profile"), api=r.get("api"),
                                commands=[], enums=[], types=[],
                                conditional=bool(_CONDITIONAL.search(r.get("comment") or "")),
                                loc=self.loc(r))
            for item in r.children:
                bucket = {"command": req.commands, "enum": req.enums, "type": req.types}.get(item.tag)
                if bucket is not None:
                    bucket.append(item.get("name"))
            req._item_lines = {(i.tag, i.get("name")): i.line for i in r.children}
            out.append(req)
        return out

    # --- shared ------------------------------------------------------------

    def _define(self, table, key, value, node, element):
        first = table.get(key)
        if first is not None:
            self.fail(node, element, f"duplicate definition (first at {first.loc})")
        table[key] = value


def parse(paths, display_names=None):
    """Reads every file into one Registry and checks cross references."""
    reg = m.Registry()
    for i, path in enumerate(paths):
        name = (display_names[i] if display_names else None) or os.path.basename(path)
        reg.files.append(name)
        _FileParser(reg, path, name).run()
    _check_references(reg)
    attach_value_types(reg)
    return reg


def _check_references(reg):
    type_names = {name for name, _api in reg.types}
    enum_names = {name for name, _api in reg.enums}

    for cmd in reg.commands.values():
        if cmd.return_ptype and cmd.return_ptype not in type_names:
            raise GenError(f"return type '{cmd.return_ptype}' is not defined",
                           file=cmd.loc.file, line=cmd.loc.line, element=f"<command {cmd.name}>")
        for p, line in zip(cmd.params, cmd._param_lines):
            if p.ptype and p.ptype not in type_names:
                raise GenError(f"parameter '{p.name}' has undefined type '{p.ptype}'",
                               file=cmd.loc.file, line=line, element=f"<command {cmd.name}>")

    enums_for_api = {}
    owners = [(f"<feature {f.name}>", f, f.api) for f in reg.features]
    owners += [(f"<extension {e.name}>", e, None) for e in reg.extensions.values()]
    for element, owner, owner_api in owners:
        for req in owner.requirements:
            # An enum a feature or API-specific block needs must exist for that API.
            api = req.api or owner_api
            if api not in enums_for_api:
                enums_for_api[api] = {name for name, enum_api in reg.enums
                                      if api is None or enum_api in (None, api)}
            enums_here = enums_for_api[api]
            for kind, names, known in (("command", req.commands, reg.commands),
                                       ("enum", req.enums, enums_here),
                                       ("type", req.types, type_names)):
                for name in names:
                    if name not in known:
                        line = req._item_lines.get((kind, name), req.loc.line)
                        where = f" for API '{api}'" if kind == "enum" and name in enum_names else ""
                        raise GenError(f"requires unknown {kind} '{name}'{where}",
                                       file=req.loc.file, line=line, element=element)

"""Writes registry/glew.xml: the units of GLEW 2.2 that the Khronos XML lacks.

GLEW 2.2 defines some extensions that gl.xml and glx.xml do not (GL_REGAL_*,
GL_NV_gpu_program_fp64, GLX_SUN_video_resize, ...), several without a public
specification. Their names, token values and prototypes are interface facts;
this script takes them once from GLEW 2.2's headers (libglew-dev) and writes
them in the registry schema, defining only what the Khronos files do not and
referring to the rest. It was run once; the XML it wrote is the spec, edited
by hand from then on (the GL_OVR_multiview command that Debian's gl.xml
predates was added so), and nothing reads the headers at build time.

    python3 registry/tools/glew_extras.py /usr/include/GL/glew.h /usr/include/GL/glxew.h \\
        /usr/share/khronos-api/gl.xml /usr/share/khronos-api/glx.xml glew/abi/glew-2.2.symbols \\
        > registry/glew.xml
"""

import re
import sys
import xml.etree.ElementTree as ET
from xml.sax.saxutils import escape

BLOCK = re.compile(r"^#ifndef (GLX?_\w+)\n#define \1 1\n(.*?)^#endif /\* \1 \*/", re.M | re.S)
TOKEN = re.compile(r"^#define ((?:GLX?)_\w+) (.+?)\s*$", re.M)
CALLBACK = re.compile(r"^typedef (\w+) \((?:GL)?APIENTRY \*(\w+)\)\((.*)\);\s*$", re.M)
TYPEDEF = re.compile(r"^typedef ([^(;]+?)\s*(\w+);\s*$", re.M)
PFN = re.compile(r"^typedef (.+?) \((?:GLAPIENTRY )?\s*\* (PFN\w+PROC)\) \((.*)\);\s*$", re.M)
FUN = re.compile(r"^#define ((?:gl|glX)\w+) GLX?EW_GET_FUN\(__glew\w+\)\s*$", re.M)
QUALIFIERS = {"const", "struct", "unsigned", "signed", "void", "char", "int", "short", "long", "float", "double"}


def khronos_names(paths):
    names = {"enums": set(), "commands": set(), "types": set(), "extensions": set()}
    for path in paths:
        root = ET.parse(path).getroot()
        names["enums"] |= {e.get("name") for e in root.iter("enum") if e.get("value") is not None}
        for c in root.iter("command"):
            proto = c.find("proto")
            if proto is not None:
                names["commands"].add(proto.find("name").text)
        for t in root.iter("type"):
            n = t.get("name") or (t.find("name").text if t.find("name") is not None else None)
            if n:
                names["types"].add(n)
        names["extensions"] |= {e.get("name") for e in root.iter("extension")}
        names["extensions"] |= {f.get("name") for f in root.iter("feature")}
    return names


def glew_units(symbols_path):
    units = set()
    for line in open(symbols_path, encoding="utf-8"):
        name = line.split()[0] if line.strip() and not line.startswith("#") else ""
        for prefix, unit in (("__GLEW_", "GL_"), ("__GLXEW_", "GLX_")):
            if name.startswith(prefix):
                units.add(unit + name[len(prefix):])
    return units


def declaration(text, name_tag, known_types):
    """Registry markup of one C declaration 'TYPE... NAME' (or a bare type)."""
    text = " ".join(text.split())
    m = re.match(r"^(.*?)(\w+)\s*(\[\d*\])?$", text)
    base, name = m.group(1).rstrip(), m.group(2)
    if m.group(3):  # an array parameter is a pointer
        base += " *"
    ptype = next((w for w in re.findall(r"\w+", base) if w not in QUALIFIERS), None)
    if ptype:
        base = re.sub(rf"\b{ptype}\b", f"<ptype>{ptype}</ptype>", escape(base), count=1)
    else:
        base = escape(base)
    base = re.sub(r"\s*\*", "*", base).replace("*", " *", 1) if "*" in base else base
    sep = "" if base.endswith("*") else " "
    return f"{base}{sep}<{name_tag}>{name}</{name_tag}>", ptype


def main(glew_h, glxew_h, gl_xml, glx_xml, symbols):
    known = khronos_names([gl_xml, glx_xml])
    wanted = sorted(glew_units(symbols) - known["extensions"])
    types, enums, commands, features, extensions = [], [], [], [], []
    defined_enums, defined_commands = set(), set()
    for header in (glew_h, glxew_h):
        text = open(header, encoding="utf-8").read()
        for block in BLOCK.finditer(text):
            unit, body = block.group(1), block.group(2)
            if unit not in wanted:
                continue
            api = "glx" if unit.startswith("GLX_") else "gl"
            require = []
            for ret, tname, params in CALLBACK.findall(body):
                if tname not in known["types"]:
                    types.append(f'    <type api="{api}">typedef {ret} (<apientry/> *<name>{tname}</name>)({escape(params)});</type>')
                    known["types"].add(tname)
            for tname_text, tname in ((m.group(1), m.group(2)) for m in TYPEDEF.finditer(body)):
                if tname not in known["types"]:
                    types.append(f'    <type api="{api}">typedef {escape(tname_text)} <name>{tname}</name>;</type>')
                    known["types"].add(tname)
            for name, value in TOKEN.findall(body):
                if name == unit:
                    continue
                require.append(f'      <enum name="{name}"/>')
                if name not in known["enums"] and name not in defined_enums:
                    enums.append(f'    <enum value="{escape(value)}" name="{name}"/>')
                    defined_enums.add(name)
            pfns = {m.group(2): (m.group(1), m.group(3)) for m in PFN.finditer(body)}
            for fun in FUN.findall(body):
                require.append(f'      <command name="{fun}"/>')
                if fun in known["commands"] or fun in defined_commands:
                    continue
                ret, params = pfns[f"PFN{fun.upper()}PROC"]
                proto, _ = declaration(f"{ret} {fun}", "name", known["types"])
                lines = [f"    <command>", f"      <proto>{proto}</proto>"]
                for p in (p.strip() for p in params.split(",")):
                    if p and p != "void":
                        markup, _ = declaration(p, "name", known["types"])
                        lines.append(f"      <param>{markup}</param>")
                lines.append("    </command>")
                commands.append("\n".join(lines))
                defined_commands.add(fun)
            if unit.startswith("GL_VERSION_"):  # GL_VERSION_1_2_1: GLEW's flag for 1.2.1, true wherever 1.2 is
                features.append(f'  <feature api="gl" name="{unit}" number="{".".join(unit.split("_")[2:4])}"/>')
                continue
            extensions.append(f'    <extension name="{unit}" supported="{api}">\n'
                              + ("      <require>\n" + "\n".join("  " + r for r in require) + "\n      </require>\n"
                                 if require else "") + "    </extension>")
    found = {e.split('name="')[1].split('"')[0] for e in features + extensions}
    missing = sorted(set(wanted) - found)
    if missing:
        sys.exit(f"glew_extras: error: no block in the headers for {', '.join(missing)}")
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           "<!-- The units of GLEW 2.2 that gl.xml and glx.xml lack, in their schema. Names, token",
           "     values and prototypes are GLEW 2.2's (GL/glew.h and GL/glxew.h); what the Khronos",
           "     files define is referred to, not defined again. See registry/README.md. -->",
           "<registry>", "  <types>", *types, "  </types>",
           '  <enums namespace="GL" vendor="GLEW" comment="tokens of GLEW 2.2 units the Khronos XML lacks">',
           *enums, "  </enums>", '  <commands namespace="GL">', *commands, "  </commands>",
           *features, "  <extensions>", *extensions, "  </extensions>", "</registry>"]
    print("\n".join(out))


if __name__ == "__main__":
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    main(*sys.argv[1:])

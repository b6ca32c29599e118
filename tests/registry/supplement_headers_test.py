#!/usr/bin/env python3
"""The project's supplement specs against the system's headers.

registry/egl.xml and registry/osmesa.xml were written by hand from the
specifications; the headers (EGL/egl.h, EGL/eglext.h, GL/osmesa.h) are what
programs compile against. Checked here, with xml.etree and a regex over the
headers:
- every enum of a spec is #defined by its headers, with the same value, and
  written as a number (OSMESA_RGBA as GL_RGBA left it out of the tracer's
  OSMesaFormat table, so the value printed as invalid);
- every command of a spec is declared by its headers;
- a group whose values the specification leaves open to extensions holds
  every value the headers define for it: eglGetPlatformDisplay's platforms are
  every EGL_PLATFORM_* (the *_SCREEN_* names are display attributes, not
  platforms), eglGetError's codes every error, eglBindAPI's every client API.

supplement_headers_test.py --spec XML --header H [--header H ...] [--spec ...]
Each --spec is checked against the --header files that follow it.
"""
import argparse
import re
import sys
import xml.etree.ElementTree as ET

DEFINE = re.compile(r"^\s*#\s*define\s+([A-Za-z_]\w*)\s+(.+?)\s*(?:/\*.*)?$", re.M)

# Group -> the header names its parameter may take (the EGL specification
# lets extensions add to each of these), and names that only look like one.
OPEN_GROUPS = {
    "Platform": (re.compile(r"EGL_PLATFORM_\w+"), re.compile(r"_SCREEN_")),
    "ErrorCode": (re.compile(r"EGL_SUCCESS|EGL_NOT_INITIALIZED|EGL_CONTEXT_LOST|EGL_BAD_\w+"), None),
    "RenderingAPI": (re.compile(r"EGL_OPEN\w+_API"), None),
}


def number(text):
    text = re.sub(r"\s+", "", text)
    m = re.fullmatch(r"\(?(-?(?:0x[0-9a-fA-F]+|\d+))(?:[uU]?[lL]{0,2})\)?", text)
    return int(m.group(1), 0) if m else text


def check_spec(spec, headers):
    text = "".join(open(h, encoding="utf-8", errors="replace").read() for h in headers)
    defines = {}
    for name, value in DEFINE.findall(text):
        defines.setdefault(name, number(value))
    for name, value in defines.items():  # OSMESA_RGBA is GL_RGBA: the number it names
        if isinstance(value, str) and isinstance(defines.get(value), int):
            defines[name] = defines[value]
    root = ET.parse(spec).getroot()
    problems = []
    groups = {}
    for enum in (e for block in root.iter("enums") for e in block.iter("enum")):
        name, value = enum.get("name"), number(enum.get("value"))
        if isinstance(value, str) and isinstance(defines.get(value), int):
            # A value written as another name leaves the tracer's tables without it.
            problems.append(f"{name}: written as {value}; the tables need the number {defines[value]:#x}")
        elif name not in defines:
            problems.append(f"{name}: not defined by the headers")
        elif defines[name] != value:
            problems.append(f"{name}: {enum.get('value')} here, {defines[name]} in the headers")
        for group in (enum.get("group") or "").split(","):
            if group:
                groups.setdefault(group, set()).add(name)
    for command in (c for block in root.iter("commands") for c in block.iter("command")):
        name = command.find("proto/name").text
        pfn = "PFN" + name.upper() + "PROC"
        if not re.search(rf"\b{name}\s*\(", text) and pfn not in text:
            problems.append(f"{name}: not declared by the headers")
    for group, (members, not_members) in OPEN_GROUPS.items():
        if group not in groups and not any(members.fullmatch(n) for n in defines):
            continue
        for name in sorted(defines):
            if members.fullmatch(name) and not (not_members and not_members.search(name)):
                if name not in groups.get(group, set()):
                    problems.append(f"group {group}: lacks {name} ({defines[name]:#x}), which the headers define"
                                    if isinstance(defines[name], int) else f"group {group}: lacks {name}")
    return problems, len(defines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", action="append", required=True)
    parser.add_argument("--header", action="append", required=True)
    # Pair each --spec with the --header options after it.
    pairs, current = [], None
    argv = sys.argv[1:]
    parser.parse_args(argv)
    for option, value in zip(argv[::2], argv[1::2]):
        if option == "--spec":
            current = (value, [])
            pairs.append(current)
        elif option == "--header" and current:
            current[1].append(value)
    failed = 0
    for spec, headers in pairs:
        problems, count = check_spec(spec, headers)
        print(f"{spec}: {len(problems)} problems against {count} header defines")
        for p in problems:
            print("  " + p)
        failed += bool(problems)
    print(f"{len(pairs) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

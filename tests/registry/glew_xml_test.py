#!/usr/bin/env python3
"""registry/glew.xml agrees with the Khronos files wherever both speak of a name.

glew.xml holds the units of GLEW 2.2 that gl.xml and glx.xml lack. Read here
with xml.etree only, no code of the generator:
- an enum both define has the same value; a command both define has the same
  return and parameter types; a type both define has the same declaration;
- an extension is defined once, and extends="true" names one a Khronos file defines;
- every enum and command an extension of glew.xml requires is defined in one of
  the files, so nothing it names stands for nothing.

glew_xml_test.py GLEW_XML KHRONOS_XML [KHRONOS_XML ...]
"""
import sys
import xml.etree.ElementTree as ET


def declared(command):
    """A command's name, and its return and parameter types with the names left out."""
    def text_without_name(node):
        return " ".join("".join(t for t in node.itertext()).replace(node.find("name").text, "").split())
    proto = command.find("proto")
    return proto.find("name").text, (text_without_name(proto),
                                     tuple(text_without_name(p) for p in command.findall("param")))


def enum_value(text):
    """A number as the registry writes it (0x8000, 0xFFFFFFFFu, -1), else the text ("GLX")."""
    try:
        return int(text.rstrip("uUlL"), 0)
    except ValueError:
        return text


def definitions(root):
    enums = {e.get("name"): enum_value(e.get("value")) for block in root.iter("enums")
             for e in block.iter("enum") if e.get("value")}
    commands = dict(declared(c) for block in root.iter("commands") for c in block.iter("command"))
    types = {}
    for t in root.iter("type"):
        name = t.get("name") or (t.find("name").text if t.find("name") is not None else None)
        if name:
            types[name] = " ".join("".join(t.itertext()).split())
    extensions = {e.get("name"): e for e in root.iter("extension")}
    extensions.update({f.get("name"): f for f in root.iter("feature")})
    return {"enum": enums, "command": commands, "type": types, "unit": extensions}


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    ours = definitions(ET.parse(argv[1]).getroot())
    khronos = {"enum": {}, "command": {}, "type": {}, "unit": {}}
    for path in argv[2:]:
        for kind, table in definitions(ET.parse(path).getroot()).items():
            khronos[kind].update(table)
    problems, shared = [], 0
    for kind in ("enum", "command", "type"):
        for name, value in ours[kind].items():
            if name in khronos[kind]:
                shared += 1
                if khronos[kind][name] != value:
                    problems.append(f"{kind} {name}: {value} here, {khronos[kind][name]} in Khronos")
    for name, unit in ours["unit"].items():
        extends = unit.get("extends") == "true"
        if extends and name not in khronos["unit"]:
            problems.append(f"extension {name}: extends one no Khronos file defines")
        elif not extends and name in khronos["unit"]:
            problems.append(f"extension {name}: defined here and in Khronos")
        for item in unit.iter():
            if item.tag in ("enum", "command") and item.get("name"):
                if item.get("name") not in ours[item.tag] and item.get("name") not in khronos[item.tag]:
                    problems.append(f"extension {name}: requires {item.tag} {item.get('name')}, defined nowhere")
    for line in problems:
        print(f"glew_xml_test: error: {argv[1]}: {line}")
    print(f"glew_xml_test: {len(ours['unit'])} units, {len(ours['enum'])} enums, "
          f"{len(ours['command'])} commands; {shared} names also in Khronos; {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

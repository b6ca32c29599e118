"""C text helpers shared by every emitter."""

import os

# khrplatform.h's types for LP64 Unix, spelled as that header spells them,
# so our headers need no <KHR/khrplatform.h> and stay compatible with it.
KHRONOS_TYPES = {
    "khronos_int8_t": "signed char",
    "khronos_uint8_t": "unsigned char",
    "khronos_int16_t": "signed short int",
    "khronos_uint16_t": "unsigned short int",
    "khronos_int32_t": "int32_t",
    "khronos_uint32_t": "uint32_t",
    "khronos_int64_t": "int64_t",
    "khronos_uint64_t": "uint64_t",
    "khronos_intptr_t": "signed long int",
    "khronos_uintptr_t": "unsigned long int",
    "khronos_ssize_t": "signed long int",
    "khronos_usize_t": "unsigned long int",
    "khronos_float_t": "float",
    "khronos_utime_nanoseconds_t": "uint64_t",
    "khronos_stime_nanoseconds_t": "int64_t",
}


def resolve_khronos(text):
    for k, v in KHRONOS_TYPES.items():
        text = text.replace(k, v)
    return text


def pfn_name(command):
    return f"PFN{command.upper()}PROC"


def param_list(cmd):
    return ", ".join(p.text for p in cmd.params) or "void"


def enum_define(enum):
    return f"#define {enum.name} {enum.value}{enum.suffix or ''}"


def banner(title):
    pad = max(0, 74 - len(title))
    return f"/* {'-' * (pad // 2)} {title} {'-' * (pad - pad // 2)} */"


def write_if_changed(path, text):
    """Writes `text` unless the file already holds it, so builds stay incremental."""
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    try:
        with open(path, encoding="utf-8") as f:
            if f.read() == text:
                return False
    except OSError:
        pass
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    os.replace(tmp, path)
    return True


def type_origin(t):
    """The API whose header declares a type: its own api attribute (as a
    supplement of several APIs gives it), else its file's: gl.xml -> gl."""
    return t.api or os.path.splitext(os.path.basename(t.loc.file))[0]


def type_lines(registry, api):
    """C declarations of every type the registry file of `api` defines, in order."""
    lines = []
    for t in registry.type_order:
        if t.placeholder or t.api not in (None, api) or type_origin(t) != api:
            continue
        if t.name == "khrplatform":
            lines.append("#include <stdint.h>  /* khronos_* types, resolved for LP64 */")
            continue
        lines.append(resolve_khronos(t.text))
    return lines

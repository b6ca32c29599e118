"""emit (tracer): spyglass's wrappers, argument descriptors and enum tables.

Writes spy_types.h (every type of the selected APIs), spy_wrappers.c (one
exported wrapper per command, plus the sorted command table) and spy_enums.c
(enum groups per namespace, and all GL enums by value). The shim's runtime
formats arguments from the descriptors; nothing here formats anything.
"""

import os
import re

from .cwriter import banner, resolve_khronos, type_lines, write_if_changed
from .emit_glew import UNDECLARED_TYPES

# Commands the shim writes by hand: they change what the application sees
# (glGetError hands back errors the shim read) or hand out wrappers (getters).
HAND_WRITTEN = {"glGetError", "glXGetProcAddress", "glXGetProcAddressARB",
                "eglGetProcAddress", "OSMesaGetProcAddress"}

# Per-command behaviour the runtime needs to know about.
FLAG_BEGIN, FLAG_END, FLAG_FRAME, FLAG_NO_ERROR_CHECK = 1, 2, 4, 8
COMMAND_FLAGS = {"glBegin": FLAG_BEGIN, "glEnd": FLAG_END,
                 "glXSwapBuffers": FLAG_FRAME, "eglSwapBuffers": FLAG_FRAME,
                 "glGetError": FLAG_NO_ERROR_CHECK}

NAMESPACES = {"GL": 0, "GLX": 1, "EGL": 2, "OSMesa": 3}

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


def types_header(selection, apis, guard, title):
    """A header with the C declarations of every type of `apis` that are selected."""
    out = [f"/* {title} */", f"#ifndef {guard}", f"#define {guard}", "#include <stddef.h>",
           "#include <stdint.h>", "#include <X11/Xlib.h>", "#include <X11/Xutil.h>",
           "#ifndef APIENTRY", "#define APIENTRY", "#endif"]
    for api in apis:
        if api in selection.apis:
            out.append(banner(api))
            out += type_lines(selection.registry, api)
    out.append("#endif")
    return "\n".join(out) + "\n"


class SpyglassEmitter:
    def __init__(self, selection):
        self.sel = selection
        self.reg = selection.registry
        apis = set(selection.apis)
        # Every command of the selected APIs; the tracer is not a subset product.
        names = {c for u in selection.units() if u.api in apis for c in u.commands}
        self.commands = sorted(c for c in names if not self._undeclarable(c))
        self.groups = []           # (namespace, group name), by id
        self.group_ids = {}

    def _undeclarable(self, name):
        return any(p.ptype in UNDECLARED_TYPES for p in self.reg.commands[name].params)

    # --- argument classification -------------------------------------------

    def _is_pointer_type(self, ptype):
        t = self.reg.type_named(ptype)
        return t is not None and ("*" in t.text or "(" in t.text or t.placeholder
                                  and ptype.startswith("EGLNative"))

    def _group_id(self, namespace, group):
        key = (namespace, group)
        if key not in self.group_ids:
            self.group_ids[key] = len(self.groups)
            self.groups.append(key)
        return self.group_ids[key]

    def classify(self, cmd, text, ptype, group, length=None, params=()):
        """(kind, aux, group id) of a parameter or return value, for the runtime."""
        base = re.sub(r"\bconst\b", "", text).replace("struct", "")
        depth = text.count("*")
        plain = ptype or " ".join(w for w in base.replace("*", " ").split())
        ns = cmd.namespace
        gid = self._group_id(ns, group) if group else 0xFFFF
        if depth == 0:
            if ptype in BITFIELDS or (group and self.reg.groups.get(group) and
                                      self.reg.groups[group].bitmask and ptype in ENUMS | SIGNED | UNSIGNED):
                return "SPY_K_BITMASK", 0, gid
            if ptype in ENUMS:
                return "SPY_K_ENUM", 0, gid
            if ptype in BOOLEANS:
                return "SPY_K_BOOL", 0, 0xFFFF
            if ptype in FLOATS or plain in FLOATS:
                return "SPY_K_FLOAT", 0, 0xFFFF
            if ptype in DOUBLES or plain in DOUBLES:
                return "SPY_K_DOUBLE", 0, 0xFFFF
            if group and (ptype in SIGNED or ptype in UNSIGNED):
                return "SPY_K_ENUM_SOFT", 0, gid
            if ptype in SIGNED or plain in SIGNED:
                return "SPY_K_INT", 0, 0xFFFF
            if ptype in UNSIGNED or plain in UNSIGNED:
                return "SPY_K_UINT", 0, 0xFFFF
            if ptype and self._is_pointer_type(ptype):
                return "SPY_K_POINTER", 0, 0xFFFF
            return "SPY_K_HEX", 0, 0xFFFF
        if depth == 1 and "const" in text and (ptype in CHARS or plain in CHARS):
            return "SPY_K_STRING", 0, 0xFFFF
        if depth == 2 and text.count("const") >= 1 and (ptype in CHARS or plain in CHARS) and length:
            names = [p.name for p in params]
            if length in names:
                return "SPY_K_STRINGS", names.index(length), 0xFFFF
        return "SPY_K_POINTER", 0, 0xFFFF

    @staticmethod
    def arg_field(kind):
        return {"SPY_K_FLOAT": "d", "SPY_K_DOUBLE": "d", "SPY_K_INT": "i",
                "SPY_K_ENUM_SOFT": "i"}.get(kind, "u")

    @staticmethod
    def arg_cast(kind, expr):
        if kind in ("SPY_K_FLOAT", "SPY_K_DOUBLE"):
            return f"(double)({expr})"
        if kind in ("SPY_K_INT", "SPY_K_ENUM_SOFT"):
            return f"(int64_t)({expr})"
        if kind in ("SPY_K_POINTER", "SPY_K_STRING", "SPY_K_STRINGS", "SPY_K_HEX"):
            return f"(uint64_t)(uintptr_t)({expr})"
        return f"(uint64_t)({expr})"

    # --- files -------------------------------------------------------------

    def types_header(self):
        return types_header(self.sel, ("gl", "glx", "egl", "osmesa"), "SPY_TYPES_H",
                            "spy_types.h: generated by glgen. Every type the traced APIs use.")

    def wrappers(self):
        out = ["/* spy_wrappers.c: generated by glgen. One wrapper per command. */",
               '#include "spy_runtime.h"', '#include "spy_types.h"', ""]
        descriptors, table = [], []
        for index, name in enumerate(self.commands):
            cmd = self.reg.commands[name]
            params = []
            for p in cmd.params:
                params.append((p, *self.classify(cmd, p.text[: p.text.rfind(p.name)], p.ptype,
                                                 p.group, p.length, cmd.params)))
            rkind, _aux, rgroup = ("SPY_K_VOID", 0, 0xFFFF) if cmd.return_type == "void" else \
                self.classify(cmd, cmd.return_type, cmd.return_ptype, cmd.return_group)
            if params:
                descriptors.append(f"static const struct spy_param P{index}[] = {{ " + ", ".join(
                    f"{{{k}, {a}, {g}}}" for _p, k, a, g in params) + " };")
            flags = COMMAND_FLAGS.get(name, 0)
            table.append(f'  {{"{name}", {len(params)}, {f"P{index}" if params else "NULL"}, '
                         f"{{{rkind}, 0, {rgroup}}}, {NAMESPACES.get(cmd.namespace, 0)}, {flags}}},")
            if name not in HAND_WRITTEN:
                out += self._wrapper(index, cmd, params, rkind)
        out.append(banner("descriptors"))
        out += descriptors
        out.append("")
        out.append("/* Sorted by name: the getters find wrappers by binary search. */")
        out.append("const struct spy_command spy_commands[] = {")
        out += table
        out.append("};")
        out.append(f"const unsigned spy_command_count = {len(self.commands)};")
        out.append(f"void *spy_real[{len(self.commands)}];")
        out.append(f"unsigned char spy_state[{len(self.commands)}];")
        out.append("")
        out.append("/* The wrappers' own addresses, which the getters hand out. */")
        out.append("void *const spy_wrapper_address[] = {")
        for name in self.commands:
            out.append(f"  (void *)spy_wrapper_{name}," if name in HAND_WRITTEN
                       else f"  (void *){name},")
        out.append("};")
        return "\n".join(out) + "\n"

    def _wrapper(self, index, cmd, params, rkind):
        ret = resolve_khronos(cmd.return_type)
        decl = ", ".join(resolve_khronos(p.text) for p, *_ in params) or "void"
        names = ", ".join(p.name for p, *_ in params)
        out = [f"SPY_EXPORT {ret} APIENTRY {cmd.name}({decl}) {{",
               f"  typedef {ret} (APIENTRY *fn)({decl});",
               f"  fn real = (fn)SPY_REAL({index});"]
        call = f"real({names})"
        out.append(f"  if (SPY_FAST({index})) {'return ' if ret != 'void' else ''}{call};"
                   + ("" if ret != "void" else " else {"))
        if ret == "void":
            out[-1] = f"  if (SPY_FAST({index})) {{ {call}; return; }}"
        if params:
            values = ", ".join(f"{{.{self.arg_field(k)} = {self.arg_cast(k, p.name)}}}"
                               for p, k, _a, _g in params)
            out.append(f"  const spy_arg args[{len(params)}] = {{{values}}};")
        args = "args" if params else "NULL"
        out.append(f"  struct spy_call call;")
        out.append(f"  spy_begin(&call, {index}, {args}, SPY_CALLER());")
        if ret == "void":
            out.append(f"  {call};")
            out.append("  spy_end(&call, NULL);")
        else:
            out.append(f"  {ret} result = {call};")
            out.append(f"  const spy_arg r = {{.{self.arg_field(rkind)} = {self.arg_cast(rkind, 'result')}}};")
            out.append("  spy_end(&call, &r);")
            out.append("  return result;")
        out.append("}")
        return out

    def enums(self):
        """Group tables (value, name) sorted by value, and every GL enum by value."""
        out = ["/* spy_enums.c: generated by glgen. Enum names by group and value. */",
               '#include "spy_runtime.h"', ""]
        rows = []
        entries = []
        for gid, (namespace, group) in enumerate(self.groups):
            members = self._members(namespace, group)
            first = len(entries)
            entries += members
            g = self.reg.groups.get(group)
            rows.append(f'  {{"{group}", {first}, {len(members)}, {int(bool(g and g.bitmask))}}},')
        out.append("const struct spy_enum spy_enum_entries[] = {")
        out += [f'  {{{value}u, "{name}"}},' for value, name in entries] or ["  {0, NULL}"]
        out.append("};")
        out.append("const struct spy_group spy_groups[] = {")
        out += rows or ['  {"", 0, 0, 0}']
        out.append("};")
        out.append(f"const unsigned spy_group_count = {len(self.groups)};")
        gl_all = self._preferred(e for e in self.reg.enum_order if e.namespace == "GL")
        out.append("")
        out.append("/* Every GL enum, for GLenum parameters the registry gives no group. */")
        out.append("const struct spy_enum spy_gl_enums[] = {")
        out += [f'  {{{value}u, "{name}"}},' for value, name in gl_all]
        out.append("};")
        out.append(f"const unsigned spy_gl_enum_count = {len(gl_all)};")
        return "\n".join(out) + "\n"

    def _members(self, namespace, group):
        g = self.reg.groups.get(group)
        if not g:
            return []
        enums = [self.reg.enum(n) for n in g.members]
        enums = [e for e in enums if e is not None]
        mine = [e for e in enums if e.namespace == namespace]
        # OSMesa commands use GL groups (Boolean, PixelType).
        return self._preferred(mine or [e for e in enums if e.namespace == "GL"])

    @staticmethod
    def _preferred(enums):
        """One name per 32-bit value: a core name over a vendor one, then registry order."""
        best = {}
        vendor = re.compile(r"_(ARB|EXT|KHR|OES|NV|AMD|ATI|SGI\w*|APPLE|IBM|INTEL|MESA\w*|"
                            r"3DFX|HP|PGI|SUN\w*|WIN|OML|OVR|REND|S3|GREMEDY|INGR|MESAX|QCOM|"
                            r"IMG|ANGLE|ARM|VIV|FJ|DMP|NVX|SGIX|SGIS)$")
        for e in enums:
            value = e.int_value()
            if value is None or e.suffix == "ull":
                continue
            value &= 0xFFFFFFFF
            rank = (1 if vendor.search(e.name) else 0)
            if value not in best or rank < best[value][0]:
                best[value] = (rank, e.name)
        return sorted((v, n) for v, (_r, n) in best.items())

    def write(self, out_dir):
        write_if_changed(os.path.join(out_dir, "spy_types.h"), self.types_header())
        write_if_changed(os.path.join(out_dir, "spy_wrappers.c"), self.wrappers())
        write_if_changed(os.path.join(out_dir, "spy_enums.c"), self.enums())

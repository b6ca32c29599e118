"""What parse() puts in the model: groups, parameters, conditional blocks,
placeholder types, the supplements and enum values."""

import tempfile
import unittest

from glgen import xmltree
from glgen.parse import parse

from helpers import (BASIC_TYPES, EGL_XML, GL_XML, GLX_XML, OSMESA_XML, full_registry,
                     line_of, registry_text, write_file)


class GroupTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.reg = full_registry()

    def test_enum_groups(self):
        for enum, group in (("GL_POINTS", "PrimitiveType"), ("GL_TRIANGLES", "PrimitiveType"),
                            ("GL_ZERO", "BlendingFactor"), ("GL_ONE", "BlendingFactor"),
                            ("GL_NONE", "DrawBufferMode"), ("GL_BACK", "DrawBufferMode")):
            with self.subTest(enum=enum):
                self.assertIn(enum, self.reg.groups[group].members)
                self.assertIn(group, self.reg.enum(enum, "gl").groups)

    def test_group_is_not_a_catch_all(self):
        self.assertNotIn("GL_ZERO", self.reg.groups["PrimitiveType"].members)
        self.assertNotIn("GL_POINTS", self.reg.groups["BlendingFactor"].members)

    def test_bitmask_group(self):
        mask = self.reg.groups["AttribMask"]
        self.assertTrue(mask.bitmask)
        self.assertIn("GL_ALL_ATTRIB_BITS", mask.members)
        self.assertIn("GL_COLOR_BUFFER_BIT", mask.members)
        self.assertFalse(self.reg.groups["PrimitiveType"].bitmask)

    def test_group_members_are_unique(self):
        for name, group in self.reg.groups.items():
            if len(group.members) != len(set(group.members)):
                self.fail(f"group {name} lists a member twice")


class CommandTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.reg = full_registry()

    def param(self, command, name):
        return next(p for p in self.reg.commands[command].params if p.name == name)

    def test_param_group(self):
        mode = self.param("glBegin", "mode")
        self.assertEqual(mode.group, "PrimitiveType")
        self.assertEqual(mode.ptype, "GLenum")
        self.assertEqual(mode.text, "GLenum mode")

    def test_param_len_kept(self):
        string = self.param("glShaderSource", "string")
        self.assertEqual(string.length, "count")
        self.assertEqual(string.ptype, "GLchar")
        self.assertEqual(string.pointer_depth, 2)
        self.assertEqual(self.param("glShaderSource", "length").length, "count")
        self.assertIsNone(self.param("glShaderSource", "count").length)

    def test_prototype(self):
        cmd = self.reg.commands["glGetString"]
        self.assertEqual(cmd.return_type, "const GLubyte *")
        self.assertEqual(cmd.return_ptype, "GLubyte")
        self.assertEqual(cmd.namespace, "GL")
        self.assertEqual(cmd.loc.file, "gl.xml")
        with open(GL_XML, encoding="utf-8-sig") as f:
            lines = f.read().splitlines()
        self.assertIn("<command", lines[cmd.loc.line - 1])
        self.assertIn("glGetString</name>", lines[cmd.loc.line])

    def test_alias(self):
        self.assertEqual(self.reg.commands["glBindBufferARB"].alias, "glBindBuffer")


class ConditionalRequireTest(unittest.TestCase):
    """<require comment="Supported only if ..."> blocks must not decide an extension's flag."""

    def test_every_conditional_comment_is_marked(self):
        # Compare the model with the raw XML, block by block.
        root = xmltree.parse_file(GL_XML, "gl.xml")
        reg = full_registry()
        comments = {}
        for ext in root.find("extensions").findall("extension"):
            for req in ext.findall("require"):
                comments[(ext.get("name"), req.line)] = req.get("comment") or ""
        seen = 0
        for ext in reg.extensions.values():
            if ext.loc.file != "gl.xml":
                continue
            for req in ext.requirements:
                if req.kind != "require" or req.loc.file != "gl.xml":  # not one a supplement added
                    continue
                comment = comments[(ext.name, req.loc.line)]
                expected = "supported only if" in comment.lower() or "depends on" in comment.lower()
                seen += expected
                self.assertEqual(req.conditional, expected, f"{ext.name}:{req.loc.line} {comment!r}")
        self.assertGreater(seen, 5)

    def test_real_conditional_block(self):
        # This registry (khronos-api 2022) keeps the DSA variants of
        # GL_ARB_sparse_buffer in "Supported only if" blocks.
        ext = full_registry().extensions["GL_ARB_sparse_buffer"]
        flags = {tuple(r.commands): r.conditional for r in ext.requirements}
        self.assertEqual(flags, {("glBufferPageCommitmentARB",): False,
                                 ("glNamedBufferPageCommitmentEXT",): True,
                                 ("glNamedBufferPageCommitmentARB",): True})

    def test_texture_storage_conditional_block(self):
        # GL_ARB_texture_storage as older gl.xml versions spell it: its DSA
        # commands apply only with GL_EXT_direct_state_access.
        text = registry_text(BASIC_TYPES + """
            <commands namespace="GL">
                <command><proto>void <name>glTexStorage2D</name></proto></command>
                <command><proto>void <name>glTextureStorage2DEXT</name></proto></command>
            </commands>
            <extensions>
                <extension name="GL_ARB_texture_storage" supported="gl|glcore">
                    <require>
                        <command name="glTexStorage2D"/>
                    </require>
                    <require comment="Supported only if GL_EXT_direct_state_access is supported">
                        <command name="glTextureStorage2DEXT"/>
                    </require>
                </extension>
            </extensions>""")
        with tempfile.TemporaryDirectory(prefix="glgen-model-") as tmp:
            reg = parse([write_file(tmp, "storage.xml", text)])
        plain, conditional = reg.extensions["GL_ARB_texture_storage"].requirements
        self.assertFalse(plain.conditional)
        self.assertTrue(conditional.conditional)
        self.assertEqual(conditional.commands, ["glTextureStorage2DEXT"])
        self.assertEqual(conditional.loc.line, line_of(text, "Supported only if"))


class PlaceholderTypeTest(unittest.TestCase):

    def test_glx_placeholders(self):
        reg = full_registry()
        display = reg.types[("Display", None)]
        self.assertTrue(display.placeholder)
        self.assertEqual(display.loc.file, "glx.xml")
        # GL types keep their gl.xml definitions.
        glenum = reg.types[("GLenum", None)]
        self.assertFalse(glenum.placeholder)
        self.assertEqual(glenum.text, "typedef unsigned int GLenum;")
        self.assertEqual(glenum.loc.file, "gl.xml")

    def test_glx_before_gl(self):
        # The order of the files does not matter for placeholders.
        reg = parse([GLX_XML, GL_XML])
        self.assertTrue(reg.types[("Display", None)].placeholder)
        self.assertEqual(reg.types[("GLenum", None)].loc.file, "gl.xml")

    def test_placeholder_and_definition_do_not_clash(self):
        real = registry_text("""
            <types>
                <type>typedef struct _XDisplay <name>Display</name>;</type>
            </types>""")
        placeholder = registry_text("""
            <types>
                <type name="Display"/>
            </types>""")
        with tempfile.TemporaryDirectory(prefix="glgen-model-") as tmp:
            real_path = write_file(tmp, "real.xml", real)
            placeholder_path = write_file(tmp, "placeholder.xml", placeholder)
            for order in ([real_path, placeholder_path], [placeholder_path, real_path]):
                with self.subTest(first=order[0]):
                    reg = parse(order)
                    t = reg.types[("Display", None)]
                    self.assertFalse(t.placeholder)
                    self.assertEqual(t.text, "typedef struct _XDisplay Display;")
                    self.assertEqual(t.loc.file, "real.xml")
                    self.assertEqual([x.text for x in reg.type_order if not x.placeholder],
                                     ["typedef struct _XDisplay Display;"])


class SupplementTest(unittest.TestCase):

    def test_glew_units_beside_khronos(self):
        reg = full_registry()
        fp64 = reg.extensions["GL_NV_gpu_program_fp64"]
        self.assertEqual((fp64.loc.file, fp64.supported), ("glew.xml", ["gl"]))
        # glew.xml extends gl.xml's GL_OVR_multiview with the command Debian's copy predates.
        multiview = reg.extensions["GL_OVR_multiview"]
        self.assertEqual(multiview.loc.file, "gl.xml")
        added = [(r.loc.file, c) for r in multiview.requirements for c in r.commands]
        self.assertIn(("glew.xml", "glNamedFramebufferTextureMultiviewOVR"), added)
        self.assertIn(("gl.xml", "glFramebufferTextureMultiviewOVR"), added)

    def test_egl_and_osmesa_with_gl(self):
        reg = full_registry()
        self.assertEqual(reg.files, ["gl.xml", "glx.xml", "egl.xml", "osmesa.xml", "glew.xml"])
        egl = reg.commands["eglGetDisplay"]
        self.assertEqual((egl.loc.file, egl.namespace), ("egl.xml", "EGL"))
        self.assertEqual(egl.return_type, "EGLDisplay")
        osmesa = reg.commands["OSMesaGetProcAddress"]
        self.assertEqual((osmesa.loc.file, osmesa.namespace), ("osmesa.xml", "OSMesa"))
        self.assertEqual(osmesa.return_ptype, "OSMESAproc")
        apis = {f.api for f in reg.features}
        self.assertTrue({"gl", "glx", "egl", "osmesa"} <= apis)

    def test_osmesa_uses_gl_types(self):
        # osmesa.xml defines no GL types of its own; gl.xml supplies them.
        reg = parse([GL_XML, OSMESA_XML])
        ptypes = {p.ptype for c in reg.commands.values() if c.loc.file == "osmesa.xml"
                  for p in c.params}
        self.assertIn("GLenum", ptypes)
        self.assertEqual(reg.types[("GLenum", None)].loc.file, "gl.xml")

    def test_egl_alone(self):
        reg = parse([EGL_XML])
        self.assertIn("eglGetDisplay", reg.commands)
        self.assertEqual({f.api for f in reg.features}, {"egl"})


class EnumValueTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.reg = full_registry()

    def test_cast_values(self):
        dont_care = self.reg.enum("EGL_DONT_CARE")
        self.assertEqual(dont_care.value, "EGL_CAST(EGLint,-1)")
        self.assertEqual(dont_care.int_value(), -1)
        self.assertEqual(self.reg.enum("EGL_NO_DISPLAY").int_value(), 0)

    def test_plain_values(self):
        self.assertEqual(self.reg.enum("GL_TRIANGLES").int_value(), 4)
        self.assertEqual(self.reg.enum("GL_ALL_ATTRIB_BITS").int_value(), 0xFFFFFFFF)
        self.assertEqual(self.reg.enum("EGL_FALSE").int_value(), 0)

    def test_typed_literal(self):
        timeout = self.reg.enum("GL_TIMEOUT_IGNORED")
        self.assertEqual(timeout.suffix, "ull")
        self.assertEqual(timeout.int_value(), 0xFFFFFFFFFFFFFFFF)

    def test_enum_per_api(self):
        # gl.xml defines some names once per API, with different values.
        self.assertEqual(self.reg.enum("GL_ACTIVE_PROGRAM_EXT", "gl").value, "0x8B8D")
        self.assertEqual(self.reg.enum("GL_ACTIVE_PROGRAM_EXT", "gles2").value, "0x8259")
        self.assertEqual(self.reg.enum("GL_ACTIVE_PROGRAM_EXT", "gl").alias, "GL_CURRENT_PROGRAM")

if __name__ == "__main__":
    unittest.main()

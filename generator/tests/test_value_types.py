"""The typed parameter model (value_types.py) against what the GL, GLX and EGL
specifications say the parameters are: each case a fact of the specification, not of the
model's rules."""

import unittest

from helpers import full_registry


class ValueTypeTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.reg = full_registry()

    def param(self, command, name):
        return next(p.value for p in self.reg.commands[command].params if p.name == name)

    def test_parameters(self):
        cases = [
            ("glDrawArrays", "mode", "enum", "PrimitiveType"),
            ("glClear", "mask", "bitmask", "ClearBufferMask"),
            ("glTexImage2D", "internalformat", "enum_int", "InternalFormat"),
            ("glTexImage2D", "width", "int", None),
            ("glDrawArrays", "first", "int", None),
            ("glBindBuffer", "buffer", "uint", None),
            ("glDepthMask", "flag", "bool", None),
            ("glClearColor", "red", "float", None),
            ("glClearDepth", "depth", "double", None),
            ("glGetUniformLocation", "name", "string", None),
            ("glBufferData", "data", "pointer", None),
            ("glClientWaitSync", "sync", "pointer", None),   # GLsync: a pointer typedef
            ("glXSwapBuffers", "drawable", "opaque", None),  # GLXDrawable: an XID
            ("eglGetConfigAttrib", "attribute", "enum_int", None),  # an EGLint holding EGL_RED_SIZE, ...
        ]
        for command, name, kind, group in cases:
            with self.subTest(command=command, param=name):
                value = self.param(command, name)
                self.assertEqual(value.kind, kind)
                if group:
                    self.assertEqual(value.group, group)

    def test_strings_counted_by_another_parameter(self):
        value = self.param("glShaderSource", "string")
        self.assertEqual(value.kind, "strings")
        names = [p.name for p in self.reg.commands["glShaderSource"].params]
        self.assertEqual(names[value.count_index], "count")
        self.assertEqual((value.base, value.pointer_depth, value.const), ("GLchar", 2, True))

    def test_return_values(self):
        for command, kind in (("glGetString", "string"), ("glGetError", "enum"), ("glIsEnabled", "bool"),
                              ("glFenceSync", "pointer"), ("glCreateShader", "uint"),
                              ("glClear", "void"), ("glMapBuffer", "pointer")):
            with self.subTest(command=command):
                self.assertEqual(self.reg.commands[command].return_value.kind, kind)

    def test_every_parameter_has_a_value_type(self):
        for cmd in self.reg.commands.values():
            self.assertIsNotNone(cmd.return_value, cmd.name)
            for p in cmd.params:
                self.assertIsNotNone(p.value, f"{cmd.name}.{p.name}")


if __name__ == "__main__":
    unittest.main()

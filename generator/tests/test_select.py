"""select() on the real registry: versions, profiles and extension lists, and
what the loader emitter writes for such a subset."""

import os
import tempfile
import unittest

from glgen.emit_glew import LoaderEmitter
from glgen.select import select

from helpers import (BUILD_APIS, full_registry, gl_core_removed, read_text, run_cli, build_args,
                     words_in, write_file)


def applies(req, profile):
    """Whether a <require> block counts for a GL context of `profile` (as the registry spells it)."""
    return (req.kind == "require" and req.profile in (None, profile)
            and req.api in (None, "gl"))


def required_again(registry, sel):
    """Names removed from the core profile that a later selected unit requires again.

    The registry is applied in order, features by version and then the
    extensions: GL 4.3 and GL_KHR_debug bring back glGetPointerv and the
    stack error enums that GL 3.2 core removed. Those may legitimately be in
    a core selection; nothing else that was removed may.
    """
    removed_at = {}
    for f in registry.features:
        if f.api == "gl":
            for r in f.requirements:
                if r.kind == "remove" and r.profile == "core":
                    for name in r.commands + r.enums:
                        removed_at.setdefault(name, f.number)
    selected = {u.name for u in sel.units("gl")}
    back = set()
    for f in registry.features:
        if f.api == "gl" and f.name in selected:
            for r in f.requirements:
                if applies(r, "core"):
                    back |= {n for n in r.commands + r.enums
                             if n in removed_at and f.number > removed_at[n]}
    for name in selected & registry.extensions.keys():
        for r in registry.extensions[name].requirements:
            if applies(r, "core"):
                back |= {n for n in r.commands + r.enums if n in removed_at}
    return back


def unit_names(units, api="gl"):
    return {u.name for u in units if u.api == api}


def unit(sel, name):
    return next(u for u in sel.units() if u.name == name)


def feature_only(registry, feature):
    """Commands that `feature` introduces: in no earlier GL feature."""
    earlier = {c for f in registry.features if f.api == "gl" and f.number < feature.number
               for r in f.requirements if r.kind == "require" for c in r.commands}
    return {c for r in feature.requirements if r.kind == "require" for c in r.commands} - earlier


class Core33Test(unittest.TestCase):
    """The core 3.3 + GL_KHR_debug loader, as the project's core build selects it."""

    @classmethod
    def setUpClass(cls):
        cls.reg = full_registry()
        cls.sel = select(cls.reg, apis=list(BUILD_APIS), version="3.3", profile="core",
                         extensions=["GL_KHR_debug"])
        cls.removed = gl_core_removed(cls.reg)
        cls.removed_enums = gl_core_removed(cls.reg, "enums")
        cls.back = required_again(cls.reg, cls.sel)
        tmp = tempfile.TemporaryDirectory(prefix="glgen-select-")
        cls.addClassCleanup(tmp.cleanup)
        LoaderEmitter(cls.sel).write(tmp.name)
        cls.glew_h = read_text(os.path.join(tmp.name, "include", "GL", "glew.h"))
        cls.tables = read_text(os.path.join(tmp.name, "src", "glew_tables.c"))

    def test_registry_removes_the_fixed_function_pipeline(self):
        # The premise of the tests below: the model holds the core removals.
        self.assertGreater(len(self.removed), 300)
        self.assertTrue({"glBegin", "glEnd", "glVertex3f", "glNewList", "glRotatef"}
                        <= self.removed)
        self.assertIn("GL_QUADS", self.removed_enums)

    def test_selection_is_core_3_3(self):
        self.assertEqual(self.sel.gl_version, (3, 3))
        self.assertEqual(self.sel.profile, "core")
        self.assertEqual(unit_names(self.sel.extensions), {"GL_KHR_debug"})
        self.assertIn("GL_VERSION_3_3", unit_names(self.sel.features))
        self.assertNotIn("GL_VERSION_4_0", unit_names(self.sel.features))

    def test_no_removed_command_selected(self):
        leaked = (set(self.sel.commands) & self.removed) - self.back
        self.assertEqual(leaked, set())
        # The allowance is what GL_KHR_debug requires again, not a loophole.
        self.assertLessEqual(self.back & self.removed, {"glGetPointerv"})

    def test_no_removed_command_in_any_unit(self):
        for u in self.sel.units("gl"):
            with self.subTest(unit=u.name):
                self.assertEqual((set(u.commands) & self.removed) - self.back, set())
                self.assertEqual((set(u.enums) & self.removed_enums) - self.back, set())

    def test_core_commands_kept(self):
        for name in ("glBindVertexArray", "glDebugMessageCallback", "glDrawArrays",
                     "glVertexAttribDivisor", "glClear"):
            self.assertIn(name, self.sel.commands)
        self.assertIn("glDebugMessageCallback", unit(self.sel, "GL_KHR_debug").flag_commands)

    def test_header_declares_no_removed_command(self):
        self.assertEqual(words_in(self.glew_h, self.removed - self.back), set())

    def test_header_defines_no_removed_enum(self):
        defined = {line.split()[1] for line in self.glew_h.splitlines()
                   if line.startswith("#define ")}
        self.assertEqual((defined & self.removed_enums) - self.back, set())
        self.assertNotIn("GL_QUADS", defined)
        self.assertIn("GL_TRIANGLES", defined)

    def test_tables_load_no_removed_command(self):
        self.assertEqual(words_in(self.tables, self.removed - self.back), set())

    def test_header_declares_core_commands(self):
        self.assertIn("#define glBindVertexArray GLEW_GET_FUN(__glewBindVertexArray)", self.glew_h)
        self.assertIn("typedef void (GLAPIENTRY * PFNGLDEBUGMESSAGECALLBACKPROC)", self.glew_h)
        self.assertIn("#define glDebugMessageCallback GLEW_GET_FUN(__glewDebugMessageCallback)",
                      self.glew_h)

    def test_header_has_khr_debug_flag(self):
        self.assertIn("#define GLEW_KHR_debug GLEW_GET_VAR(__GLEW_KHR_debug)", self.glew_h)
        self.assertIn("#ifndef GL_KHR_debug", self.glew_h)

    def test_header_has_nothing_of_arb_imaging(self):
        for name in ("GLEW_ARB_imaging", "GL_ARB_imaging", "__GLEW_ARB_imaging"):
            self.assertNotIn(name, self.glew_h)
            self.assertNotIn(name, self.tables)
        # Names only GL_ARB_imaging brings in, in any profile (glBlendColor
        # and friends are core and stay): none of them may appear.
        imaging = {n for r in self.reg.extensions["GL_ARB_imaging"].requirements
                   if r.kind == "require" and r.api in (None, "gl") for n in r.commands + r.enums}
        selected = {n for u in self.sel.units() for n in u.commands + u.enums}
        only_imaging = imaging - selected
        self.assertIn("glColorTable", only_imaging)
        self.assertIn("GL_CONVOLUTION_1D", only_imaging)
        self.assertEqual(words_in(self.glew_h, only_imaging), set())
        self.assertIn("glBlendColor", imaging & selected)


class CompatTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.reg = full_registry()
        cls.sel = select(cls.reg, apis=list(BUILD_APIS), version="3.3", profile="compat",
                         extensions=["GL_KHR_debug"])

    def test_compat_keeps_glbegin(self):
        self.assertIn("glBegin", self.sel.commands)
        self.assertIn("glBegin", unit(self.sel, "GL_VERSION_1_0").commands)
        self.assertEqual(self.sel.removed, set())

    def test_compat_keeps_every_removed_command_up_to_3_3(self):
        removed = gl_core_removed(self.reg)
        self.assertEqual(removed - set(self.sel.commands), set())

    def test_compat_header_declares_glbegin(self):
        with tempfile.TemporaryDirectory(prefix="glgen-select-") as out:
            LoaderEmitter(self.sel).write(out)
            glew_h = read_text(os.path.join(out, "include", "GL", "glew.h"))
        # GL 1.0 and 1.1 are linked, as with GLEW: a plain prototype.
        self.assertIn("GLAPI void GLAPIENTRY glBegin (GLenum mode);", glew_h)
        self.assertIn("#define GL_QUADS 0x0007", glew_h)


class ExtensionListTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.reg = full_registry()

    def test_empty_list_selects_no_extension(self):
        for profile in ("core", "compat"):
            with self.subTest(profile=profile):
                sel = select(self.reg, apis=list(BUILD_APIS), version="3.3", profile=profile,
                             extensions=[])
                self.assertEqual([u.name for u in sel.extensions], [])
                self.assertIn("GL_VERSION_3_3", unit_names(sel.features))

    def test_default_selects_every_extension_of_the_apis(self):
        sel = select(self.reg, apis=list(BUILD_APIS), version="3.3", profile="core")
        gl = unit_names(sel.extensions)
        self.assertIn("GL_KHR_debug", gl)
        self.assertIn("GL_ARB_direct_state_access", gl)
        self.assertNotIn("GL_OES_EGL_image_external", gl)   # a GLES-only extension
        self.assertIn("GLX_ARB_create_context", unit_names(sel.extensions, "glx"))

    def test_gles_extensions_adds_es_only_extensions_and_nothing_of_another_profile(self):
        for profile in ("core", "compat"):
            with self.subTest(profile=profile):
                plain = select(self.reg, apis=list(BUILD_APIS), profile=profile)
                wide = select(self.reg, apis=list(BUILD_APIS), profile=profile, gles_extensions=True)
                added = unit_names(wide.extensions) - unit_names(plain.extensions)
                self.assertIn("GL_OES_EGL_image_external", added)  # supported="gles2"
                for name in added:  # each of them lists no GL profile
                    self.assertFalse({"gl", "glcore"} & set(self.reg.extensions[name].supported), name)
                self.assertEqual(unit_names(plain.extensions) - unit_names(wide.extensions), set())
        # supported="gl|gles2" without glcore: not in a core selection, ES or not.
        core = select(self.reg, apis=list(BUILD_APIS), profile="core", gles_extensions=True)
        self.assertNotIn("GL_EXT_memory_object", unit_names(core.extensions))

    def test_empty_list_file_on_the_command_line(self):
        # The build passes an empty EXTENSIONS list through a file.
        with tempfile.TemporaryDirectory(prefix="glgen-select-") as tmp:
            listing = write_file(tmp, "none.extensions", "\n")
            for option in (f"--extensions=@{listing}", "--extensions="):
                with self.subTest(option=option):
                    out = os.path.join(tmp, "out")
                    rc, _out, err = run_cli(build_args(out, "--version", "3.3", "--profile",
                                                       "core", option))
                    self.assertEqual((rc, err), (0, ""))
                    glew_h = read_text(os.path.join(out, "include", "GL", "glew.h"))
                    flags = {line.split()[1] for line in glew_h.splitlines()
                             if line.startswith("#define GLEW_") and "GLEW_GET_VAR(__GLEW_" in line}
                    self.assertIn("GLEW_VERSION_3_3", flags)
                    self.assertEqual({f for f in flags if not f.startswith("GLEW_VERSION_")},
                                     set())


class VersionTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.reg = full_registry()
        cls.features = {f.name: f for f in cls.reg.features if f.api == "gl"}

    def test_4_5_excludes_4_6(self):
        sel = select(self.reg, apis=list(BUILD_APIS), version="4.5", profile="core",
                     extensions=[])
        names = unit_names(sel.features)
        self.assertIn("GL_VERSION_4_5", names)
        self.assertNotIn("GL_VERSION_4_6", names)
        only_46 = feature_only(self.reg, self.features["GL_VERSION_4_6"])
        self.assertIn("glSpecializeShader", only_46)
        self.assertEqual(only_46 & set(sel.commands), set())
        self.assertIn("glCreateBuffers", sel.commands)   # 4.5

        with tempfile.TemporaryDirectory(prefix="glgen-select-") as out:
            LoaderEmitter(sel).write(out)
            glew_h = read_text(os.path.join(out, "include", "GL", "glew.h"))
        self.assertNotIn("GL_VERSION_4_6", glew_h)
        self.assertIn("#define GLEW_VERSION_4_5 ", glew_h)
        self.assertEqual(words_in(glew_h, only_46), set())

    def test_load_all_gl_turns_gl_1_1_prototypes_into_pointers(self):
        sel = select(self.reg, apis=list(BUILD_APIS), version="3.3", profile="core",
                     extensions=[])
        with tempfile.TemporaryDirectory(prefix="glgen-select-") as out:
            LoaderEmitter(sel).write(out)
            linked = read_text(os.path.join(out, "include", "GL", "glew.h"))
            LoaderEmitter(sel, load_all_gl=True).write(out)
            loaded = read_text(os.path.join(out, "include", "GL", "glew.h"))
            glxew = read_text(os.path.join(out, "include", "GL", "glxew.h"))
        self.assertIn("GLAPI GLenum GLAPIENTRY glGetError (void);", linked)
        self.assertNotIn("#define glGetError ", linked)
        self.assertNotIn("GLAPIENTRY glGetError (void);", loaded)
        self.assertIn("#define glGetError GLEW_GET_FUN(__glewGetError)", loaded)
        # Only GL: the window-system APIs keep GLEW's linked prototypes.
        self.assertIn("glXGetCurrentContext (", glxew)
        self.assertNotIn("#define glXGetCurrentContext ", glxew)

    def test_default_version_is_the_newest(self):
        sel = select(self.reg, apis=list(BUILD_APIS), extensions=[])
        newest = max(f.number for f in self.features.values())
        self.assertEqual(sel.gl_version, newest)
        self.assertIn(f"GL_VERSION_{newest[0]}_{newest[1]}", unit_names(sel.features))

    def test_window_system_versions_do_not_follow_the_gl_version(self):
        sel = select(self.reg, apis=list(BUILD_APIS), version="1.1", extensions=[])
        self.assertIn("GLX_VERSION_1_4", unit_names(sel.features, "glx"))
        self.assertIn("EGL_VERSION_1_5", unit_names(sel.features, "egl"))
        self.assertEqual(unit_names(sel.features), {"GL_VERSION_1_0", "GL_VERSION_1_1"})


class SelectRegressionTest(unittest.TestCase):
    """Registry semantics the selection once got wrong: profile spelling, removal order."""

    @classmethod
    def setUpClass(cls):
        cls.reg = full_registry()

    def test_compat_uses_compatibility_profile_blocks(self):
        # gl.xml spells the profile "compatibility"; select() compares the
        # blocks with "compat", so every <require profile="compatibility">
        # is dropped: glVertexP2ui (GL 3.3), glGetnMapdv (GL 4.5),
        # GL_DISPLAY_LIST (GL_KHR_debug).
        sel = select(self.reg, apis=["gl"], version="4.5", profile="compat",
                     extensions=["GL_KHR_debug"])
        self.assertIn("glVertexP2ui", unit(sel, "GL_VERSION_3_3").commands)
        self.assertIn("glGetnMapdv", sel.commands)
        self.assertIn("GL_DISPLAY_LIST", unit(sel, "GL_KHR_debug").enums)

    def test_core_keeps_what_a_later_feature_requires_again(self):
        # GL 3.2 core removes glGetPointerv, GL_STACK_OVERFLOW and
        # GL_STACK_UNDERFLOW; GL 4.3 (and GL_KHR_debug) require them again.
        # select() applies every removal to every unit, whatever its order.
        sel = select(self.reg, apis=["gl"], version="4.6", profile="core", extensions=[])
        self.assertIn("glGetPointerv", unit(sel, "GL_VERSION_4_3").commands)
        self.assertIn("GL_STACK_OVERFLOW", unit(sel, "GL_VERSION_4_3").enums)
        sel = select(self.reg, apis=["gl"], version="3.3", profile="core",
                     extensions=["GL_KHR_debug"])
        self.assertIn("glGetPointerv", unit(sel, "GL_KHR_debug").commands)


if __name__ == "__main__":
    unittest.main()

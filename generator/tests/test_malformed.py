"""Bad input gives one line on stderr, `glgen: error: <file>:<line>: <element>: <message>`,
and exit code 1; never a traceback.

Every case runs through cli.main() in this process (MalformedInProcessTest) and
again as a subprocess of glgen.py (MalformedSubprocessTest), which proves the
exit code of the real program and that no traceback reaches its stderr.
"""

import gzip
import os
import re
import tempfile
import unittest

from helpers import (BASIC_TYPES, ERROR_PREFIX, GLX_XML, line_of, registry_text, run_cli,
                     run_glgen, write_file)
from glgen.parse import parse  # noqa: E402  (helpers puts the generator on sys.path)

UNDEFINED_PARAM_TYPE = registry_text("""
    <commands namespace="GL">
        <command>
            <proto>void <name>glFoo</name></proto>
            <param><ptype>GLwhatever</ptype> <name>x</name></param>
        </command>
    </commands>
""")

UNDEFINED_RETURN_TYPE = registry_text("""
    <commands namespace="GL">
        <command>
            <proto><ptype>GLnothing</ptype> <name>glFoo</name></proto>
        </command>
    </commands>
""")

FOO_COMMAND = BASIC_TYPES + """
<commands namespace="GL">
    <command>
        <proto>void <name>glFoo</name></proto>
        <param><ptype>GLenum</ptype> <name>mode</name></param>
    </command>
</commands>
"""

EXTENSION_UNKNOWN_COMMAND = registry_text(FOO_COMMAND + """
<extensions>
    <extension name="GL_FOO_bar" supported="gl">
        <require>
            <command name="glFoo"/>
            <command name="glMissing"/>
        </require>
    </extension>
</extensions>
""")

FEATURE_UNKNOWN_ENUM = registry_text(BASIC_TYPES + """
<enums namespace="GL">
    <enum value="0x0001" name="GL_ONE_THING"/>
</enums>
<feature api="gl" name="GL_VERSION_1_0" number="1.0">
    <require>
        <enum name="GL_ONE_THING"/>
        <enum name="GL_NO_SUCH_THING"/>
    </require>
</feature>
""")

DUPLICATE_COMMAND = registry_text(BASIC_TYPES + """
<commands namespace="GL">
    <command>
        <proto>void <name>glFoo</name></proto>
    </command>
    <command>
        <proto>void <name>glBar</name></proto>
    </command>
    <command>
        <proto>void <name>glFoo</name></proto>
        <param><ptype>GLint</ptype> <name>x</name></param>
    </command>
</commands>
""")

DUPLICATE_ENUM = registry_text("""
<enums namespace="GL" group="Things">
    <enum value="0x0001" name="GL_THING_A"/>
    <enum value="0x0002" name="GL_THING_B"/>
</enums>
<enums namespace="GL" group="MoreThings">
    <enum value="0x0003" name="GL_THING_A"/>
</enums>
""")

# A small but complete registry: selection errors are tested against it, so
# they need not parse the whole of gl.xml.
SMALL_REGISTRY = registry_text(FOO_COMMAND + """
<feature api="gl" name="GL_VERSION_1_0" number="1.0">
    <require><type name="GLenum"/></require>
</feature>
<feature api="gl" name="GL_VERSION_1_2" number="1.2">
    <require><command name="glFoo"/></require>
</feature>
<extensions>
    <extension name="GL_FOO_bar" supported="gl|glcore">
        <require><command name="glFoo"/></require>
    </extension>
    <extension name="GL_OES_only" supported="gles2">
        <require><command name="glFoo"/></require>
    </extension>
</extensions>
""")

UNCLOSED_ELEMENT = registry_text("""
    <commands namespace="GL">
        <command>
            <proto>void <name>glFoo</name></proto>
""").replace("</registry>\n", "")

MISMATCHED_TAG = registry_text("""
    <commands namespace="GL">
        <command>
            <proto>void <name>glFoo</name></param>
        </command>
    </commands>
""")


class MalformedBase(unittest.TestCase):
    """Helpers only: a temporary folder per test and the error-line checks."""

    def invoke(self, args):
        """(exit code, stdout, stderr) of one glgen run."""
        return run_cli(args)

    def setUp(self):
        tmp = tempfile.TemporaryDirectory(prefix="glgen-malformed-")
        self.addCleanup(tmp.cleanup)
        self.dir = tmp.name

    def file(self, name, content):
        return write_file(self.dir, name, content)

    def assertOneError(self, args, prefix, *phrases):
        """Checks the single error line; returns it. `prefix` follows 'glgen: error: '."""
        rc, out, err = self.invoke(args)
        self.assertNotIn("Traceback", err)
        self.assertEqual(rc, 1, f"exit code; stderr was:\n{err}")
        self.assertEqual(out, "", "nothing on stdout")
        lines = err.splitlines()
        self.assertEqual(len(lines), 1, f"exactly one stderr line, got:\n{err}")
        line = lines[0]
        self.assertTrue(line.startswith(ERROR_PREFIX + prefix),
                        f"{line!r} does not start with {ERROR_PREFIX + prefix!r}")
        for phrase in phrases:
            self.assertIn(phrase, line)
        return line

    def assertErrorLine(self, args, expected):
        """The whole stderr line is known: compare it exactly."""
        line = self.assertOneError(args, "")
        self.assertEqual(line, ERROR_PREFIX + expected)

    def small(self):
        """The arguments for SMALL_REGISTRY with the GL API."""
        return ["--registry", self.file("small.xml", SMALL_REGISTRY), "--api", "gl"]


class MalformedInProcessTest(MalformedBase):
    """Each test builds one malformed input in a temporary folder."""

    # --- not XML -----------------------------------------------------------

    def test_plain_text(self):
        path = self.file("notes.xml", "These are notes,\nnot a registry.\n")
        self.assertOneError(["--registry", path], "notes.xml:1: ", "not XML")

    def test_binary_bytes(self):
        path = self.file("blob.xml", bytes(range(256)) * 4)
        self.assertOneError(["--registry", path], "blob.xml:1: ", "not XML")

    def test_compressed_registry(self):
        with open(GLX_XML, "rb") as f:
            path = self.file("glx.xml", gzip.compress(f.read()))
        self.assertOneError(["--registry", path], "glx.xml:1: ", "not XML")

    def test_empty_file(self):
        path = self.file("empty.xml", b"")
        self.assertOneError(["--registry", path], "empty.xml:1: ", "not XML")

    def test_whitespace_only_file(self):
        path = self.file("blank.xml", "\n\n   \n")
        self.assertOneError(["--registry", path], "blank.xml:", "not XML")

    # --- truncated or broken XML --------------------------------------------

    def test_truncated_glx_xml(self):
        with open(GLX_XML, "rb") as f:
            data = f.read()
        start = data.index(b"<registry>") + len(b"<registry>")
        # Cuts inside the <types>, the <enums>, the <commands> and near the end.
        for size in (start + 1, 3000, len(data) // 3, len(data) // 2, len(data) - 20):
            with self.subTest(size=size):
                head = data[:size]
                path = self.file("glx.xml", head)
                eof_line = head.count(b"\n") + 1
                line = self.assertOneError(["--registry", path], f"glx.xml:{eof_line}: <",
                                           "truncated or malformed XML", "is not closed")
                self.assertRegex(line, r"opened at line \d+ is not closed$")
                opened = int(re.search(r"opened at line (\d+)", line).group(1))
                self.assertLessEqual(opened, eof_line)

    def test_unclosed_element(self):
        path = self.file("unclosed.xml", UNCLOSED_ELEMENT)
        opened = line_of(UNCLOSED_ELEMENT, "<command>")
        eof_line = UNCLOSED_ELEMENT.count("\n") + 1
        self.assertEqual(opened, 4)
        self.assertErrorLine(["--registry", path],
                             f"unclosed.xml:{eof_line}: <command>: truncated or malformed XML "
                             f"(no element found); <command> opened at line {opened} is not closed")

    def test_mismatched_tag(self):
        path = self.file("mismatch.xml", MISMATCHED_TAG)
        line = line_of(MISMATCHED_TAG, "</param>")
        self.assertOneError(["--registry", path], f"mismatch.xml:{line}: <proto>: ",
                            "mismatched tag", f"opened at line {line}")

    # --- the root ------------------------------------------------------------

    def test_root_not_registry(self):
        text = '<?xml version="1.0"?>\n<!-- a comment -->\n<specification>\n</specification>\n'
        path = self.file("spec.xml", text)
        self.assertErrorLine(["--registry", path],
                             "spec.xml:3: <specification>: root element must be <registry>")

    # --- undefined references ------------------------------------------------

    def test_parameter_of_undefined_type(self):
        path = self.file("params.xml", UNDEFINED_PARAM_TYPE)
        line = line_of(UNDEFINED_PARAM_TYPE, "<param>")
        self.assertErrorLine(["--registry", path],
                             f"params.xml:{line}: <command glFoo>: "
                             f"parameter 'x' has undefined type 'GLwhatever'")

    def test_return_of_undefined_type(self):
        path = self.file("ret.xml", UNDEFINED_RETURN_TYPE)
        line = line_of(UNDEFINED_RETURN_TYPE, "<command>")
        self.assertErrorLine(["--registry", path],
                             f"ret.xml:{line}: <command glFoo>: return type 'GLnothing' is not defined")

    def test_extension_requires_unknown_command(self):
        path = self.file("ext.xml", EXTENSION_UNKNOWN_COMMAND)
        line = line_of(EXTENSION_UNKNOWN_COMMAND, '<command name="glMissing"/>')
        self.assertErrorLine(["--registry", path],
                             f"ext.xml:{line}: <extension GL_FOO_bar>: "
                             f"requires unknown command 'glMissing'")

    def test_feature_requires_unknown_enum(self):
        path = self.file("feature.xml", FEATURE_UNKNOWN_ENUM)
        line = line_of(FEATURE_UNKNOWN_ENUM, '<enum name="GL_NO_SUCH_THING"/>')
        self.assertErrorLine(["--registry", path],
                             f"feature.xml:{line}: <feature GL_VERSION_1_0>: "
                             f"requires unknown enum 'GL_NO_SUCH_THING'")

    def test_feature_requires_unknown_type(self):
        text = registry_text(BASIC_TYPES + """
            <feature api="gl" name="GL_VERSION_1_0" number="1.0">
                <require><type name="GLenum"/><type name="GLquaternion"/></require>
            </feature>""")
        path = self.file("types.xml", text)
        self.assertErrorLine(["--registry", path],
                             f"types.xml:{line_of(text, '<require>')}: <feature GL_VERSION_1_0>: "
                             f"requires unknown type 'GLquaternion'")

    def test_reference_into_a_later_file_is_fine_but_a_missing_one_is_not(self):
        # Supplements may use types from another file; only a name defined
        # nowhere is an error, reported in the file that uses it.
        types = self.file("types.xml", registry_text(BASIC_TYPES))
        cmds = self.file("cmds.xml", UNDEFINED_PARAM_TYPE.replace("GLwhatever", "GLenum"))
        rc, _out, err = self.invoke(["--registry", cmds, types])
        self.assertEqual((rc, err), (0, ""))
        params = self.file("params.xml", UNDEFINED_PARAM_TYPE)
        self.assertOneError(["--registry", types, params],
                            f"params.xml:{line_of(UNDEFINED_PARAM_TYPE, '<param>')}: <command glFoo>: ",
                            "undefined type 'GLwhatever'")

    # --- duplicates ----------------------------------------------------------

    def test_duplicate_command_in_one_file(self):
        path = self.file("dup.xml", DUPLICATE_COMMAND)
        first = line_of(DUPLICATE_COMMAND, "<command>", 1)
        second = line_of(DUPLICATE_COMMAND, "<command>", 3)
        self.assertErrorLine(["--registry", path],
                             f"dup.xml:{second}: <command glFoo>: "
                             f"duplicate definition (first at dup.xml:{first})")

    def test_duplicate_enum_in_one_file(self):
        path = self.file("enums.xml", DUPLICATE_ENUM)
        first = line_of(DUPLICATE_ENUM, 'name="GL_THING_A"', 1)
        second = line_of(DUPLICATE_ENUM, 'name="GL_THING_A"', 2)
        self.assertErrorLine(["--registry", path],
                             f"enums.xml:{second}: <enum GL_THING_A>: "
                             f"duplicate definition (first at enums.xml:{first})")

    def test_duplicate_command_in_two_files(self):
        first_text = registry_text(FOO_COMMAND)
        second_text = registry_text("""
            <!-- a supplement that wrongly repeats a command -->
            <commands namespace="GL">
                <command>
                    <proto>void <name>glFoo</name></proto>
                </command>
            </commands>""")
        first = self.file("first.xml", first_text)
        second = self.file("second.xml", second_text)
        self.assertErrorLine(["--registry", first, second],
                             f"second.xml:{line_of(second_text, '<command>')}: <command glFoo>: "
                             f"duplicate definition (first at first.xml:"
                             f"{line_of(first_text, '<command>')})")

    def test_duplicate_extension(self):
        text = registry_text("""
            <extensions>
                <extension name="GL_FOO_bar" supported="gl"/>
                <extension name="GL_FOO_bar" supported="glcore"/>
            </extensions>""")
        path = self.file("exts.xml", text)
        self.assertErrorLine(["--registry", path],
                             f"exts.xml:{line_of(text, 'GL_FOO_bar', 2)}: <extension GL_FOO_bar>: "
                             f"duplicate definition (first at exts.xml:{line_of(text, 'GL_FOO_bar')})")

    def test_extending_an_extension_no_earlier_file_defines(self):
        text = registry_text("""
            <extensions>
                <extension name="GL_FOO_bar" extends="true"/>
            </extensions>""")
        path = self.file("extends.xml", text)
        self.assertErrorLine(["--registry", path],
                             f"extends.xml:{line_of(text, 'GL_FOO_bar')}: <extension GL_FOO_bar>: "
                             "extends an extension no earlier file defines")

    def test_extending_adds_requirements_to_the_earlier_definition(self):
        base = self.file("base.xml", registry_text(FOO_COMMAND + """
            <extensions>
                <extension name="GL_FOO_bar" supported="gl"/>
            </extensions>"""))
        more = self.file("more.xml", registry_text("""
            <extensions>
                <extension name="GL_FOO_bar" extends="true">
                    <require><command name="glFoo"/></require>
                </extension>
            </extensions>"""))
        reg = parse([base, more])
        self.assertEqual([c for r in reg.extensions["GL_FOO_bar"].requirements for c in r.commands],
                         ["glFoo"])
        self.assertEqual(reg.extensions["GL_FOO_bar"].supported, ["gl"])

    # --- incomplete elements -------------------------------------------------

    def test_command_without_proto(self):
        text = registry_text("""
            <commands namespace="GL">
                <command><param>int <name>x</name></param></command>
            </commands>""")
        path = self.file("noproto.xml", text)
        self.assertErrorLine(["--registry", path],
                             f"noproto.xml:{line_of(text, '<command>')}: <command>: "
                             f"command has no <proto>")

    def test_param_without_name(self):
        text = registry_text("""
            <commands namespace="GL">
                <command>
                    <proto>void <name>glFoo</name></proto>
                    <param>int</param>
                </command>
            </commands>""")
        path = self.file("noname.xml", text)
        self.assertErrorLine(["--registry", path],
                             f"noname.xml:{line_of(text, '<param>')}: <command glFoo>: "
                             f"<param> has no <name>")

    def test_enum_without_value(self):
        text = registry_text("""
            <enums namespace="GL">
                <enum name="GL_NO_VALUE"/>
            </enums>""")
        path = self.file("novalue.xml", text)
        self.assertErrorLine(["--registry", path],
                             f"novalue.xml:{line_of(text, 'GL_NO_VALUE')}: <enum>: "
                             f"enum needs both name and value")

    def test_type_without_name(self):
        text = registry_text("""
            <types>
                <type>typedef int;</type>
            </types>""")
        path = self.file("notype.xml", text)
        self.assertErrorLine(["--registry", path],
                             f"notype.xml:{line_of(text, '<type>')}: <type>: type has no name")

    def test_extension_without_name(self):
        text = registry_text("""
            <extensions>
                <extension supported="gl"/>
            </extensions>""")
        path = self.file("noext.xml", text)
        self.assertErrorLine(["--registry", path],
                             f"noext.xml:{line_of(text, '<extension ')}: <extension>: "
                             f"extension has no name")

    def test_feature_with_bad_number(self):
        for number in ("3.x", "3", "3.3.1", "", None):
            with self.subTest(number=number):
                attr = "" if number is None else f' number="{number}"'
                text = registry_text(f"""
                    <feature api="gl" name="GL_VERSION_3_X"{attr}>
                        <require/>
                    </feature>""")
                path = self.file("feature.xml", text)
                self.assertErrorLine(["--registry", path],
                                     f"feature.xml:{line_of(text, '<feature')}: "
                                     f"<feature GL_VERSION_3_X>: bad version number {number!r}")

    # --- files ---------------------------------------------------------------

    def test_missing_file(self):
        path = os.path.join(self.dir, "absent.xml")
        self.assertOneError(["--registry", path], "absent.xml: ", "cannot read")

    def test_missing_second_file(self):
        good = self.file("good.xml", SMALL_REGISTRY)
        path = os.path.join(self.dir, "absent.xml")
        self.assertOneError(["--registry", good, path], "absent.xml: ", "cannot read")

    def test_directory_as_registry(self):
        sub = os.path.join(self.dir, "folder.xml")
        os.mkdir(sub)
        self.assertOneError(["--registry", sub], "folder.xml: ", "cannot read")

    # --- selection -----------------------------------------------------------

    def test_line_breaks_inside_a_name_stay_on_one_line(self):
        # Found by fuzz_registry.py: the name was printed as it was, over two lines. Python's
        # splitlines (and a terminal) also break at NEL and the Unicode line separators.
        for brk, shown in [("\n", "\\n"), ("\x85", "\\x85"), ("\u2028", "\\u2028")]:
            with self.subTest(shown=shown):
                path = self.file("split.xml", registry_text(BASIC_TYPES + f"""
                    <commands namespace="GL">
                        <command>
                            <proto>void <name>glFoo</name></proto>
                            <param><ptype>GLuin{brk}t</ptype> <name>x</name></param>
                        </command>
                    </commands>
                """))
                self.assertOneError(["--registry", path, "--api", "gl"], "split.xml:", f"undefined type 'GLuin{shown}t'")

    def test_inner_elements_out_of_their_sections_are_skipped(self):
        # Found by fuzz_registry.py: a <command> straight under <registry> reached the
        # parser of commands without its namespace (a TypeError traceback).
        path = self.file("loose.xml", registry_text(BASIC_TYPES + """
            <command><proto>void <name>glFoo</name></proto></command>
            <group name="Loose"/>
            <enum name="GL_LOOSE" value="1"/>
            <type>typedef int <name>GLloose</name>;</type>
            <require><command name="glFoo"/></require>
        """))
        # Skipped: the registry has no feature at all, and says so cleanly.
        self.assertErrorLine(["--registry", path, "--api", "gl"],
                             "--api: no feature of API 'gl' in the registry (known: )")

    def test_small_registry_is_valid(self):
        # The selection cases below must fail because of their options only.
        out = os.path.join(self.dir, "out")
        rc, _out, err = self.invoke(self.small() + ["--version", "1.2", "--extensions",
                                                    "GL_FOO_bar", "--emit", "loader",
                                                    "--out-dir", out])
        self.assertEqual((rc, err), (0, ""))
        self.assertTrue(os.path.isfile(os.path.join(out, "include", "GL", "glew.h")))

    def test_unknown_extension(self):
        self.assertErrorLine(self.small() + ["--extensions", "GL_FOO_bar,GL_NOPE_nope"],
                             "--extensions: unknown extension 'GL_NOPE_nope'")

    def test_unknown_extension_in_list_file(self):
        listing = self.file("extensions.txt", "# wanted\nGL_FOO_bar\nGL_NOPE_nope  # typo\n")
        self.assertErrorLine(self.small() + [f"--extensions=@{listing}"],
                             "--extensions: unknown extension 'GL_NOPE_nope'")

    def test_extension_of_another_api(self):
        self.assertErrorLine(self.small() + ["--extensions", "GL_OES_only"],
                             "--extensions: extension 'GL_OES_only' is not supported by the "
                             "selected API/profile")

    def test_missing_extension_list_file(self):
        listing = os.path.join(self.dir, "nolist.txt")
        self.assertOneError(self.small() + [f"--extensions=@{listing}"],
                            f"{listing}: ", "cannot read extension list")

    def test_unknown_version(self):
        self.assertErrorLine(self.small() + ["--version", "9.9"],
                             "--version: GL 9.9 is not in the registry")
        # 1.1 lies between known versions and is not one of them.
        self.assertErrorLine(self.small() + ["--version", "1.1"],
                             "--version: GL 1.1 is not in the registry")

    def test_bad_version(self):
        self.assertErrorLine(self.small() + ["--version", "three"],
                             "--version: bad version 'three', expected MAJOR.MINOR")

    def test_unknown_api(self):
        self.assertOneError(["--registry", self.file("small.xml", SMALL_REGISTRY), "--api", "vk"],
                            "--api: ", "no feature of API 'vk'", "known: gl")

    def test_emit_without_out_dir(self):
        self.assertErrorLine(self.small() + ["--emit", "loader"], "--out-dir: --emit needs --out-dir")

    def test_unknown_emitter(self):
        self.assertErrorLine(self.small() + ["--emit", "pdf", "--out-dir", self.dir],
                             "--emit: unknown emitter 'pdf'")


class MalformedSubprocessTest(MalformedInProcessTest):
    """The same cases through the real program: its exit code and raw stderr."""

    def invoke(self, args):
        rc, out, err, _wall = run_glgen(args)
        return rc, out, err


class RegressionTest(MalformedBase):
    """Malformed inputs that once escaped as a traceback; now each is one error line."""

    def test_unknown_xml_encoding(self):
        # LookupError: unknown encoding: bogus (from expat, not caught).
        path = self.file("enc.xml", '<?xml version="1.0" encoding="bogus"?>\n<registry/>\n')
        self.assertOneError(["--registry", path], "enc.xml:1: ", "encoding")

    def test_extension_list_not_utf8(self):
        # UnicodeDecodeError from cli._read_extensions (only OSError is caught).
        listing = self.file("extensions.txt", b"GL_FOO_bar\n\xff\xfe\n")
        self.assertOneError(self.small() + [f"--extensions=@{listing}"], f"{listing}: ")

    def test_enum_defined_only_for_another_api(self):
        # The reference check ignores the API, so a GL feature may require an
        # enum that exists only for GLES; the emitter then crashes with
        # AttributeError: 'NoneType' object has no attribute 'name'.
        text = registry_text(BASIC_TYPES + """
            <enums namespace="GL">
                <enum value="0x0001" name="GL_ES_THING" api="gles2"/>
            </enums>
            <feature api="gl" name="GL_VERSION_1_0" number="1.0">
                <require><enum name="GL_ES_THING"/></require>
            </feature>""")
        path = self.file("apis.xml", text)
        line = line_of(text, '<enum name="GL_ES_THING"/>')
        self.assertOneError(["--registry", path, "--api", "gl", "--emit", "loader",
                             "--out-dir", os.path.join(self.dir, "out")],
                            f"apis.xml:{line}: ",
                            "GL_ES_THING")

    def test_feature_without_api(self):
        # TypeError: '<' not supported between 'NoneType' and 'str' (select sorts by api).
        text = registry_text("""
            <feature api="gl" name="GL_VERSION_1_0" number="1.0"/>
            <feature name="GL_VERSION_1_1" number="1.1"/>""")
        path = self.file("noapi.xml", text)
        self.assertOneError(["--registry", path, "--api", "gl"],
                            f"noapi.xml:{line_of(text, 'GL_VERSION_1_1')}: ", "api")

    def test_feature_without_name(self):
        # TypeError: object of type 'NoneType' has no len() (emit_glew ApiStyle.var).
        text = registry_text('<feature api="gl" number="1.0"/>')
        path = self.file("nameless.xml", text)
        self.assertOneError(["--registry", path, "--api", "gl", "--emit", "loader",
                             "--out-dir", os.path.join(self.dir, "out")],
                            f"nameless.xml:{line_of(text, '<feature')}: ", "name")


if __name__ == "__main__":
    unittest.main()

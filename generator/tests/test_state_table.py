"""The glGet state table (registry/gl_state.xml) against gl.xml read here with xml.etree,
not through the generator: every state is a GL enum with the value gl.xml gives, and one
that gl.xml lists for glGet (its GetPName group); and the parser refuses a broken table
with one line that names the file and line."""

import os
import tempfile
import unittest
import xml.etree.ElementTree as ET

from helpers import GL_XML, SUPPLEMENTS_DIR, full_registry

from glgen.errors import GenError
from glgen.state_table import parse_state_table

STATE_XML = os.path.join(SUPPLEMENTS_DIR, "gl_state.xml")

# glGet state of GL 4.6's tables that Debian 12's gl.xml puts in no group at all, or only in
# a group of another command's (ClampColorTargetARB, AtomicCounterBufferPName).
NO_GROUP_IN_GL_XML = {
    "GL_TRANSFORM_FEEDBACK_BINDING", "GL_TEXTURE_BINDING_CUBE_MAP_ARRAY", "GL_QUERY_BUFFER_BINDING",
    "GL_POINT_SPRITE_COORD_ORIGIN", "GL_MIN_SAMPLE_SHADING_VALUE", "GL_MAX_SAMPLES",
    "GL_DRAW_INDIRECT_BUFFER_BINDING", "GL_DRAW_BUFFER0", "GL_COPY_WRITE_BUFFER_BINDING",
    "GL_COPY_READ_BUFFER_BINDING", "GL_CLIP_ORIGIN", "GL_CLIP_DEPTH_MODE", "GL_CLAMP_READ_COLOR",
    "GL_ATOMIC_COUNTER_BUFFER_BINDING", "GL_MAX_TRANSFORM_FEEDBACK_BUFFERS", "GL_MAX_ATOMIC_COUNTER_BUFFER_BINDINGS",
    "GL_MAX_COMBINED_TESS_CONTROL_UNIFORM_COMPONENTS", "GL_MAX_COMBINED_TESS_EVALUATION_UNIFORM_COMPONENTS",
    "GL_ATOMIC_COUNTER_BUFFER_START", "GL_ATOMIC_COUNTER_BUFFER_SIZE", "GL_VERTEX_BINDING_BUFFER",
}


def gl_xml_enums():
    """name -> (value, groups) for every enum of gl.xml."""
    enums = {}
    for node in ET.parse(GL_XML).getroot().iter("enum"):
        if node.get("value") is not None:
            enums[node.get("name")] = (int(node.get("value"), 0), set((node.get("group") or "").split(",")))
    return enums


class StateTableTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.reg = full_registry()
        cls.entries = parse_state_table(STATE_XML, cls.reg)
        cls.gl = gl_xml_enums()

    def test_every_state_is_a_get_pname_of_gl_xml(self):
        """Each state is a gl.xml enum of the same value that gl.xml lists for glGet (the
        GetPName group, or EnableCap: glGet answers every capability glIsEnabled does),
        except the ones Debian 12's gl.xml leaves without any group, named here; the state
        dump test holds those against the driver, which answers them all."""
        for entry in self.entries:
            with self.subTest(state=entry.name):
                self.assertIn(entry.name, self.gl)
                value, groups = self.gl[entry.name]
                self.assertEqual(entry.value, value)
                if groups & {"GetPName", "EnableCap"}:
                    continue
                self.assertIn(entry.name, NO_GROUP_IN_GL_XML, f"{entry.name}: gl.xml lists it in {groups}")

    def test_the_table_is_read_whole(self):
        names = [node.get("name") for node in ET.parse(STATE_XML).getroot().iter("state")]
        self.assertEqual([e.name for e in self.entries], names)
        counted = next(e for e in self.entries if e.name == "GL_COMPRESSED_TEXTURE_FORMATS")
        self.assertEqual((counted.count, counted.count_state), (0, "GL_NUM_COMPRESSED_TEXTURE_FORMATS"))
        viewport = next(e for e in self.entries if e.name == "GL_VIEWPORT")
        self.assertEqual((viewport.count, viewport.indexed_by, viewport.plain), (4, "GL_MAX_VIEWPORTS", True))
        work_group = next(e for e in self.entries if e.name == "GL_MAX_COMPUTE_WORK_GROUP_SIZE")
        self.assertEqual((work_group.indexed_by, work_group.index_count, work_group.plain), (None, 3, False))

    def broken(self, body, table="t"):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "gl_state.xml")
            with open(path, "w", encoding="utf-8") as f:
                f.write(f'<states>\n  <table name="{table}">\n    {body}\n  </table>\n</states>\n')
            with self.assertRaises(GenError) as caught:
                parse_state_table(path, self.reg)
            return str(caught.exception)

    def test_a_table_name_must_make_a_c_string(self):
        message = self.broken('<state name="GL_VIEWPORT" type="float" count="4"/>', table="a \\ b")
        self.assertIn("gl_state.xml:2", message)
        self.assertIn("without quotes or backslashes", message)

    def test_broken_tables_are_refused_with_their_line(self):
        cases = [
            ('<state name="GL_NOT_AN_ENUM" type="int" count="1"/>', "no GL enum"),
            ('<state name="GL_VIEWPORT" type="vec4" count="1"/>', "unknown type"),
            ('<state name="GL_VIEWPORT" type="int" count="0"/>', "not between 1 and 64"),
            ('<state name="GL_VIEWPORT" type="int" count="GL_BLEND"/>', "neither a number"),
            ('<state name="GL_VIEWPORT" type="int"/>', "needs name, type and count"),
            ('<state name="GL_VIEWPORT" type="float" count="4" indexed="GL_MAX_VIEWPORTS"/>', "no single int state"),
            ('<state name="GL_VIEWPORT" type="float" count="4" plain="no"/>', "needs indexed"),
            ('<state name="GL_VIEWPORT" type="float" count="4" indexed="2" plain="maybe"/>', "plain is yes or no"),
            ('<state name="GL_VIEWPORT" type="float" count="4" indexed="33"/>', "not between 1 and 32"),
        ]
        for body, what in cases:
            with self.subTest(body=body):
                message = self.broken(body)
                self.assertIn("gl_state.xml:3", message)
                self.assertIn(what, message)
                self.assertNotIn("\n", message)


if __name__ == "__main__":
    unittest.main()

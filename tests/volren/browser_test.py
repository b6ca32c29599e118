"""The viewer in a real browser: headless Chromium against mpirun -np 2.

Usage: browser_test.py MPIRUN VOLREN ARTIFACT_DIR  (run by ctest, labels
unit, mpi and browser)

Chromium, driven by chromedriver (Debian's chromium, chromium-driver and
python3-selenium), opens the page and checks that a frame appears, that a
drag brings interactive frames and then a refined, different one, that the
preset control changes the transfer function, and that the wheel zooms.
It saves a screenshot, viewer.png, in ARTIFACT_DIR.
"""
import hashlib
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "browser"))
import headless_browser  # noqa: E402
import viewer_client  # noqa: E402

MPIRUN = VOLREN = ARTIFACTS = None
SCENE = ["--synthetic", "marschner-lobb", "--synthetic-size", "48", "--size", "256x256", "--view", "30,20"]


class BrowserTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = viewer_client.Server(VOLREN, [*SCENE, "--token"], ranks=2, mpirun=MPIRUN,
                                          env={"VOLREN_TOKEN": "browser-test-token"})
        try:
            cls.start_browser()
        except Exception:
            cls.server.stop()
            raise

    @classmethod
    def start_browser(cls):
        cls.browser = headless_browser.Browser("volren-chromium-")
        cls.driver = cls.browser.driver

    @classmethod
    def tearDownClass(cls):
        cls.browser.quit()
        # mpirun's own status after a signal says nothing of volren's.
        _, err = cls.server.stop()
        if "stopped serving" not in err:
            raise AssertionError(f"volren --serve did not stop cleanly: {err}")

    def body(self, name):
        return self.driver.execute_script(f"return document.body.dataset.{name} || ''")

    def frames(self):
        return int(self.body("frames") or 0)

    def wait(self, predicate, seconds, what):
        if not viewer_client.wait_for(predicate, seconds):
            self.fail(f"timed out after {seconds} s waiting for {what}; page says: "
                      + self.driver.find_element("id", "status").text)

    def canvas_digest(self):
        url = self.driver.execute_script("return document.getElementById('view').toDataURL('image/png')")
        return hashlib.sha256(url.encode()).hexdigest()

    def test_viewer(self):
        from selenium.webdriver.common.action_chains import ActionChains
        from selenium.webdriver.common.actions.wheel_input import ScrollOrigin
        from selenium.webdriver.support.ui import Select

        self.driver.get(self.server.url)
        self.wait(lambda: self.frames() >= 1, 90, "the first frame")
        self.assertEqual(self.body("quality"), "refined")
        self.assertIn("steering", self.driver.find_element("id", "role").text)
        first = self.canvas_digest()

        with self.subTest("drag: interactive frames, then a refined, different one"):
            canvas = self.driver.find_element("id", "view")
            before = self.frames()
            chain = ActionChains(self.driver).move_to_element(canvas).click_and_hold()
            for _ in range(6):
                chain.move_by_offset(15, 4).pause(0.15)
            chain.release().perform()
            self.wait(lambda: self.frames() > before and self.body("quality") == "refined"
                      and int(self.body("interactiveFrames") or 0) > 0, 90, "a refined frame after the drag")
            self.assertNotEqual(self.canvas_digest(), first, "the drag did not change the image")
            self.assertIn("refined", self.driver.find_element("id", "quality").text)

        with self.subTest("the preset control switches the transfer function"):
            Select(self.driver.find_element("id", "preset")).select_by_value("ct-bone")
            self.wait(lambda: self.body("preset") == "ct-bone", 90, "a frame with preset ct-bone")

        with self.subTest("rgba8 is promoted by the target guard, and the page says so"):
            warning = self.driver.find_element("id", "warning")
            self.assertFalse(warning.is_displayed(), warning.text)
            Select(self.driver.find_element("id", "target")).select_by_value("rgba8")
            self.wait(lambda: warning.is_displayed() and "(asked rgba8)" in
                      self.driver.find_element("id", "quality").text, 90, "a frame with the guard's warning")
            self.assertRegex(warning.text, r"^--target rgba8: its rounding is predicted to move the image by "
                                           r"[\d.]+/255 .*; rendering to rgba(16|32)f$")
            Select(self.driver.find_element("id", "target")).select_by_value("rgba32f")
            self.wait(lambda: not warning.is_displayed(), 90, "a frame without the warning")

        with self.subTest("the wheel zooms"):
            zoom_before = float(self.body("zoom"))
            ActionChains(self.driver).scroll_from_origin(ScrollOrigin.from_element(canvas), 0, -300).perform()
            self.wait(lambda: float(self.body("zoom") or 0) > zoom_before and self.body("quality") == "refined",
                      90, "a refined frame zoomed in")

        stats = self.driver.find_element("id", "stats").text
        self.assertRegex(stats, r"render +[\d.]+ ms")
        self.assertIn("2 ranks", stats)
        os.makedirs(ARTIFACTS, exist_ok=True)
        shot = os.path.join(ARTIFACTS, "viewer.png")
        self.assertTrue(self.driver.save_screenshot(shot))
        self.assertGreater(os.path.getsize(shot), 1000)
        print(f"browser_test: screenshot {shot}")


if __name__ == "__main__":
    MPIRUN, VOLREN, ARTIFACTS = sys.argv[1], sys.argv[2], sys.argv[3]
    del sys.argv[1:4]
    missing = headless_browser.missing_tools()
    if missing:
        sys.exit(f"browser_test: error: {missing} not installed (scripts/install-deps.sh installs them)")
    unittest.main(verbosity=2)

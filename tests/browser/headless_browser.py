"""Headless Chromium for the browser tests (volren's viewer, spyglass's debugger).

Debian's chromium, chromium-driver and python3-selenium; missing_tools() names what is
missing, so that a test can say so in one line.
"""
import os
import shutil
import tempfile

CHROMEDRIVER = "/usr/bin/chromedriver"


def missing_tools():
    try:
        import selenium  # noqa: F401
    except ImportError:
        return "python3-selenium"
    if not os.path.exists(CHROMEDRIVER) or not shutil.which("chromium"):
        return "chromium and chromium-driver"
    return None


class Browser:
    """One Chromium with a profile of its own in a temporary folder, until quit()."""

    def __init__(self, prefix, window="800,800"):
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service

        self.profile = tempfile.TemporaryDirectory(prefix=prefix)
        options = webdriver.ChromeOptions()
        for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                    f"--window-size={window}", f"--user-data-dir={self.profile.name}"):
            options.add_argument(arg)
        options.binary_location = shutil.which("chromium")
        try:
            self.driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
        except Exception:
            self.profile.cleanup()
            raise
        self.driver.set_page_load_timeout(60)

    def quit(self):
        self.driver.quit()
        self.profile.cleanup()

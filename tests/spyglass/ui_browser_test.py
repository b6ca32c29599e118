#!/usr/bin/env python3
"""spyglass --ui in a real browser: headless Chromium drives the debugger's page.

ui_browser_test.py --launcher PATH --programs DIR --artifacts DIR [--platform P ...]

For each platform (osmesa, egl, glx; glx needs $DISPLAY) and profile (compat 2.1, core 4.5),
spy_ui_scene runs 3 frames under `spyglass --ui --pause-at-start`. Through the page's own
controls the test sets a breakpoint on glDrawArrays with the condition
`count == 2 && mode == GL_POINTS`, continues to it (frame 2, where count is 2), steps to the
next frame (its first call, glViewport), reads two state values from the state table and a
pixel of the framebuffer's canvas (each what the program set: its viewport, its pack
alignment, frame 2's clear colour), and continues to the end, where the page sees the
server go. A screenshot of one stop is saved in DIR.
"""
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "browser"))
import headless_browser  # noqa: E402
import ui_client  # noqa: E402


class Failure(Exception):
    pass


def wait(driver, predicate, what, seconds=60):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if predicate():
            return
        time.sleep(0.05)
    status = driver.find_element("id", "status").text
    raise Failure(f"timed out after {seconds} s waiting for {what}; the page says: {status}")


def body(driver, name):
    return driver.execute_script(f"return document.body.dataset.{name} || ''")


def state_value(driver, name):
    return driver.execute_script(
        "const row = document.querySelector(`#state-table tr[data-name='${arguments[0]}']`);"
        "return row ? row.cells[1].textContent : null;", name)


def debug_one(driver, args, platform, profile, screenshot):
    label = f"{platform} {profile}"
    scene = [os.path.join(args.programs, "spy_ui_scene"), platform, profile, "3"]
    traced = ui_client.Traced(args.launcher, ["--pause-at-start", "--no-trace"], scene)
    try:
        driver.get(f"http://{traced.host}:{traced.port}/?token={traced.token}")
        wait(driver, lambda: body(driver, "stopped") != "", f"{label}: the pause at the start")
        driver.find_element("id", "bp-function").send_keys("glDrawArrays")
        driver.find_element("id", "bp-condition").send_keys("count == 2 && mode == GL_POINTS")
        driver.find_element("id", "bp-add").click()
        wait(driver, lambda: body(driver, "lastOk").startswith("break"), f"{label}: the breakpoint set")
        driver.find_element("id", "continue").click()
        wait(driver, lambda: body(driver, "stopped") == "glDrawArrays" and body(driver, "frame") == "2",
             f"{label}: the stop at glDrawArrays in frame 2")
        driver.find_element("id", "step-frame").click()
        wait(driver, lambda: body(driver, "stopped") == "glViewport" and body(driver, "frame") == "3",
             f"{label}: the first call of frame 3")
        viewport, alignment = state_value(driver, "GL_VIEWPORT"), state_value(driver, "GL_PACK_ALIGNMENT")
        if (viewport, alignment) != ("[0,0,64,64]", "2"):
            raise Failure(f"{label}: the page shows GL_VIEWPORT {viewport}, GL_PACK_ALIGNMENT {alignment}")
        pixel = driver.execute_script(
            "return Array.from(document.getElementById('image').getContext('2d').getImageData(0, 0, 1, 1).data);")
        if pixel != [20, 64, 128, 255]:
            raise Failure(f"{label}: the framebuffer's top-left pixel is {pixel}, frame 2 cleared to [20, 64, 128, 255]")
        if screenshot:
            driver.save_screenshot(screenshot)
        driver.find_element("id", "continue").click()
        status, _ = traced.wait()
        if status != 0:
            raise Failure(f"{label}: exit {status}: {traced.stderr()}")
        wait(driver, lambda: body(driver, "closed") == "1", f"{label}: the page to see the server go")
        print(f"{label}: breakpoint, step to frame 3, state and framebuffer read, continued to the end")
    finally:
        traced.kill()


def main():
    args = ui_client.test_arguments(__doc__, "artifacts")
    missing = headless_browser.missing_tools()
    if missing:
        print(f"ui_browser_test: error: {missing} not installed (scripts/install-deps.sh installs them)")
        return 1
    os.makedirs(args.artifacts, exist_ok=True)
    browser = headless_browser.Browser("spyglass-chromium-", window="1200,900")
    started = time.monotonic()
    try:
        for platform, profile in args.cases:
            shot = os.path.join(args.artifacts, "debugger.png") if (platform, profile) == ("osmesa", "core") else None
            debug_one(browser.driver, args, platform, profile, shot)
    except (Failure, RuntimeError, TimeoutError) as e:
        print(f"ui_browser_test: FAILED: {e}")
        return 1
    finally:
        browser.quit()
    print(f"ui_browser_test: passed in {time.monotonic() - started:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())

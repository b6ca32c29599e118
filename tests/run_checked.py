#!/usr/bin/env python3
"""Runs a test command with the checks ctest's regular-expression properties lack.

run_checked.py [--xvfb] [--status N] [--regex R] -- COMMAND [ARGS...]

--xvfb     start a private Xvfb (a display number it picks itself, -displayfd)
           for the command: $DISPLAY is set, and an argument @DISPLAY@ becomes
           the display's name; the server is stopped afterwards
--status N the exit status the command must end with (default 0); ctest's
           PASS_REGULAR_EXPRESSION ignores it, so a crash that printed the
           right text would pass
--regex R  a Python regular expression its output (stdout, then stderr) must match
Without --status and --regex the command's own exit status is returned and its
output passes through untouched (a test runner's --gtest_list_tests, say).
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "oracle"))
from xserver import PrivateXvfb, XvfbError  # noqa: E402


def run(args, env):
    command = [a.replace("@DISPLAY@", env.get("DISPLAY", "")) for a in args.command]
    if args.status is None and args.regex is None:
        return subprocess.run(command, env=env).returncode
    result = subprocess.run(command, env=env, capture_output=True, text=True)
    output = result.stdout + result.stderr
    sys.stdout.write(output)
    want = 0 if args.status is None else args.status
    if result.returncode != want:
        print(f"run_checked: exit status {result.returncode}, expected {want}")
        return 1
    if args.regex is not None and not re.search(args.regex, output, re.DOTALL):
        print(f"run_checked: the output does not match {args.regex!r}")
        return 1
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--xvfb", action="store_true")
    parser.add_argument("--status", type=int)
    parser.add_argument("--regex")
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    if args.command[:1] == ["--"]:
        args.command = args.command[1:]
    if not args.command:
        parser.error("no command")
    env = dict(os.environ)
    if not args.xvfb:
        return run(args, env)
    with tempfile.TemporaryDirectory(prefix="run-checked-") as tmp:
        try:
            xvfb = PrivateXvfb(tmp)
        except XvfbError as e:
            print(f"run_checked: error: {e}")
            return 1
        try:
            env["DISPLAY"] = xvfb.display
            return run(args, env)
        finally:
            xvfb.stop()


if __name__ == "__main__":
    sys.exit(main())

"""A fuzz loop for the registry parser: mutated registries give a clean
result (exit 0) or one `glgen: error: ` line (exit 1), never a traceback.

Usage: fuzz_registry.py [--seconds S] [--seed N] [--save DIR]

Seeds are the test suite's small registry and a slice of the real gl.xml
(its types, some enums, commands, a feature and an extension). Each round
mutates one seed, at the byte level (flip, delete, duplicate, insert a
token) or at the element level (drop, duplicate or swap an element, or
replace an attribute value), and runs glgen in this process through
everything but the emitters' file output (--dump-model to a temporary
file). A failure saves its input to DIR and is replayed first on later
runs (files named fuzz_regressions/*.xml are checked in).
"""

import argparse
import os
import random
import re
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from helpers import ERROR_PREFIX, GL_XML, run_cli  # noqa: E402
from test_malformed import SMALL_REGISTRY  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
REGRESSIONS = os.path.join(HERE, "fuzz_regressions")
TOKENS = ["<", ">", "</", "/>", "&", "&amp;", '"', "'", "<!--", "-->", "<![CDATA[", "]]>", "\x00", "\xff",
          "<type>", "</type>", "<name>", "</name>", "<ptype>", "<param>", "<proto>", "<command>", "<enum ",
          'value="0x"', 'value="-1"', 'value="99999999999999999999"', 'name=""', 'group="', 'api="gles2"',
          'supported="gl|"', 'number="x.y"', 'len="', "*", "const ", "void", "GLenum", "\n", " " * 200]


def real_slice():
    """Types, the first enums, commands and a feature of gl.xml: a realistic seed."""
    with open(GL_XML, encoding="utf-8") as f:
        text = f.read()
    types = re.search(r"<types>.*?</types>", text, re.S).group(0)
    enums = re.search(r"<enums namespace=\"GL\".*?</enums>", text, re.S).group(0)
    commands = re.search(r"<commands namespace=\"GL\">", text).end()
    command_block = "\n".join(re.findall(r"<command>.*?</command>", text[commands:commands + 60000], re.S)[:40])
    feature = re.search(r"<feature api=\"gl\" name=\"GL_VERSION_1_0\".*?</feature>", text, re.S).group(0)
    return (f'<?xml version="1.0" encoding="UTF-8"?>\n<registry>\n{types}\n{enums}\n'
            f'<commands namespace="GL">\n{command_block}\n</commands>\n{feature}\n</registry>\n')


ELEMENT = re.compile(r"<(\w+)[^<>]*?(?:/>|>.*?</\1>)", re.S)
ATTRIBUTE = re.compile(r'(\w+)="([^"]*)"')


def mutate(text, rng):
    for _ in range(rng.randint(1, 4)):
        kind = rng.randrange(8)
        if not text:
            return rng.choice(TOKENS)
        i = rng.randrange(len(text))
        if kind == 0:  # flip a character
            text = text[:i] + chr(rng.randrange(1, 0x250)) + text[i + 1:]
        elif kind == 1:  # delete a run
            text = text[:i] + text[i + rng.randint(1, 64):]
        elif kind == 2:  # duplicate a run
            j = i + rng.randint(1, 256)
            text = text[:j] + text[i:j] + text[j:]
        elif kind == 3:  # insert a token
            text = text[:i] + rng.choice(TOKENS) + text[i:]
        else:  # element level
            elements = [m.span() for m in ELEMENT.finditer(text, max(0, i - 2000), i + 2000)]
            if not elements:
                continue
            a, b = rng.choice(elements)
            if kind == 4:
                text = text[:a] + text[b:]
            elif kind == 5:
                text = text[:b] + text[a:b] + text[b:]
            elif kind == 6:
                c, d = rng.choice(elements)
                if (a, b) < (c, d) and b <= c:
                    text = text[:a] + text[c:d] + text[b:c] + text[a:b] + text[d:]
            else:
                attrs = list(ATTRIBUTE.finditer(text, a, b))
                if attrs:
                    m = rng.choice(attrs)
                    text = text[:m.start(2)] + rng.choice(["", "0", "-1", "0xZZ", "x" * 300, "gl|gles2", "GL_FOO"]) + text[m.end(2):]
    return text


def check(path, scratch):
    """None when glgen behaved; else what went wrong."""
    rc, out, err = run_cli(["--registry", path, "--api", "gl", "--dump-model", os.path.join(scratch, "model.json")])
    if "Traceback" in err:
        return "traceback:\n" + err
    if rc == 0:
        return None
    lines = err.splitlines()
    if rc != 1 or len(lines) != 1 or not lines[0].startswith(ERROR_PREFIX):
        return f"exit {rc}, stderr {err!r}"
    return None


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seconds", type=float, default=30)
    p.add_argument("--seed", type=int, default=int(time.time()))
    p.add_argument("--save", default=os.path.join(tempfile.gettempdir(), "glgen-fuzz-failures"))
    args = p.parse_args()
    rng = random.Random(args.seed)
    failures = 0
    with tempfile.TemporaryDirectory(prefix="glgen-fuzz-") as scratch:
        path = os.path.join(scratch, "registry.xml")
        replayed = sorted(os.listdir(REGRESSIONS)) if os.path.isdir(REGRESSIONS) else []
        for name in replayed:
            problem = check(os.path.join(REGRESSIONS, name), scratch)
            if problem:
                print(f"fuzz_registry: regression {name}: {problem}")
                failures += 1
        seeds = [SMALL_REGISTRY, real_slice()]
        rounds, outcomes = 0, {"ok": 0, "error": 0}
        deadline = time.monotonic() + args.seconds
        while time.monotonic() < deadline:
            text = mutate(rng.choice(seeds), rng)
            with open(path, "w", encoding="utf-8", errors="surrogatepass") as f:
                f.write(text)
            problem = check(path, scratch)
            rounds += 1
            if problem:
                failures += 1
                os.makedirs(args.save, exist_ok=True)
                saved = os.path.join(args.save, f"failure-{args.seed}-{rounds}.xml")
                with open(saved, "w", encoding="utf-8", errors="surrogatepass") as f:
                    f.write(text)
                print(f"fuzz_registry: {saved}: {problem.splitlines()[-1]}")
            else:
                rc_ok = not os.path.exists(os.path.join(scratch, "model.json"))
                outcomes["error" if rc_ok else "ok"] += 1
                if not rc_ok:
                    os.remove(os.path.join(scratch, "model.json"))
    print(f"fuzz_registry: seed {args.seed}, {len(replayed)} regressions replayed, {rounds} mutants: "
          f"{outcomes['ok']} parsed, {outcomes['error']} clean errors, {failures} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

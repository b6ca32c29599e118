"""A spyglass trace against the program's own record of its calls.

The record (tests/spyglass/programs/spy_record.h) is written by the program's
code before each call: "PID THREAD NAME ARG...". The trace must hold the same
calls, per process and per thread, in the same order, with the same function
names and scalar arguments. Enum names in the trace are turned back into
values with the registry read independently (registry.read_enum_values), so
"GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT" is compared as 0x4100.

Lines the comparison ignores: comments (// ...), Error: lines, and calls marked
"// nested" (made by a GL library inside another call, not by the program).
"""
import re
import struct
import urllib.parse

CALL = re.compile(r"^(?:\[T(\d+)\] )?([A-Za-z_][A-Za-z0-9_]*)\((.*)\)(?: = (.*?))?;(?: // (.*))?$")
WORDS = {"True": 1, "False": 0, "NULL": 0}


def split_arguments(text):
    """Top-level comma-separated arguments; quotes, brackets and comments kept whole."""
    args, depth, quote, start, i = [], 0, False, 0, 0
    while i < len(text):
        c = text[i]
        if quote:
            if c == "\\":
                i += 1
            elif c == '"':
                quote = False
        elif c == '"':
            quote = True
        elif text.startswith("/*", i):
            i = text.index("*/", i) + 1
        elif c in "([":
            depth += 1
        elif c in ")]":
            depth -= 1
        elif c == "," and depth == 0:
            args.append(text[start:i].strip())
            start = i + 1
        i += 1
    if text.strip():
        args.append(text[start:].strip())
    return args


def parse_trace(text):
    """[(thread, name, [argument text])] of the program's calls, in order.
    A line without a thread tag was written while one thread had called GL."""
    calls = []
    for line in text.splitlines():
        m = CALL.match(line)
        if not m or (m.group(5) or "").startswith("nested"):
            continue
        calls.append((int(m.group(1) or 1), m.group(2), split_arguments(m.group(3))))
    return calls


def parse_record(text):
    """{pid: [(thread, name, [(type, value)])]} in the order the program wrote them."""
    processes = {}
    for line in text.splitlines():
        words = line.split()
        if len(words) < 3:
            continue
        args = []
        for w in words[3:]:
            if w == "*":
                args.append(("p", None))
            elif w.startswith("s:"):
                args.append(("s", urllib.parse.unquote(w[2:])))
            elif re.fullmatch(r"-?\d+", w):
                args.append(("i", int(w)))
            else:
                args.append(("f", float(w)))
        processes.setdefault(int(words[0]), []).append((int(words[1]), words[2], args))
    return processes


def as_float32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def scalar_value(token, enums):
    """The integer a trace token stands for: decimal, hex, names or'd together."""
    token = re.sub(r"/\*.*?\*/", "", token).strip()
    total = 0
    for part in token.split("|"):
        part = part.strip()
        if part in WORDS:
            total |= WORDS[part]
        elif part in enums:
            total |= enums[part]
        else:
            total |= int(part, 0)
    return total & 0xFFFFFFFF if total >= 0 else total


def same_argument(kind, want, token, enums):
    if kind == "p":
        return True
    try:
        if kind == "f":  # a double exactly, or a float (the record cannot tell which)
            return float(token) == want or as_float32(float(token)) == as_float32(want)
        if kind == "s":
            # A string the tracer cut ("...") matches on what it printed.
            shown = token[1:-1] if token.startswith('"') else token
            shown = shown.encode().decode("unicode_escape")
            return shown.endswith("...") and want.startswith(shown[:-3]) or shown == want
        return scalar_value(token, enums) == (want & 0xFFFFFFFF if want < 0 and kind == "u" else want)
    except (ValueError, KeyError):
        return False


def compare_thread(recorded, traced, enums):
    """Differences between one thread's record and its trace, at most a few."""
    out = []
    for i in range(max(len(recorded), len(traced))):
        if i >= len(recorded):
            out.append(f"call {i + 1}: traced {traced[i][1]} that the program did not make")
        elif i >= len(traced):
            out.append(f"call {i + 1}: the program's {recorded[i][1]} is missing from the trace")
        else:
            _, name, args = recorded[i]
            _, tname, targs = traced[i]
            if name != tname:
                out.append(f"call {i + 1}: the program called {name}, the trace says {tname}")
            elif len(args) != len(targs):
                out.append(f"call {i + 1}: {name} with {len(args)} arguments, traced with {len(targs)}")
            else:
                for k, ((kind, want), token) in enumerate(zip(args, targs)):
                    if not same_argument(kind, want, token, enums):
                        out.append(f"call {i + 1}: {name} argument {k + 1}: the program passed "
                                   f"{want!r}, the trace says {token}")
        if len(out) >= 5:
            break
    return out


def compare(record_text, trace_text, enums):
    """Differences between one process's record and its trace."""
    processes = parse_record(record_text)
    if len(processes) != 1:
        return [f"expected the record of one process, found {len(processes)}"]
    return compare_process(next(iter(processes.values())), trace_text, enums)


def compare_processes(record_text, first_trace, child_traces, enums):
    """Differences between a record of several processes and their traces:
    the first process to record (the traced program) with first_trace, and
    each other pid with child_traces[pid] (spyglass's FILE.<pid>)."""
    processes = parse_record(record_text)
    if not processes:
        return ["the record is empty"]
    first, *children = processes  # dicts keep the order of each pid's first line
    differences = [f"process {first}: {d}" for d in compare_process(processes[first], first_trace, enums)]
    if sorted(children) != sorted(child_traces):
        differences.append(f"the record has child processes {sorted(children)}, the traces {sorted(child_traces)}")
    for pid in children:
        differences += [f"process {pid}: {d}" for d in
                        compare_process(processes[pid], child_traces.get(pid, ""), enums)]
    return differences


def compare_process(recorded, trace_text, enums):
    """Differences between one process's recorded calls and its trace. Threads
    are paired by their sequences: the tracer numbers threads in the order of
    their first traced call, the record in the order of their first recorded one."""
    by_thread = lambda calls: {t: [c for c in calls if c[0] == t] for t in sorted({c[0] for c in calls})}
    want, got = by_thread(recorded), by_thread(parse_trace(trace_text))
    if len(want) != len(got):
        return [f"the program recorded {len(want)} threads, the trace has {len(got)}"]
    differences = []
    unpaired = list(got.values())
    for thread, calls in want.items():
        # The nearest by length and opening calls, then compared whole.
        nearest = min(unpaired, key=lambda g: (abs(len(g) - len(calls)),
                                               len(compare_thread(calls[:50], g[:50], enums))))
        unpaired.remove(nearest)
        differences += [f"thread {thread}: {d}" for d in compare_thread(calls, nearest, enums)]
    return differences

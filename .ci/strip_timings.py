#!/usr/bin/env python3
"""Removes the top-level "timings_s" object (wall seconds per phase, different on every run)
from results.json files, leaving every other line as the program wrote it, so that the
reference outputs in outputs/ hold no timings (tests/programs compares them without).
Usage: strip_timings.py FILE...   (files without timings_s are left alone)."""
import json
import re
import sys


def strip(text):
    lines = text.split("\n")
    indent = None
    for k, line in enumerate(lines):
        m = re.match(r'^( +)"timings_s": (\{\}|\{)(,?)$', line)
        if m and (indent is None or len(m.group(1)) == indent):
            start, indent = k, len(m.group(1))
            break
    else:
        return text
    end = start
    if m.group(2) == "{":
        close = re.compile("^" + " " * indent + r"\}(,?)$")
        while not close.match(lines[end]):
            end += 1
        last_key = close.match(lines[end]).group(1) == ""
    else:
        last_key = m.group(3) == ""
    del lines[start:end + 1]
    if last_key:   # the key before it becomes the last one: no comma
        lines[start - 1] = re.sub(r",$", "", lines[start - 1])
    return "\n".join(lines)


def main(paths):
    for path in paths:
        with open(path, encoding="utf-8") as f:
            text = f.read()
        out = strip(text)
        if out == text:
            continue
        before, after = json.loads(text), json.loads(out)
        before.pop("timings_s")
        if before != after:
            sys.exit(f"{path}: stripping timings_s changed something else")
        with open(path, "w", encoding="utf-8") as f:
            f.write(out)
        print(f"{path}: timings_s removed")


if __name__ == "__main__":
    main(sys.argv[1:])

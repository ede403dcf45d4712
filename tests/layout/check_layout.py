#!/usr/bin/env python3
"""Layout rules of railfreq (ARCHITECTURE.md), run by ctest as LayoutTest.*:

  includes   an #include never runs upward against the layer order below, and a module's
             private headers (src/<module>/…) are included only by that module (and the
             application's headers in src/app/ by programs/ too).
             Tests of a module may also include the numerical layers up to `timesim` (the
             linearizer and the integrator are independent routes for checking an element),
             never general_vehicle, tsc, studies or app: standard vehicles come from the
             fixtures of tests/support, whose headers obey the same bound;
  files      no source file under src/, include/ or programs/ is longer than 800 lines;
  functions  no function body in src/ or programs/ is longer than 150 lines.

Usage: check_layout.py ROOT {includes|files|functions}. Prints each violation as
`path:line: message` and exits 1 if there is any, 0 otherwise.
"""
import os
import re
import sys

# Bottom to top. Modules on one line are siblings: they may not include each other.
LAYERS = [
    ["core"],
    ["units"],
    ["deck"],
    ["contact", "track", "psd"],
    ["model"],
    ["linearize"],
    ["analysis"],
    ["timesim"],
    ["report"],
    ["sweep"],
    ["general_vehicle"],
    ["tsc"],
    ["studies"],
    ["app"],
    ["programs", "support"],
]
LEVEL = {m: i for i, mods in enumerate(LAYERS) for m in mods}
MAX_FILE_LINES = 800
MAX_FUNCTION_LINES = 150
SOURCE_ENDINGS = (".h", ".cc", ".cc.in")


def module_of(rel):
    """The module a file belongs to, or None if it is not under a checked folder."""
    parts = rel.split("/")
    if parts[0] == "programs":
        return "programs"
    if parts[0] == "src" and len(parts) > 2:
        return parts[1]
    if parts[0] == "include" and len(parts) > 3 and parts[1] == "railfreq":
        return parts[2]
    if parts[0] == "tests" and len(parts) > 2:
        if parts[1] == "support":
            return "support" if rel.endswith(".cc") else "timesim"
        if parts[1] in ("programs", "layout"):
            return "programs"
        return parts[1]
    return None


def allowed_level(rel, mod):
    """The highest layer `rel` may include."""
    if rel.startswith("tests/"):
        return max(LEVEL[mod], LEVEL["timesim"])
    return LEVEL[mod]


def included_module(path):
    """(module, private) of an #include "…" path, or None for a non-railfreq header."""
    parts = path.split("/")
    if parts[0] == "railfreq" and len(parts) > 2:
        return parts[1], False
    if len(parts) > 2 and parts[1] == "internal" and parts[0] in LEVEL:
        return parts[0], True
    if len(parts) > 1 and parts[0] in LEVEL and parts[0] not in ("support", "programs"):
        return parts[0], True
    return None


def source_files(root, folders):
    for folder in folders:
        for dirpath, _, names in os.walk(os.path.join(root, folder)):
            for name in sorted(names):
                if name.endswith(SOURCE_ENDINGS):
                    full = os.path.join(dirpath, name)
                    yield os.path.relpath(full, root), full


INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def check_includes(root):
    problems = []
    for rel, full in source_files(root, ["src", "include", "programs", "tests"]):
        mod = module_of(rel)
        if mod is None:
            continue
        if mod not in LEVEL:
            problems.append(f"{rel}:1: module '{mod}' is not in the layer order")
            continue
        with open(full, encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = included_module(m.group(1))
                if target is None:
                    continue
                tmod, private = target
                if tmod not in LEVEL:
                    problems.append(f"{rel}:{number}: includes '{m.group(1)}' of unknown module '{tmod}'")
                elif (private and tmod != mod and not rel.startswith("tests/" + tmod + "/") and
                      not (tmod == "app" and mod == "programs")):
                    problems.append(f"{rel}:{number}: includes '{m.group(1)}', a private header of '{tmod}'")
                elif tmod != mod and (LEVEL[tmod] > allowed_level(rel, mod) or
                                      (LEVEL[tmod] == LEVEL[mod] and not rel.startswith("tests/"))):
                    how = "a sibling" if LEVEL[tmod] == LEVEL[mod] else "a higher layer"
                    problems.append(f"{rel}:{number}: '{mod}' includes '{m.group(1)}' of {how} ('{tmod}')")
    return problems


def check_files(root):
    problems = []
    for rel, full in source_files(root, ["src", "include", "programs"]):
        with open(full, encoding="utf-8") as f:
            n = sum(1 for _ in f)
        if n > MAX_FILE_LINES:
            problems.append(f"{rel}:{n}: {n} lines (at most {MAX_FILE_LINES})")
    return problems


def strip_comments_and_strings(text):
    """Blanks comments, string and character literals (raw strings too), keeping newlines."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "R" and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            k = text.find("(", i + 2)
            delim = text[i + 2:k]
            j = text.find(")" + delim + '"', k)
            j = n if j < 0 else j + len(delim) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(text):
    """(name, first line, last line) of every function body at namespace or class scope."""
    code = strip_comments_and_strings(text)
    code = re.sub(r"^\s*#.*$", lambda m: " " * len(m.group(0)), code, flags=re.M)
    found = []
    stack = []          # scope kinds: ns, class, func, other
    header_start = 0    # where the text before the next '{' at declaration scope begins
    for i, c in enumerate(code):
        if c in ";}" and (not stack or stack[-1] in ("ns", "class")):
            if c == "}":
                pass
            header_start = i + 1
        if c == "{":
            if stack and stack[-1] in ("func", "other"):
                stack.append("inner")
                continue
            header = code[header_start:i]
            flat = " ".join(header.split())
            if re.search(r"\bnamespace\b|\bextern\s*$", flat) or flat.endswith('extern'):
                kind = "ns"
            elif re.search(r"\b(struct|class|union|enum)\b[^()]*$", flat):
                kind = "class"
            elif "(" in flat and ")" in flat and "=" not in flat.split("(")[0]:
                kind = "func"
            else:
                kind = "other"
            stack.append(kind)
            if kind == "func":
                first = code.count("\n", 0, header_start + len(header) - len(header.lstrip())) + 1
                name = re.findall(r"([~\w:]+)\s*\(", flat)
                found.append([name[0] if name else "?", first, None, len(stack)])
            header_start = i + 1
        elif c == "}":
            if not stack:
                continue
            kind = stack.pop()
            if kind == "func":
                for f in reversed(found):
                    if f[2] is None and f[3] == len(stack) + 1:
                        f[2] = code.count("\n", 0, i) + 1
                        break
            if not stack or stack[-1] in ("ns", "class"):
                header_start = i + 1
    return [(f[0], f[1], f[2]) for f in found if f[2] is not None]


def check_functions(root):
    problems = []
    for rel, full in source_files(root, ["src", "programs"]):
        with open(full, encoding="utf-8") as f:
            text = f.read()
        for name, first, last in functions(text):
            n = last - first + 1
            if n > MAX_FUNCTION_LINES:
                problems.append(f"{rel}:{first}: function {name} is {n} lines (at most {MAX_FUNCTION_LINES})")
    return problems


def main():
    if len(sys.argv) != 3 or sys.argv[2] not in ("includes", "files", "functions"):
        print(__doc__, file=sys.stderr)
        return 2
    root, what = sys.argv[1], sys.argv[2]
    problems = {"includes": check_includes, "files": check_files, "functions": check_functions}[what](root)
    for p in problems:
        print(p)
    print(f"{what}: {len(problems)} violation(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Size limits of our code: no function over 80 lines, no source file over 600.

Usage: tools/size_check.py [--list | --self-test] [ROOT]   (ROOT: the repository, default: this file's parent)

Checks every tracked C/C++ source and header (git ls-files) and every tracked Python file.
Function lengths: Python from its syntax tree (def to its last line); C and C++ by a brace scan
over the text with comments, strings and character literals blanked: a `{` at namespace or class
level whose head (the text since the previous `;`, `{` or `}` at that level) has a parameter list
and is not a class, struct, union, enum, namespace or initialiser starts a function, which ends
at the matching `}`. Lambdas and local classes count towards the function that holds them. The
scan is a heuristic; it errs on the side of reporting (a macro-heavy head may be taken for a
function), never silently skips a file.

What is still over the limits is listed in tools/size_allowlist.txt, one entry a line:
    PATH[::FUNCTION] LINES OWNER REASON...
LINES is the size recorded when the entry was made: the item may shrink but not grow beyond it.
An entry whose item is now within the limit, or no longer exists, is an error too (remove it),
so that the list only holds what is really over. Exit status: 0 clean, 1 a violation, 2 usage.
"""
from __future__ import annotations

import ast
import re
import subprocess
import sys
from pathlib import Path

MAX_FUNCTION = 80
MAX_FILE = 600
C_EXT = (".c", ".cpp", ".h", ".hpp")
NOT_FUNCTION_HEAD = re.compile(
    r"^\s*(template\s*<.*>\s*)?(class|struct|union|enum|namespace|extern\s+\"C\")\b"
)
CONTROL = re.compile(r"^\s*(if|for|while|switch|catch|do|else|try)\b")


def blank_c(text: str) -> str:
    """Comments, string and character literals replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        nxt = text[i + 1] if i + 1 < n else ""
        if c == "/" and nxt == "/":
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif c == "/" and nxt == "*":
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "R" and nxt == '"':  # raw string R"delim( ... )delim"
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if m:
                end = text.find(")" + m.group(1) + '"', i)
                end = n if end < 0 else end + len(m.group(1)) + 2
                out.append(re.sub(r"[^\n]", " ", text[i:end]))
                i = end
            else:
                out.append(c)
                i += 1
        elif c in "\"'":
            if c == "'" and i > 0 and (text[i - 1].isalnum()):  # digit separator 1'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(" " * (j - i))
            i = j
        elif c == "#" and (i == 0 or text[i - 1] == "\n"):  # preprocessor line (with continuations)
            j = i
            while True:
                k = text.find("\n", j)
                if k < 0:
                    k = n
                    break
                if text[k - 1] != "\\":
                    break
                j = k + 1
            out.append(re.sub(r"[^\n]", " ", text[i:k]))
            i = k
        else:
            out.append(c)
            i += 1
    return "".join(out)


def c_functions(text: str) -> list[tuple[str, int, int]]:
    """(name, first line, line count) of each function of a C/C++ text."""
    s = blank_c(text)
    found = []
    # stack entries: kind ('scope' where functions may start, 'func', 'block'), start offset, name
    stack: list[tuple[str, int, str]] = []
    head_start = 0
    for i, c in enumerate(s):
        if c == ";":
            if not stack or stack[-1][0] == "scope":
                head_start = i + 1
        elif c == "{":
            in_scope = not stack or stack[-1][0] == "scope"
            if not in_scope:
                stack.append(("block", i, ""))
                continue
            head = s[head_start:i]
            flat = " ".join(head.split())
            if NOT_FUNCTION_HEAD.match(flat) or "(" not in flat or CONTROL.match(flat):
                kind = "scope" if NOT_FUNCTION_HEAD.match(flat) or not flat.endswith(")") else "block"
                # `X x{...}` / `= {` initialisers at scope level: a block (no function inside).
                if not NOT_FUNCTION_HEAD.match(flat):
                    kind = "block"
                stack.append((kind, i, ""))
            elif re.search(r"=\s*(\[[^\]]*\]\s*(\([^)]*\))?)?\s*$", flat) or flat.endswith("="):
                stack.append(("block", i, ""))
            else:
                m = re.search(r"([~\w:]+(?:operator\s*\S+)?)\s*\(", flat)
                name = m.group(1) if m else flat[:40]
                t = re.match(r"^(TEST(?:_F|_P)?)\s*\(\s*(\w+)\s*,\s*(\w+)\s*\)", flat)
                if t:  # GoogleTest: the test's own name
                    name = f"{t.group(1)}({t.group(2)},{t.group(3)})"
                stack.append(("func", i, name))
            head_start = i + 1
        elif c == "}":
            if not stack:
                continue
            kind, start, name = stack.pop()
            if kind == "func":
                first = s.count("\n", 0, start) + 1
                last = s.count("\n", 0, i) + 1
                found.append((name, first, last - first + 1))
            if not stack or stack[-1][0] == "scope":
                head_start = i + 1
    return found


def py_functions(text: str) -> list[tuple[str, int, int]]:
    out = []
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            first = min([node.lineno] + [d.lineno for d in node.decorator_list])
            out.append((node.name, first, node.end_lineno - first + 1))
    return out


def measure(root: Path) -> dict[str, int]:
    """Every item over a limit: 'path' or 'path::function' -> lines."""
    files = subprocess.run(
        ["git", "ls-files", "*.c", "*.cpp", "*.h", "*.hpp", "*.py"],
        cwd=root, check=True, capture_output=True, text=True,
    ).stdout.split()
    over: dict[str, int] = {}
    for rel in files:
        p = root / rel
        if not p.is_file():
            continue
        text = p.read_text(encoding="utf-8", errors="replace")
        n = text.count("\n") + (0 if text.endswith("\n") or not text else 1)
        if n > MAX_FILE:
            over[rel] = n
        funcs = py_functions(text) if rel.endswith(".py") else c_functions(text)
        for name, _first, length in funcs:
            if length > MAX_FUNCTION:
                key = f"{rel}::{name}"
                over[key] = max(over.get(key, 0), length)
    return over


def read_allowlist(path: Path) -> dict[str, tuple[int, str]]:
    entries = {}
    for no, line in enumerate(path.read_text().splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        parts = line.split(None, 3)
        if len(parts) < 4 or not parts[1].isdigit():
            sys.exit(f"{path}:{no}: expected 'PATH[::FUNCTION] LINES OWNER REASON', got: {line}")
        entries[parts[0]] = (int(parts[1]), f"{parts[2]}: {parts[3]}")
    return entries


def self_test() -> int:
    """The scanner on small texts: a long function is found with its length, a class, a
    namespace, an initialiser and braces in strings and comments are not functions."""
    body = "\n".join(f"  x += {i};" for i in range(81))
    text = (
        "namespace a {\nstruct S {\n  int f(int x) {\n" + body + "\n    return x;\n  }\n};\n"
        'const char* k = "{ not a brace";  // { nor this\n'
        "static const int t[] = {1, 2};\n"
        "int g() { return 1; }\n}  // namespace a\n"
    )
    got = {name: n for name, _first, n in c_functions(text)}
    want = {"f": 84, "g": 1}
    if got != want:
        print(f"size_check self-test: expected {want}, got {got}")
        return 1
    print("size_check self-test: ok")
    return 0


def main(argv: list[str]) -> int:
    if "--self-test" in argv:
        return self_test()
    args = [a for a in argv if not a.startswith("--")]
    root = Path(args[0]) if args else Path(__file__).resolve().parent.parent
    over = measure(root)
    if "--list" in argv:
        for key, n in sorted(over.items()):
            print(f"{key} {n}")
        return 0
    allow = read_allowlist(root / "tools/size_allowlist.txt")
    errors = []
    for key, n in sorted(over.items()):
        limit = MAX_FILE if "::" not in key else MAX_FUNCTION
        if key not in allow:
            errors.append(f"{key}: {n} lines, over the limit of {limit} (split it, see issue 12)")
        elif n > allow[key][0]:
            errors.append(f"{key}: {n} lines, grew beyond its allowlisted {allow[key][0]}")
    for key in sorted(set(allow) - set(over)):
        errors.append(f"tools/size_allowlist.txt: {key} is within the limits now: remove the entry")
    for e in errors:
        print("size_check: " + e)
    print(f"size_check: {len(over)} items over the limits, {len(allow)} allowlisted, "
          f"{len(errors)} problems")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

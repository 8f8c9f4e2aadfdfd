#!/usr/bin/python3
"""The command line stays thin (docs/architecture.md): no file in sweeps/cli over 250 lines and
no function there (a lambda counts) over 60, so that real work lives in the libraries.

Usage: thin_cli.py SOURCE_DIR
A function is a brace block opened on a line whose code, before the brace, ends with ')' or
'-> TYPE' (a definition or a lambda; control statements inside a function are smaller than it).
Strings, characters and comments are skipped when braces are counted."""
import pathlib
import re
import sys

MAX_FILE, MAX_FUNCTION = 250, 60


def code_of(text):
    """The text with strings, character literals and comments blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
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
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (j + 1 - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(code):
    """(first line, line count) of every function-like block."""
    lines = code.split("\n")
    stack, found = [], []
    for number, line in enumerate(lines, 1):
        for col, ch in enumerate(line):
            if ch == "{":
                before = (("\n".join(lines[max(0, number - 3):number - 1]) + "\n" + line[:col]).rstrip())
                is_function = bool(re.search(r"(\)|->\s*[\w:<>]+|\)\s*(const|override|noexcept|mutable))\s*$", before))
                stack.append((number, is_function))
            elif ch == "}" and stack:
                start, is_function = stack.pop()
                if is_function:
                    found.append((start, number - start + 1))
    return found


def main():
    root = pathlib.Path(sys.argv[1])
    problems = []
    for path in sorted((root / "sweeps" / "cli").glob("*.[ch]pp")):
        text = path.read_text()
        rel = path.relative_to(root)
        if text.count("\n") > MAX_FILE:
            problems.append(f"{rel}: {text.count(chr(10))} lines (at most {MAX_FILE})")
        for start, length in functions(code_of(text)):
            if length > MAX_FUNCTION:
                problems.append(f"{rel}:{start}: a function of {length} lines (at most {MAX_FUNCTION})")
    if problems:
        print("the command line holds real work:\n  " + "\n  ".join(problems))
        return 1
    print(f"sweeps/cli: every file within {MAX_FILE} lines, every function within {MAX_FUNCTION}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

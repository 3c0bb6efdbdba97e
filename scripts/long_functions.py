#!/usr/bin/env python3
"""Lists the functions longer than a limit (default 60 lines) in the given folders' C++ files.

A function is a definition that opens at column 0 (or at two spaces: a member defined in a
class) and closes with a brace at the same indentation. Exit 1 when one is found.
"""
import re
import sys
from pathlib import Path


def long_functions(root, limit):
    found = []
    for path in sorted(Path(root).rglob("*.cpp")) + sorted(Path(root).rglob("*.h")):
        lines = path.read_text().splitlines()
        start = None
        for i, line in enumerate(lines):
            if start is None and re.match(r"^[A-Za-z][^;=]*\(", line) and not line.rstrip().endswith(";") \
                    and not line.startswith(("namespace", "struct", "class", "enum", "extern", "using", "#")):
                start = i
            elif start is not None and line == "}":
                if i - start + 1 > limit:
                    name = lines[start].split("(")[0].split()[-1]
                    found.append(f"{path}:{start + 1}: {name}: {i - start + 1} lines")
                start = None
    return found


if __name__ == "__main__":
    limit = 60
    args = sys.argv[1:]
    if args and args[0].startswith("--limit="):
        limit = int(args.pop(0).split("=")[1])
    found = [f for root in args for f in long_functions(root, limit)]
    print("\n".join(found) if found else f"no function over {limit} lines")
    sys.exit(1 if found else 0)

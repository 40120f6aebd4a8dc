#!/usr/bin/env python3
"""The fenced code blocks of Markdown files, as scripts/readme_run.sh runs them.

Usage: doc_blocks.py OUT_DIR FILE...

For each FILE, writes OUT_DIR/<n>-<name>.<lang> for every block whose fence is ```sh, ```bash or
```python (n counts blocks over all files), and prints one line per block:
`<path of the written block> <lang> <FILE>:<line of the fence>`. Blocks under other fences
(```json, ```text, ...) are shown only and are not written. Only fences at the start of a line
count (an indented fence belongs to a list item's text and is not run either).
"""

import os
import re
import sys

RUN = {"sh": "sh", "bash": "sh", "shell": "sh", "python": "py", "py": "py"}
FENCE = re.compile(r"^```\s*([A-Za-z0-9_+-]*)")


def blocks(path):
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    out, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        lang, start = m.group(1).lower(), i + 1
        j = i + 1
        while j < len(lines) and not lines[j].startswith("```"):
            j += 1
        out.append((lang, start, "\n".join(lines[i + 1 : j]) + "\n"))
        i = j + 1
    return out


def main():
    out_dir, files = sys.argv[1], sys.argv[2:]
    n = 0
    for path in files:
        for lang, line, text in blocks(path):
            kind = RUN.get(lang)
            if kind is None:
                continue
            n += 1
            name = re.sub(r"[^A-Za-z0-9]+", "_", path).strip("_")
            dest = os.path.join(out_dir, f"{n:03d}-{name}.{kind}")
            with open(dest, "w", encoding="utf-8") as f:
                f.write(text)
            print(dest, kind, f"{path}:{line}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The include directions of docs/architecture.md hold.

Reads the table of layers from docs/architecture.md (its section "Include
directions": one row per folder, `folder` | the folders it may include) and
checks every `#include "..."` of every tracked C++ file against it: a file
belongs to the most specific folder of the table that contains it, and may only
include headers of the folders its row lists. Headers that are not in the
repository (system and vendored libraries) are not judged; third_party/ is not
read.

Usage: check_layers.py REPO_ROOT. Exit 0 when every include goes the allowed
way, 1 with one line per include against the direction otherwise (2 when the
table cannot be read).
"""
import pathlib
import re
import subprocess
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
ROW = re.compile(r'^\|\s*`([^`]+)`\s*\|([^|]*)\|')


def read_table(doc):
    rules = {}
    in_section = False
    for line in doc.read_text(encoding='utf-8').splitlines():
        if line.startswith('## '):
            in_section = line[3:].strip().lower() == 'include directions'
            continue
        if not in_section:
            continue
        m = ROW.match(line)
        if m:
            rules[m.group(1).rstrip('/')] = {f.rstrip('/') for f in re.findall(r'`([^`]+)`', m.group(2))}
    return rules


def folder_of(path, folders):
    best = None
    for f in folders:
        if path == f or path.startswith(f + '/'):
            if best is None or len(f) > len(best):
                best = f
    return best


def main():
    root = pathlib.Path(sys.argv[1]).resolve()
    doc = root / 'docs' / 'architecture.md'
    rules = read_table(doc) if doc.is_file() else {}
    if not rules:
        print('check_layers: no "Include directions" table in docs/architecture.md')
        return 2
    names = subprocess.run(['git', '-C', str(root), 'ls-files', '*.cc', '*.h', '*.hpp', '*.cpp'], check=True,
                           capture_output=True, text=True).stdout.split()
    wrong = []
    checked = 0
    unplaced = set()
    for name in names:
        if name.startswith('third_party/'):
            continue
        own = folder_of(name, rules)
        if own is None:
            unplaced.add(name.split('/')[0])
            continue
        for lineno, line in enumerate((root / name).read_text(encoding='utf-8').splitlines(), 1):
            m = INCLUDE.match(line)
            if not m or not (root / m.group(1)).is_file():
                continue
            target = folder_of(m.group(1), rules)
            if target is None:
                continue
            checked += 1
            if target not in rules[own]:
                wrong.append(f'{name}:{lineno}: {own}/ includes {m.group(1)} ({target}/ is not below it)')
    for w in wrong:
        print(w)
    for u in sorted(unplaced):
        print(f'check_layers: folder {u}/ has C++ files but no row in the table')
    print(f'check_layers: {checked} includes checked against {len(rules)} folders, {len(wrong)} against the direction')
    return 1 if wrong or unplaced else 0


if __name__ == '__main__':
    sys.exit(main())

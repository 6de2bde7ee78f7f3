#!/usr/bin/env python3
"""Every document the repository points a reader to exists and holds what it is
cited for.

Collects each `docs/<file>` citation from the tracked sources, scripts, build
files, help texts and documents (third_party/ keeps its upstream text and is not
read). The file must exist. A citation of a section, written
    docs/theory.md, "Likelihood refinement"     or     docs/theory.md, Likelihood refinement
(a comma, then a capitalised phrase or a quoted one), must name a heading of that
file: the phrase is a heading, a heading's beginning, or begins with a heading.
Several sections may be cited at once with " / " between them.

Usage: check_pointers.py REPO_ROOT. Exit 0 when every pointer holds, 1 with one
line per broken pointer otherwise.
"""
import pathlib
import re
import subprocess
import sys

CITATION = re.compile(r'\bdocs/([A-Za-z0-9_.-]+?\.(?:md|json))(?![A-Za-z0-9_])')
# A section after the file: ', "Quoted"' or ', Capitalised words' up to punctuation.
QUOTED = re.compile(r'^,\s+"([^"\n]+)"')
PHRASE = re.compile(r'^,\s+([A-Z][A-Za-z0-9\'’ /+-]*)')
SKIPPED_PREFIXES = ('third_party/', 'tests/data/')
TEXT_SUFFIXES = ('.cc', '.h', '.py', '.pyi', '.md', '.txt', '.cmake', '.sh', '.toml', '.ipynb', '.json', '.yaml',
                 '.cfg')


def normalise(text):
    text = re.sub(r'[`*"“”]', '', text).strip().lower()
    return re.sub(r'\s+', ' ', text)


def headings(path):
    found = []
    for line in path.read_text(encoding='utf-8').splitlines():
        m = re.match(r'^#{1,6}\s+(.*?)\s*#*\s*$', line)
        if m:
            found.append(normalise(m.group(1)))
    return found


def section_matches(cited, heads):
    c = normalise(cited).rstrip(' -/')
    for h in heads:
        if h == c or h.startswith(c):
            return True
        if c.startswith(h) and (len(c) == len(h) or not c[len(h)].isalnum()):
            return True
    return False


def tracked_files(root):
    out = subprocess.run(['git', '-C', str(root), 'ls-files'], check=True, capture_output=True, text=True).stdout
    for name in out.splitlines():
        if name.startswith(SKIPPED_PREFIXES) or not name.endswith(TEXT_SUFFIXES) and '.' in name.split('/')[-1]:
            continue
        yield name


def main():
    root = pathlib.Path(sys.argv[1]).resolve()
    broken = []
    cache = {}
    checked = 0
    for name in tracked_files(root):
        path = root / name
        if not path.is_file():
            continue
        try:
            text = path.read_text(encoding='utf-8')
        except UnicodeDecodeError:
            continue
        for lineno, line in enumerate(text.splitlines(), 1):
            for m in CITATION.finditer(line):
                checked += 1
                doc = root / 'docs' / m.group(1)
                where = f'{name}:{lineno}'
                if not doc.is_file():
                    broken.append(f'{where}: docs/{m.group(1)} does not exist')
                    continue
                if doc.suffix != '.md':
                    continue
                rest = line[m.end():]
                q = QUOTED.match(rest)
                p = None if q else PHRASE.match(rest)
                phrase = q.group(1) if q else (p.group(1) if p else None)
                if not phrase:
                    continue
                heads = cache.setdefault(doc, headings(doc))
                for part in phrase.split(' / '):
                    part = part.strip()
                    if part and not section_matches(part, heads):
                        broken.append(f'{where}: docs/{m.group(1)} has no section "{part}"')
    for b in broken:
        print(b)
    print(f'check_pointers: {checked} citations of docs/, {len(broken)} broken')
    return 1 if broken else 0


if __name__ == '__main__':
    sys.exit(main())

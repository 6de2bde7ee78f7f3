#!/usr/bin/env bash
# The two checks can fail: each is run on a small repository with one wrong
# include and one dangling pointer, and must say so (exit 1) there.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
git init -q .
mkdir -p docs lib fitters
cat > docs/architecture.md <<'MD'
# Architecture
## Include directions
| folder | may include |
|---|---|
| `lib` | `lib` |
| `fitters` | `lib` `fitters` |
MD
printf '#pragma once\n' > fitters/fit.h
printf '#pragma once\n#include "fitters/fit.h"\n' > lib/core.h
# The folder name is passed in, so that this script holds no broken pointer itself.
d=docs
printf '// see %s/architecture.md, "Include directions" and %s/missing.md\n' "$d" "$d" > lib/core.cc
printf '// see %s/architecture.md, "No such heading"\n' "$d" > fitters/fit.cc
git add -A
set +e
python3 "$here/check_layers.py" . > layers.out; layers=$?
python3 "$here/check_pointers.py" . > pointers.out; pointers=$?
set -e
cat layers.out pointers.out
[ "$layers" -eq 1 ] && grep -q 'lib/core.h:2: lib/ includes fitters/fit.h' layers.out
[ "$pointers" -eq 1 ] && grep -q "$d/missing.md does not exist" pointers.out &&
  grep -q 'has no section "No such heading"' pointers.out && [ "$(grep -c broken pointers.out)" -eq 1 ] &&
  grep -q ', 2 broken' pointers.out
echo "self_test: both checks fail where they must"

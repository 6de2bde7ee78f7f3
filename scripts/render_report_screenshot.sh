#!/usr/bin/env bash
# Renders a report.html in headless Chromium (Debian package `chromium`) to a PNG
# screenshot of the first A4 page at 150 dpi (1240 x 1754 px), fully offline.
#
# Usage: scripts/render_report_screenshot.sh REPORT.html OUT.png [WIDTH,HEIGHT]
# Environment: CHROMIUM = browser executable (default: chromium, chromium-browser).
# Exit: 0 when OUT.png was written; 1 on a usage error or a failed render;
#       77 when no Chromium is installed (the automake "skipped" code).
set -euo pipefail

if [[ $# -lt 2 || $# -gt 3 ]]; then
  echo "usage: $0 REPORT.html OUT.png [WIDTH,HEIGHT]" >&2
  exit 1
fi
html=$1
out=$2
size=${3:-1240,1754}
if [[ ! -f $html ]]; then
  echo "$0: $html: no such file" >&2
  exit 1
fi

browser=${CHROMIUM:-}
if [[ -z $browser ]]; then
  for candidate in chromium chromium-browser; do
    if command -v "$candidate" >/dev/null 2>&1; then
      browser=$candidate
      break
    fi
  done
fi
if [[ -z $browser ]]; then
  echo "$0: no chromium found (apt-get install -y chromium)" >&2
  exit 77
fi

html_abs=$(realpath "$html")
out_dir=$(dirname "$out")
mkdir -p "$out_dir"
out_abs="$(realpath "$out_dir")/$(basename "$out")"
# A fresh, empty profile each time: no state, no first-run dialogs, nothing kept.
profile=$(mktemp -d "${TMPDIR:-/tmp}/sn-chromium-profile.XXXXXX")
log=$(mktemp "${TMPDIR:-/tmp}/sn-chromium-log.XXXXXX")
cleanup() { rm -rf "$profile" "$log"; }
trap cleanup EXIT
rm -f "$out_abs"

# The page is self-contained; the flags keep Chromium from any network access of its own.
if ! timeout 120 "$browser" \
    --headless --no-sandbox --disable-gpu --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --disable-extensions --disable-default-apps --hide-scrollbars --mute-audio \
    --user-data-dir="$profile" \
    --window-size="$size" \
    --screenshot="$out_abs" \
    "file://$html_abs" >"$log" 2>&1; then
  echo "$0: $browser failed on $html:" >&2
  tail -n 20 "$log" >&2
  exit 1
fi
if [[ ! -s $out_abs ]]; then
  echo "$0: $browser wrote no screenshot for $html:" >&2
  tail -n 20 "$log" >&2
  exit 1
fi
echo "$out"

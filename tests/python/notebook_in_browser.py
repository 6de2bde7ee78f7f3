#!/usr/bin/env python3
"""The executed quickstart notebook, looked at in headless Chromium: the page
renders, and its matplotlib figures are there (coloured curves on the page).

Usage: notebook_in_browser.py NOTEBOOK.html WORKDIR
Exit 0 pass, 1 fail, 77 skipped (no Chromium outside CI)."""
import os
import subprocess
import sys

html, workdir = sys.argv[1], sys.argv[2]
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts",
                      "render_report_screenshot.sh")
os.makedirs(workdir, exist_ok=True)
png = os.path.join(workdir, "quickstart.png")
done = subprocess.run([script, html, png, "1240,6000"], capture_output=True, text=True)
if done.returncode == 77:
    if os.environ.get("CI") == "true":
        sys.exit("CI=true but chromium is not installed (apt-get install -y chromium)")
    print("skipped: chromium not installed")
    sys.exit(77)
if done.returncode != 0:
    sys.exit(f"render failed: {done.stdout}{done.stderr}")


def stat(operations):
    out = subprocess.run(["convert", png, *operations, "info:"], capture_output=True, text=True, check=True)
    return float(out.stdout)


# A page of text and code has grey-level spread; the figures add colour.
# Measured on this notebook: spread 0.11, saturated fraction 0.009 (the curves
# and intervals of six plots); a third of that is the bound for the colour, so
# a notebook whose figures did not render (text only: 0.000) fails.
spread = stat(["-colorspace", "Gray", "-format", "%[fx:standard_deviation]"])
coloured = stat(["-colorspace", "HSL", "-channel", "G", "-separate", "+channel", "-threshold", "30%", "-format",
                 "%[fx:mean]"])
print(f"grey spread {spread:.3f}, coloured fraction {coloured:.4f}")
if spread < 0.05:
    sys.exit("the notebook page looks blank")
if coloured < 0.003:
    sys.exit("the notebook's figures did not render (no coloured curves on the page)")

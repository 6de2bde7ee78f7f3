#!/usr/bin/env bash
# Installs the Python module built in BUILD_DIR (default build) where the
# interpreters find it (docs/python.md, Installing):
#   1. `cmake --install BUILD_DIR --component python`: the package into the
#      site folder of the interpreter it was built for (Debian's /usr/bin/python3,
#      whose numpy, matplotlib and pytest scripts/setup.sh installs);
#   2. when the `python3` first on PATH is another interpreter of the same
#      Python version (pyenv, a source build) that cannot import numpy or the
#      module, a .pth file in its site folder makes it see Debian's site
#      folders too: same version, same C ABI, so numpy and sensornoise load.
# Exit 0 when `python3 -c "import sensornoise"` works afterwards.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
[[ "$build_dir" = /* ]] || build_dir="$root/$build_dir"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"

if ! ls "$build_dir"/python/sensornoise/_sensornoise*.so >/dev/null 2>&1; then
  echo "install_python_module: no Python module in $build_dir/python (pybind11-dev missing when configured?)" >&2
  exit 1
fi
$sudo cmake --install "$build_dir" --component python </dev/null >/dev/null
built_for="$(sed -n 's/^SN_PYTHON_EXECUTABLE:INTERNAL=//p' "$build_dir/CMakeCache.txt")"
site_dir="$(sed -n 's/^SN_PYTHON_SITE:INTERNAL=//p' "$build_dir/CMakeCache.txt")"
echo "install_python_module: sensornoise installed in $site_dir for $built_for" >&2

path_python="$(command -v python3 || true)"
if [ -n "$path_python" ] && ! python3 -c "import numpy, sensornoise" >/dev/null 2>&1; then
  same_version="$("$built_for" -c 'import sys; print("%d.%d" % sys.version_info[:2])')"
  its_version="$(python3 -c 'import sys; print("%d.%d" % sys.version_info[:2])')"
  if [ "$same_version" = "$its_version" ]; then
    its_site="$(python3 -c 'import site; print(site.getsitepackages()[0])')"
    debian_sites="$("$built_for" -c 'import site; print("\n".join(site.getsitepackages()))')"
    printf '%s\n' "$debian_sites" | $sudo tee "$its_site/sensornoise-debian-site.pth" >/dev/null
    echo "install_python_module: $path_python (Python $its_version) now also sees $(echo $debian_sites)" \
         "($its_site/sensornoise-debian-site.pth)" >&2
  else
    echo "install_python_module: python3 on PATH is Python $its_version; the module is for $same_version:" \
         "use $built_for" >&2
  fi
fi
python3 -c "import sensornoise" 2>/dev/null || "$built_for" -c "import sensornoise"

"""Builds the Python module `sensornoise` with the project's CMake (target
sn_python) and packages python/sensornoise with it: `pip install .`.

Environment: SN_PIP_BUILD_DIR (default build-pip), CMAKE_ARGS (extra -D...).
The C++ dependencies come from scripts/setup.sh (apt-get); see docs/python.md."""
import glob
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


def project_version():
    text = open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8").read()
    return re.search(r"project\(sensornoise VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.environ.get("SN_PIP_BUILD_DIR", os.path.join(ROOT, "build-pip"))
        configure = ["cmake", "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release", "-DSN_BUILD_TESTS=OFF",
                     "-DSN_BUILD_BENCH=OFF", f"-DPython3_EXECUTABLE={sys.executable}"]
        configure += os.environ.get("CMAKE_ARGS", "").split()
        subprocess.run(configure, check=True)
        subprocess.run(["cmake", "--build", build_dir, "--target", "sn_python", "-j", str(os.cpu_count() or 1)],
                       check=True)
        built = glob.glob(os.path.join(build_dir, "python", "sensornoise", "_sensornoise*.so"))
        if not built:
            raise RuntimeError(f"no _sensornoise module in {build_dir}/python/sensornoise (is pybind11-dev installed?)")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)


os.makedirs(os.path.join(ROOT, "build-pip"), exist_ok=True)
setup(
    version=project_version(),
    packages=["sensornoise"],
    package_dir={"": "python"},
    package_data={"sensornoise": ["__init__.pyi", "py.typed"]},
    ext_modules=[Extension("sensornoise._sensornoise", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
    # setuptools' own folders beside CMake's, not in build/ where scripts/setup.sh builds.
    options={"build": {"build_base": os.path.join("build-pip", "setuptools")},
             "egg_info": {"egg_base": "build-pip"}},
)

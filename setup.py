"""The build of `pip install .` (pyproject.toml): the project's CMake builds the module
_snakesweep and the command line `snakesweep`; the package folder CMake lays out
(BUILD/python/snakesweep: the module, the Python files, the type stubs, py.typed) goes into
the wheel, the command line into its scripts.

Environment:
  SNAKESWEEP_CMAKE_BUILD_DIR  the CMake build folder to use (default build/pip); configured with
                              the tests and benchmarks off, then built (-j2, or
                              SNAKESWEEP_BUILD_JOBS)
  SNAKESWEEP_PREBUILT         a build folder that already holds the built module and command line
                              (such as build/ after the README's set-up): packaged as it is,
                              CMake not run
The version is the CMake project's (CMakeLists.txt), the one of `snakesweep --version`.
"""
import os
import re
import shutil
import subprocess
import sys

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = os.path.dirname(os.path.abspath(__file__))


def project_version():
    text = open(os.path.join(HERE, "CMakeLists.txt"), encoding="utf-8").read()
    m = re.search(r"project\(snakesweep\s+VERSION\s+([0-9.]+)", text)
    if not m:
        sys.exit("setup.py: no `project(snakesweep VERSION x.y.z` in CMakeLists.txt")
    return m.group(1)


def cmake_build():
    """The build folder holding python/snakesweep/ and sweeps/snakesweep, built if need be."""
    prebuilt = os.environ.get("SNAKESWEEP_PREBUILT")
    if prebuilt:
        return os.path.abspath(prebuilt)
    build = os.path.abspath(os.environ.get("SNAKESWEEP_CMAKE_BUILD_DIR", os.path.join(HERE, "build", "pip")))
    jobs = os.environ.get("SNAKESWEEP_BUILD_JOBS", "2")
    subprocess.check_call(["cmake", "-S", HERE, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                           "-DSNAKESWEEP_BUILD_TESTS=OFF", "-DSNAKESWEEP_BUILD_BENCH=OFF",
                           "-DSNAKESWEEP_BUILD_PYTHON=ON", f"-DPython_EXECUTABLE={sys.executable}"])
    subprocess.check_call(["cmake", "--build", build, "-j", jobs, "--target", "_snakesweep", "snakesweep"])
    return build


class BuildWithCMake(build_py):
    """build_py that first has CMake build the module, then copies the package CMake laid out."""

    def run(self):
        build = cmake_build()
        package = os.path.join(build, "python", "snakesweep")
        if not any(f.startswith("_snakesweep") and f.endswith(".so") for f in os.listdir(package)):
            sys.exit(f"setup.py: no built module _snakesweep*.so in {package} (pybind11 missing? scripts/setup.sh)")
        target = os.path.join(self.build_lib, "snakesweep")
        os.makedirs(target, exist_ok=True)
        for f in os.listdir(package):
            if f.endswith((".py", ".pyi", ".so")) or f == "py.typed":
                shutil.copy2(os.path.join(package, f), os.path.join(target, f))
        # the command line inside the package; the entry point `snakesweep` (snakesweep._cli) runs it
        os.makedirs(os.path.join(target, "_bin"), exist_ok=True)
        shutil.copy2(os.path.join(build, "sweeps", "snakesweep"), os.path.join(target, "_bin", "snakesweep"))

setup(
    version=project_version(),
    packages=["snakesweep"],
    package_dir={"snakesweep": "python/snakesweep"},
    cmdclass={"build_py": BuildWithCMake},
    # a compiled module: the wheel is for this platform, not pure Python
    has_ext_modules=lambda: True,
    options={"build": {"build_base": os.path.join("build", "setuptools")},
             "egg_info": {"egg_base": os.path.join("build", "setuptools")}},
    entry_points={"console_scripts": ["snakesweep = snakesweep._cli:main"]},
    zip_safe=False,
)

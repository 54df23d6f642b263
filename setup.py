"""Builds the `dmo` package for pip: the Python files of python/dmo and the
extension module dmo._dmo, which it makes by configuring the CMake project
with only the library and the bindings and building the dmo_python target.
The version is the CMake project's.

DMO_CMAKE_ARGS adds configure arguments (e.g. "-DDMO_NATIVE=ON");
CMAKE_BUILD_PARALLEL_LEVEL sets the build jobs (default: all cores).
"""
import os
import pathlib
import re
import shlex
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def project_version():
    text = (ROOT / "CMakeLists.txt").read_text(encoding="utf-8")
    match = re.search(r"project\(dmo VERSION ([0-9.]+)", text)
    if not match:
        raise RuntimeError("CMakeLists.txt: no 'project(dmo VERSION ...)' line")
    return match.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(self.build_temp).resolve() / "cmake"
        configure = ["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                     "-DDMO_BUILD_TESTS=OFF", "-DDMO_BUILD_APPS=OFF", "-DDMO_BUILD_PYTHON=ON",
                     f"-DPython3_EXECUTABLE={sys.executable}"]
        configure += shlex.split(os.environ.get("DMO_CMAKE_ARGS", ""))
        subprocess.run(configure, check=True)
        if not (build / "python").is_dir():  # the top CMakeLists.txt skipped the bindings
            raise RuntimeError("CMake found no pybind11 or Python headers for "
                               f"{sys.executable}: apt-get install pybind11-dev python3-dev")
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        subprocess.run(["cmake", "--build", str(build), "--target", "dmo_python", "-j", jobs], check=True)
        # The module is built into <build>/python/dmo (python/CMakeLists.txt).
        built = build / "python" / pathlib.Path(self.get_ext_filename(ext.name))
        if not built.is_file():
            raise RuntimeError(f"{built}: the CMake build made no extension module there")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        self.copy_file(str(built), str(target))


setup(version=project_version(),
      packages=["dmo"],
      package_dir={"dmo": "python/dmo"},
      package_data={"dmo": ["__init__.pyi", "py.typed"]},
      ext_modules=[Extension("dmo._dmo", sources=[])],
      cmdclass={"build_ext": CMakeBuild})

"""Builds the Python module ompl_dirt with CMake for `python3 -m pip install .` (pyproject.toml).

The module is linked with a static libompl_dirt, so that it needs no library beside it; its shipped data (the
learned models, the vehicle files and the maps) are installed under the environment's share/ompl_dirt/, where the
module looks for them (CMAKE_INSTALL_PREFIX is the environment's prefix). The Debian packages of
scripts/install-deps.sh must be installed. JOBS sets the build's parallelism (default 2).
"""
import glob
import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE = pathlib.Path(__file__).parent.resolve()


def version():
    """The project's version, from the top-level CMakeLists.txt's project() call."""
    text = (SOURCE / "CMakeLists.txt").read_text()
    return re.search(r"project\(ompl_dirt VERSION ([0-9.]+)", text).group(1)


class CMakeModule(Extension):
    def __init__(self):
        super().__init__("ompl_dirt", sources=[])


class CMakeBuild(build_ext):
    """Configures a build of the library and the module alone, builds the module and copies it where pip wants it."""

    def build_extension(self, ext):
        build = pathlib.Path(self.build_temp).resolve() / "cmake"
        subprocess.run(["cmake", "-S", str(SOURCE), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                        "-DOMPL_DIRT_BUILD_SHARED=OFF", "-DOMPL_DIRT_BUILD_TESTS=OFF", "-DOMPL_DIRT_BUILD_DEMOS=OFF",
                        "-DOMPL_DIRT_BUILD_BENCHMARKS=OFF", "-DOMPL_DIRT_BUILD_TRAINING=OFF", "-DOMPL_DIRT_FUZZ=OFF",
                        "-DOMPL_DIRT_PYTHON=ON", "-DOMPL_DIRT_PYTHON_REQUIRED=ON", "-DOMPL_DIRT_SOURCE_DATA=OFF",
                        f"-DPython3_EXECUTABLE={sys.executable}", f"-DCMAKE_INSTALL_PREFIX={sys.prefix}"],
                       check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "ompl_dirt_python", "-j",
                        os.environ.get("JOBS", "2")], check=True)
        built = glob.glob(str(build / "python" / "ompl_dirt*.so"))
        if len(built) != 1:
            raise RuntimeError(f"expected one built module in {build / 'python'}, found {built}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


def data(folder):
    """The files of `folder` (below the source tree) as data_files entries under share/ompl_dirt/."""
    entries = []
    for directory, _, files in os.walk(SOURCE / folder):
        relative = pathlib.Path(directory).relative_to(SOURCE)
        entries.append((str(pathlib.Path("share/ompl_dirt") / relative),
                        [str(pathlib.Path(directory, f).relative_to(SOURCE)) for f in sorted(files)]))
    return entries


setup(version=version(), ext_modules=[CMakeModule()], cmdclass={"build_ext": CMakeBuild},
      data_files=data("models") + data("vehicles"))

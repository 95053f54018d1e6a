"""pip install --no-build-isolation .  — the mot3d Python package, built by CMake.

Configures and builds the `mot3d_python` target in a build folder and packages the
resulting python/mot3d folder. Environment: MOT3D_BUILD_DIR (default build/pip) reuses a
configured build folder; MOT3D_CMAKE_ARGS adds configure options, e.g.
"-DMOT3D_WITH_VIEWER=OFF" for a package without mot3d.render; MOT3D_JOBS (default 2).
"""

import os
import re
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


def project_version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        return re.search(r"project\(mot3d VERSION ([0-9.]+)", f.read()).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.path.abspath(os.environ.get("MOT3D_BUILD_DIR", os.path.join(ROOT, "build", "pip")))
        args = ["-DCMAKE_BUILD_TYPE=Release", "-DMOT3D_BUILD_TESTS=OFF", f"-DPython3_EXECUTABLE={sys.executable}"]
        args += shlex.split(os.environ.get("MOT3D_CMAKE_ARGS", ""))
        subprocess.check_call(["cmake", "-S", ROOT, "-B", build, *args])
        subprocess.check_call(["cmake", "--build", build, "--target", "mot3d_python",
                               "-j", os.environ.get("MOT3D_JOBS", "2")])
        # The whole package folder (extension + .py + .pyi) goes where setuptools collects.
        dest = os.path.join(os.path.abspath(self.build_lib), "mot3d")
        shutil.rmtree(dest, ignore_errors=True)
        shutil.copytree(os.path.join(build, "python", "mot3d"), dest)


setup(
    name="mot3d",
    version=project_version(),
    description="Online 3D multi-object tracking of LiDAR detections (two-stage data association)",
    python_requires=">=3.8",
    install_requires=["numpy"],
    packages=[],
    ext_modules=[Extension("mot3d._mot3d", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)

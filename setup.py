"""`pip install .` (pyproject.toml): the Python package liftoff with its two C++ extensions
(_liftoff, _trade), the `liftoff` program and its data files, built with CMake.

    /usr/bin/python3 -m venv --system-site-packages VENV
    VENV/bin/pip install --no-build-isolation --no-index .

What goes into the package (site-packages/liftoff/):
  _liftoff*.so, _trade*.so   the extensions
  bin/liftoff                the command-line program; the `liftoff` command on PATH is a
                             console script (liftoff/_cli.py) that runs it with this Python
  data/land-50m.geojson      the land polygons (coastlines, keep_out: {land: true})
  data/plotly-basic.min.js   plotly.js for `liftoff report` (both made by `make setup`)

The CMake build goes to build-pip/ (Release, no tests; ccache when installed, with the same
base directory as `make build`, so objects already compiled there are cache hits), or to
$LIFTOFF_BUILD_DIR: an existing CMake build tree configured with this Python, reused (its
targets are brought up to date). setuptools' own files (and its egg-info) go to
build-pip/setuptools/, never to build/ (the CMake build folder of `make build`).
"""
import glob
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))
PIP_BUILD = os.path.join(ROOT, "build-pip")
# (file in third_party_data/, name in the package's data/): made by `make setup`.
DATA = [("land-50m.geojson", "land-50m.geojson"),
        (os.path.join("node_modules", "plotly.js-basic-dist-min", "plotly-basic.min.js"), "plotly-basic.min.js"),
        (os.path.join("node_modules", "plotly.js-basic-dist-min", "LICENSE"), "plotly.js.LICENSE"),
        (os.path.join("node_modules", "world-atlas", "LICENSE"), "world-atlas.LICENSE")]


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    built = False

    def _cmake_build(self):
        # build-pip/ sits at the same depth as build/: with CCACHE_BASEDIR the compile commands
        # (relative include paths) are then the same, and objects of `make build` are cache hits.
        build_dir = os.environ.get("LIFTOFF_BUILD_DIR") or PIP_BUILD
        env = dict(os.environ)
        if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
            cmd = ["cmake", "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                   "-DBUILD_TESTING=OFF", "-DPython3_EXECUTABLE=" + os.path.realpath(sys.executable)]
            if shutil.which("ccache"):
                cmd.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
            subprocess.check_call(cmd, stdout=subprocess.DEVNULL)
        if shutil.which("ccache"):  # as the Makefile: paths hashed relative to the source tree
            env.setdefault("CCACHE_BASEDIR", ROOT)
            env.setdefault("CCACHE_NOHASHDIR", "1")
            env.setdefault("CCACHE_SLOPPINESS", "time_macros,include_file_mtime,include_file_ctime")
        subprocess.check_call(["cmake", "--build", build_dir, "--target", "_liftoff", "_trade", "liftoff_cli",
                               "-j", os.environ.get("LIFTOFF_JOBS", str(os.cpu_count() or 2))], env=env)
        return build_dir

    def build_extension(self, ext):
        if not CMakeBuild.built:
            CMakeBuild.build_dir = self._cmake_build()
            CMakeBuild.built = True
        build_dir = CMakeBuild.build_dir
        short = ext.name.split(".")[-1]
        found = glob.glob(os.path.join(build_dir, "python", "liftoff", short + "*.so"))
        if not found:
            raise RuntimeError("the CMake build made no %s extension in %s" % (short, build_dir))
        target = self.get_ext_fullpath(ext.name)
        pkg = os.path.dirname(target)
        os.makedirs(pkg, exist_ok=True)
        shutil.copyfile(found[0], target)
        if short != "_liftoff":
            return
        # The program (run by the console script liftoff/_cli.py) and the data files.
        os.makedirs(os.path.join(pkg, "bin"), exist_ok=True)
        exe = os.path.join(pkg, "bin", "liftoff")
        shutil.copyfile(os.path.join(build_dir, "apps", "liftoff"), exe)
        os.chmod(exe, 0o755)
        os.makedirs(os.path.join(pkg, "data"), exist_ok=True)
        for src, name in DATA:
            path = os.path.join(ROOT, "third_party_data", src)
            if os.path.isfile(path):
                shutil.copyfile(path, os.path.join(pkg, "data", name))
            else:
                print("warning: %s not found (make setup); the package is installed without it" % path,
                      file=sys.stderr)


os.makedirs(os.path.join(PIP_BUILD, "setuptools"), exist_ok=True)  # egg_info needs its base to exist
setup(ext_modules=[CMakeExtension("liftoff._liftoff"), CMakeExtension("liftoff._trade")],
      cmdclass={"build_ext": CMakeBuild},
      options={"build": {"build_base": os.path.join(PIP_BUILD, "setuptools")},
               "egg_info": {"egg_base": os.path.join(PIP_BUILD, "setuptools")}})

#!/usr/bin/env bash
# Installs an already-built sgfpt (default build/release, which scripts/test.sh configures and
# builds) into a temporary prefix and builds and runs every examples/*/ against that install only,
# as a user outside this repository would (docs/install.md); then one example again by hand through
# pkg-config (sgfpt.pc). Fails on any error.
#   scripts/examples.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=${1:-build/release}
if [ ! -f "$build/CMakeCache.txt" ]; then
  echo "examples.sh: $build is not a configured build tree (build it first: scripts/test.sh)" >&2
  exit 1
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT  # the prefix and the examples' builds, nothing else
prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null

# The installed command runs and reports the package's version (PROJECT_VERSION).
version=$(sed -n 's/^set(PACKAGE_VERSION "\(.*\)")$/\1/p' "$prefix/lib/cmake/sgfpt/sgfptConfigVersion.cmake")
if [ -z "$version" ] || [ "$("$prefix/bin/sgfpt" --version)" != "sgfpt $version" ]; then
  echo "examples.sh: $prefix/bin/sgfpt --version is not 'sgfpt $version'" >&2
  exit 1
fi

# -O1: the examples only have to build and run, and the CI's budget is tight (2 cores).
for dir in examples/*/; do
  name=$(basename "$dir")
  [ -f "$dir/CMakeLists.txt" ] || continue  # examples/python: below, against the installed package
  echo "-- example $name" >&2
  cmake -S "$dir" -B "$tmp/build/$name" -DCMAKE_PREFIX_PATH="$prefix" \
        -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" \
        -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
  # The package must be the one just installed, and no include path may lead into the repository.
  grep -qx "sgfpt_DIR:PATH=$prefix/lib/cmake/sgfpt" "$tmp/build/$name/CMakeCache.txt" || {
    echo "examples.sh: $name did not find sgfpt in $prefix:" >&2
    grep '^sgfpt_DIR' "$tmp/build/$name/CMakeCache.txt" >&2
    exit 1
  }
  if grep -Eo -- "(-I|-isystem )$root[^ \"]*" "$tmp/build/$name/compile_commands.json"; then
    echo "examples.sh: $name includes headers from the repository, not the install" >&2
    exit 1
  fi
  cmake --build "$tmp/build/$name" -j2 >/dev/null
  if [ -x "$dir/run.sh" ]; then  # a command (own_command): its run.sh says how to call it
    mkdir -p "$tmp/run/$name"
    "$dir/run.sh" "$tmp/build/$name/$name" "$tmp/run/$name"
  else
    "$tmp/build/$name/$name"
  fi
done
# row_sink ships a copy of a paper descriptor, so that it stands alone: it must stay the same.
cmp -s examples/row_sink/affine_adaptive.json experiments/paper/affine_adaptive.json || {
  echo "examples.sh: examples/row_sink/affine_adaptive.json differs from experiments/paper/affine_adaptive.json" >&2
  exit 1
}

# pkg-config, for those who do not use CMake: row_sink by hand, on the descriptor it ships.
echo "-- example row_sink through pkg-config" >&2
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
[ "$(pkg-config --modversion sgfpt)" = "$version" ] || {
  echo "examples.sh: sgfpt.pc is not version $version" >&2
  exit 1
}
# shellcheck disable=SC2046  # the flags are to be split into words
g++ -std=c++20 -O1 examples/row_sink/main.cpp -o "$tmp/row_sink_pc" \
    $(pkg-config --cflags --libs sgfpt)
"$tmp/row_sink_pc" examples/row_sink/affine_adaptive.json

# The Python package, installed under the prefix (docs/python.md), imported from there only.
if [ -d "$build/python/sgfpt" ]; then  # built (pybind11 found): it must install and run
  echo "-- example python (the installed package)" >&2
  [ -f "$prefix/lib/python3/dist-packages/sgfpt/__init__.py" ] || { echo "examples.sh: cmake --install put no Python package in $prefix/lib/python3/dist-packages/sgfpt" >&2; exit 1; }
  export PYTHONPATH="$prefix/lib/python3/dist-packages" MPLBACKEND=Agg PYTHONDONTWRITEBYTECODE=1
  where=$(/usr/bin/python3 -c "import sgfpt; print(sgfpt.__file__)")
  case "$where" in
    "$prefix"/*) ;;
    *) echo "examples.sh: import sgfpt found $where, not the install in $prefix" >&2; exit 1 ;;
  esac
  status=$(/usr/bin/python3 -c "import sgfpt; print(sgfpt.run('experiments/paper/fully_soft_adaptive.json').summary['status'])")
  [ "$status" = "ok" ] || { echo "examples.sh: the installed package's paper run says '$status'" >&2; exit 1; }
  for script in examples/python/*.py; do
    /usr/bin/python3 "$script" "$tmp/run/python"
  done
  for f in fully_soft_adaptive.png laws.png; do
    [ -s "$tmp/run/python/$f" ] || { echo "examples.sh: examples/python wrote no $f" >&2; exit 1; }
  done
fi

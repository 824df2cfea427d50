#!/usr/bin/env bash
# install.consumer: installs the build tree into a fresh prefix, builds tests/install/consumer
# against it with find_package(weave REQUIRED) alone, and runs it (a shipped table, a built-in
# scene rendered headless under validation, the image checked) and the installed `weave`.
#   consumer_test.sh <weave build dir> <consumer source dir> [cmake]
set -euo pipefail
build=$1 consumer=$2 cmake=${3:-cmake}
source=$(cd "$consumer/../../.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/weave-install.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

"$cmake" --install "$build" --prefix "$prefix" >"$work/install.log" \
    || { cat "$work/install.log" >&2; echo "install.consumer: cmake --install failed" >&2; exit 1; }
for f in lib/cmake/weave/weaveConfig.cmake lib/cmake/weave/weaveConfigVersion.cmake \
         lib/cmake/weave/weaveTargets.cmake bin/weave share/weave/tables/il-4x4-4.json \
         include/weave/samplepatterns/table.hpp include/weave/render/renderer.hpp \
         include/weave/shaders/registry.hpp include/weave/shader_interop/shared/interop.h; do
    [[ -e $prefix/$f ]] || { echo "install.consumer: $f is not installed" >&2; exit 1; }
done
# Nothing of the build's own flags reaches a consumer (weave_compile_options: -Werror, warnings,
# sanitizers), and no path into the source or build tree.
if grep -rn -e 'weave_compile_options' -e '-Werror' -e "$build" -e "$source" \
    "$prefix/lib/cmake/weave"; then
    echo "install.consumer: the package leaks build-tree settings (above)" >&2; exit 1
fi

# Only the prefix: CMAKE_FIND_USE_PACKAGE_REGISTRY off so no registered build tree is found.
"$cmake" -S "$consumer" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >"$work/configure.log" \
    || { cat "$work/configure.log" >&2; echo "install.consumer: configure failed" >&2; exit 1; }
"$cmake" --build "$work/build" -j2 >"$work/build.log" \
    || { cat "$work/build.log" >&2; echo "install.consumer: build failed" >&2; exit 1; }

export WEAVE_TABLES_DIR=$prefix/share/weave/tables
"$work/build/weave_consumer"
"$prefix/bin/weave" pattern info il-4x4-4 >/dev/null \
    || { echo "install.consumer: the installed weave cannot read il-4x4-4" >&2; exit 1; }
echo "install.consumer: ok"

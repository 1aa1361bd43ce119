#!/usr/bin/env bash
# The query path loads no LibTorch: c2g, c2g-server and the Python module resolve (ldd: every shared library they
# load, transitively) to no libtorch, libc10, oneDNN (libdnnl), MKL, OpenBLAS or OpenCV imgcodecs (GDAL behind it);
# c2g-train, the trainer, does load LibTorch (so the check would see it). Prints each binary's library count and size.
# None of the three loads OpenCV, BLAS, LAPACK or TBB at start: drawing is libc2g_render, which the tool and the module
# open only when they write a PNG (render_loader.hpp), and which must exist in build/lib and export its table. (OpenCV's
# core needs some libblas.so.3, and where Debian's alternatives point that at OpenBLAS, as installing libtorch-dev does,
# linking OpenCV would bring OpenBLAS.)
#   runtime_libraries_test.sh BUILD_DIR
set -euo pipefail
build=${1:?build directory}
forbidden='libtorch|libc10|libdnnl|libmkl|libopencv_imgcodecs|libgdal'
not_at_start='libopencv|libblas|liblapack|libopenblas|libtbb'
status=0
libs_of() { ldd "$1" | awk '/=> \//{print $3}' | sort -u; }
for bin in "$build/bin/c2g" "$build/bin/c2g-server" "$build"/python/c2g/_c2g*.so; do
  [[ -e $bin ]] || continue
  libs=$(libs_of "$bin")
  mb=$(echo "$libs" | xargs -r stat -L -c %s | awk '{s += $1} END {printf "%.0f", s / 1e6}')
  printf '%s: %d shared libraries, %s MB on disk\n' "$(basename "$bin")" "$(echo "$libs" | grep -c .)" "$mb"
  if bad=$(echo "$libs" | grep -E "$not_at_start"); then
    echo "FAIL: $(basename "$bin") loads $(echo "$bad" | xargs -n1 basename | tr '\n' ' ')at start-up"
    status=1
  fi
  if bad=$(echo "$libs" | grep -E "$forbidden"); then
    echo "FAIL: $(basename "$bin") loads $(echo "$bad" | xargs -n1 basename | tr '\n' ' ')"
    status=1
  fi
done
render=$build/lib/libc2g_render.so.0
exported=$(nm -D --defined-only "$render" 2>/dev/null || true)
if [[ $exported != *" c2g_render_functions"* ]]; then
  echo "FAIL: $render is missing or does not export c2g_render_functions: neither c2g nor the Python module can draw"
  status=1
fi
# (Whole outputs in variables: grep -q in a pipeline under pipefail can fail by SIGPIPE.)
train_libs=$([[ -e $build/bin/c2g-train ]] && libs_of "$build/bin/c2g-train" || true)
if [[ -e $build/bin/c2g-train && $train_libs != *libtorch* ]]; then
  echo "FAIL: c2g-train does not load LibTorch: the check above cannot be trusted"
  status=1
fi
exit $status

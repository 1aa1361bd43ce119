#!/usr/bin/env bash
# Installs what c2g needs on Debian 12 (as root): build dependencies by default, runtime libraries with --runtime.
# Used by the README's two commands, by CI and by docker/Dockerfile, so the images exercise the same steps.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive

BUILD_PACKAGES=(
  cmake g++ ninja-build pkg-config git default-jre-headless
  libfastrtps-dev libfastcdr-dev fastddsgen libtorch-dev libfcl-dev liboctomap-dev libopencv-dev libompl-dev
  libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev libyaml-cpp-dev libcli11-dev
  libspdlog-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libopenblas0-pthread
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib liburdfdom-dev libassimp-dev
  iproute2 nftables libpng-dev libjpeg62-turbo-dev
)
# The query path's libraries: no LibTorch (training only) and no OpenCV imgcodecs (images go through libpng and
# libjpeg-turbo); OpenCV's core gets Debian's reference BLAS (libblas3), not OpenBLAS.
RUNTIME_PACKAGES=(
  libfastrtps2.9 libfastcdr1 libfcl0.7 libccd2 liboctomap1.9 libopencv-core406 libopencv-imgproc406 libblas3
  liblapack3 libpng16-16 libjpeg62-turbo libompl16 libyaml-cpp0.7 libspdlog1.10 libfmt9 libboost-serialization1.74.0
  libboost-filesystem1.74.0 libboost-system1.74.0 liburdfdom-model3.0 libassimp5 tini
)

# The packages of "$@" that are not installed, one per line.
not_installed() {
  local p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"
  done
}

# libopencv_core links libGLX.so.0 (libglvnd's GLX dispatcher, package libglx0) for OpenGL interop, which c2g never
# calls. libglx0 depends on Mesa's GLX vendor, which pulls the DRI drivers, LLVM and Z3: about 170 MB that nothing
# loads (the dispatcher loads a vendor only when a GLX context is made). The runtime image first installs an empty
# package that provides libglx-mesa0, so that apt installs the dispatcher alone and its package database stays
# consistent; scripts/test_container.sh checks that every library of the binaries resolves and that no Mesa or LLVM
# is there.
install_glx_vendor_stand_in() {
  local d
  d=$(mktemp -d)
  mkdir -p "$d/pkg/DEBIAN"
  cat >"$d/pkg/DEBIAN/control" <<'CONTROL'
Package: c2g-no-glx-vendor
Version: 1.0
Architecture: all
Maintainer: c2g <c2g@localhost>
Provides: libglx-mesa0
Description: stands in for Mesa's GLX vendor in the c2g runtime image
 OpenCV's core needs libglvnd's GLX dispatcher only; c2g makes no GLX context.
CONTROL
  dpkg-deb --build "$d/pkg" "$d/c2g-no-glx-vendor.deb" >/dev/null
  dpkg -i "$d/c2g-no-glx-vendor.deb" >/dev/null
  rm -rf "$d"
}

if [[ "${1:-}" == "--runtime" ]]; then
  wanted=("${RUNTIME_PACKAGES[@]}")
  [[ -z "$(not_installed c2g-no-glx-vendor)" ]] || install_glx_vendor_stand_in
else
  wanted=("${BUILD_PACKAGES[@]}")
fi

mapfile -t missing < <(not_installed "${wanted[@]}")
if ((${#missing[@]})); then
  echo "c2g: installing ${#missing[@]} Debian packages: ${missing[*]}"
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "c2g: all ${#wanted[@]} Debian packages already installed"
fi

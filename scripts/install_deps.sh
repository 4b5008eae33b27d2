#!/usr/bin/env bash
# Purpose: install the Debian packages pakfsi needs to build, run, test and plot.
# Idempotent: does nothing (and needs no network) when everything is already there.
# Called by `make deps`, which `make`, `make run`, `make test` and `make bench` depend on.
# Python: the scripts run under Debian's /usr/bin/python3, for which python3-numpy,
# python3-h5py and python3-matplotlib are installed here (not the pyenv python3 on PATH).
# ParaView (paraview, python3-paraview: pvbatch) is here for the test that opens results.xdmf
# with ParaView's own reader; on Debian 12 it is about 140 MB to download and 0.8 GB installed
# (with --no-install-recommends), two to three minutes to install.
set -eu
PKGS="gfortran g++ make pkg-config openmpi-bin libopenmpi-dev libmumps-dev libmetis-dev
libsuitesparse-dev libhdf5-dev libcgal-dev libgmp-dev libmpfr-dev libopenblas0-pthread
libopenblas-pthread-dev python3 python3-numpy python3-h5py python3-matplotlib python3-pil time
paraview python3-paraview"
missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "install_deps: installing:$missing" >&2
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q >&2
  $SUDO apt-get install -y -q --no-install-recommends $missing >&2
fi
# Select OpenBLAS as the system BLAS/LAPACK (MUMPS runs its dense kernels several times faster).
for alt in libblas.so.3-x86_64-linux-gnu liblapack.so.3-x86_64-linux-gnu; do
  cur=$(update-alternatives --query "$alt" 2>/dev/null | sed -n 's/^Value: //p')
  want=$(update-alternatives --list "$alt" 2>/dev/null | grep openblas-pthread | head -1 || true)
  if [ -n "$want" ] && [ "$cur" != "$want" ]; then
    SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    $SUDO update-alternatives --set "$alt" "$want" >&2
  fi
done
exit 0

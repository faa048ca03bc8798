#!/bin/sh
# What `make test` needs beyond what builds the library (cargo and a C
# compiler): gfortran, pkg-config and cmake (the install checks); python3 with venv (the Python package's
# tests; pip fetches maturin, NumPy and pytest into a throwaway venv);
# cbindgen (pinned) to check the header.
# Checked first, in seconds. As root with apt-get or dnf, missing packages
# are installed (saying so); otherwise the exact command is printed.
# Not root (or no apt-get/dnf): what is missing and can be done without is
# named, and the steps that need it skip, each adding a line to the skip list
# that `make test` prints at its end.
# Usage: scripts/prereqs.sh CBINDGEN_VERSION
set -u
cbindgen_version=$1

if ! command -v cargo >/dev/null 2>&1; then
  echo "make test needs cargo (Rust 1.85 or later): https://rustup.rs"
  exit 1
fi
missing_apt=""
missing_dnf=""
command -v cc >/dev/null 2>&1 || { missing_apt="$missing_apt gcc"; missing_dnf="$missing_dnf gcc"; }
command -v gfortran >/dev/null 2>&1 || { missing_apt="$missing_apt gfortran"; missing_dnf="$missing_dnf gcc-gfortran"; }
command -v pkg-config >/dev/null 2>&1 || { missing_apt="$missing_apt pkg-config"; missing_dnf="$missing_dnf pkgconf-pkg-config"; }
command -v cmake >/dev/null 2>&1 || { missing_apt="$missing_apt cmake"; missing_dnf="$missing_dnf cmake"; }
# The Python package's tests: python3 with venv and ensurepip (pip itself comes into the venv).
python3 -c 'import venv, ensurepip' >/dev/null 2>&1 || { missing_apt="$missing_apt python3-venv"; missing_dnf="$missing_dnf python3"; }

root=no
[ "$(id -u)" = 0 ] && root=yes
if [ -n "$missing_apt" ]; then
  if [ $root = yes ] && command -v apt-get >/dev/null 2>&1; then
    echo "make test: installing$missing_apt (apt-get)"
    apt-get update -qq >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $missing_apt >/dev/null || exit 1
  elif [ $root = yes ] && command -v dnf >/dev/null 2>&1; then
    echo "make test: installing$missing_dnf (dnf)"
    dnf install -y -q $missing_dnf >/dev/null || exit 1
  else
    # cmake alone can be done without: its check is skipped, and listed.
    rest=$(echo "$missing_apt" | sed 's/ cmake//')
    if [ -n "$rest" ]; then
      echo "make test needs$missing_apt. Install with:"
      echo "    sudo apt-get install$missing_apt      (Debian, Ubuntu)"
      echo "    sudo dnf install$missing_dnf      (Fedora, RHEL)"
      exit 1
    fi
    echo "make test: cmake not found: the find_package(trampedach) checks will be skipped"
    echo "    (sudo apt-get install cmake, or sudo dnf install cmake)"
  fi
fi

# The header check regenerates include/trampedach.h with this cbindgen.
have=$(cbindgen --version 2>/dev/null | awk '{print $2}')
if [ "$have" != "$cbindgen_version" ]; then
  if [ $root = yes ]; then
    echo "make test: installing cbindgen $cbindgen_version (cargo install), for the header check"
    cargo install --quiet --locked cbindgen --version "$cbindgen_version" || exit 1
  else
    echo "make test: cbindgen $cbindgen_version not found: the header check will be skipped"
    echo "    (cargo install --locked cbindgen --version $cbindgen_version)"
  fi
fi
exit 0

#!/bin/sh
# The installed trampedachConfigVersion.cmake says what the SONAME says:
# every 0.x up to the installed version is served by libtrampedach.so.0, a
# newer minor or another major is not. Configures tests/cmake once per
# request (find_package only, nothing built).
# Usage: tests/cmake/versions.sh INSTALL_TEST_DIR VERSION (x.y.z)
set -u
dir=$1
version=$2
major=${version%%.*}
rest=${version#*.}
minor=${rest%%.*}
next_minor="$major.$((minor + 1))"
next_major="$((major + 1))"
pass=0
fail=0
try() { # try REQUEST yes|no
  out=$dir/cmake-version-$1
  rm -rf "$out"
  if cmake -S tests/cmake -B "$out" -DCMAKE_PREFIX_PATH="$dir/prefix" -DREQUEST="$1" > "$out.log" 2>&1; then got=yes; else got=no; fi
  if [ "$got" = "$2" ]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    echo "find_package(trampedach $1) against $version: found = $got, expected $2"
    tail -5 "$out.log"
  fi
}
try "$major" yes
[ "$major" = 0 ] && try 0.1 yes
try "$major.$minor" yes
try "$version" yes
try "$major.0...$next_major" yes
try "$next_minor" no
try "$next_major" no
try "$next_major.0" no
echo "CMake version rule (SONAME .so.$major serves $major.0 to $version): $pass passed, $fail failed"
[ $fail = 0 ]

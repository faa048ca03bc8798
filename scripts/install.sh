#!/bin/sh
# make install / make uninstall: copies what `make` built (it builds nothing,
# so it works under sudo, whose PATH has no cargo) and records every file,
# link and directory it creates in share/trampedach/install-manifest.txt;
# uninstall removes exactly those, leaving the prefix as it was.
#
# Usage: scripts/install.sh install|uninstall
# Environment: PREFIX, DESTDIR (staging), LIBDIR (default $PREFIX/lib),
#              VERSION (x.y.z), STATIC_LIBS (the native libraries of a static link).
set -eu
mode=$1
: "${PREFIX:?}" "${VERSION:?}"
DESTDIR=${DESTDIR:-}
LIBDIR=${LIBDIR:-$PREFIX/lib}
STATIC_LIBS=${STATIC_LIBS:-}
major=${VERSION%%.*}
minor_version=${VERSION%.*}
root=$DESTDIR$PREFIX
manifest=$DESTDIR$PREFIX/share/trampedach/install-manifest.txt
built=target/release
entries=""

if [ "$mode" = uninstall ]; then
  if [ ! -f "$manifest" ]; then
    echo "make uninstall: no $manifest (nothing installed in $PREFIX by make install)"
    exit 1
  fi
  # Files and links (newest first), then the directories make install made,
  # deepest first: each only if now empty.
  list=$(tac "$manifest")
  rm -f "$manifest"
  echo "$list" | while read -r kind path; do
    case $kind in
      file | link) rm -f "$DESTDIR$path" ;;
      dir) rmdir "$DESTDIR$path" 2>/dev/null || true ;;
    esac
  done
  echo "make uninstall: removed trampedach from $PREFIX"
  exit 0
fi

[ "$mode" = install ] || { echo "usage: $0 install|uninstall"; exit 2; }
if [ ! -f "$built/libtrampedach.so" ] || [ ! -f "$built/libtrampedach.a" ]; then
  echo "make install: nothing built yet. Run 'make' first (as yourself), then 'make install'."
  exit 1
fi

mkdirs() { # make a directory and its parents, recording the ones made here
  # ($1, not a variable: sh has no local variables, and this recurses)
  [ -d "$DESTDIR$1" ] && return 0
  mkdirs "$(dirname "$1")"
  mkdir "$DESTDIR$1"
  entries="$entries
dir $1"
}
put() { # put FILE DIR [MODE [NAME]]
  mkdirs "$2"
  name=${4:-$(basename "$1")}
  install -m "${3:-0644}" "$1" "$DESTDIR$2/$name"
  entries="$entries
file $2/$name"
}
link() { # link TARGET DIR NAME
  ln -sf "$1" "$DESTDIR$2/$3"
  entries="$entries
link $2/$3"
}

# The shared libraries under their full version, with the .so.MAJOR (the
# SONAME) and .so links; the static ones; the ILP64 twin if it was built.
for lib in trampedach trampedach_ilp64; do
  [ -f "$built/lib$lib.so" ] || continue
  put "$built/lib$lib.so" "$LIBDIR" 0755 "lib$lib.so.$VERSION"
  link "lib$lib.so.$VERSION" "$LIBDIR" "lib$lib.so.$major"
  link "lib$lib.so.$major" "$LIBDIR" "lib$lib.so"
  put "$built/lib$lib.a" "$LIBDIR"
  mkdirs "$LIBDIR/pkgconfig"
  define=""
  [ $lib = trampedach_ilp64 ] && define=" -DTRAMPEDACH_ILP64"
  cat > "$DESTDIR$LIBDIR/pkgconfig/$lib.pc" <<PC
prefix=$PREFIX
libdir=$LIBDIR
includedir=\${prefix}/include

Name: $lib
Description: Mixing-length alpha, T(tau) relations and the outer boundary condition from 3D convection simulations (Trampedach et al. 2014)
Version: $VERSION
Cflags: -I\${includedir}$define
Libs: -L\${libdir} -l$lib
Libs.private: $STATIC_LIBS
PC
  entries="$entries
file $LIBDIR/pkgconfig/$lib.pc"
done

put include/trampedach.h "$PREFIX/include"

# CMake: find_package(trampedach) gives trampedach::trampedach and
# trampedach::trampedach_static (and the ILP64 twins, when installed).
cmakedir=$LIBDIR/cmake/trampedach
mkdirs "$cmakedir"
cat > "$DESTDIR$cmakedir/trampedachConfig.cmake" <<CMAKE
# trampedach $VERSION: find_package(trampedach) defines the imported targets
# trampedach::trampedach (shared) and trampedach::trampedach_static (static,
# with the system libraries the Rust runtime needs), and their ILP64 twins
# trampedach::trampedach_ilp64 and trampedach::trampedach_ilp64_static, for
# Fortran codes compiled with -fdefault-integer-8, when installed.
get_filename_component(_trampedach_libdir "\${CMAKE_CURRENT_LIST_DIR}/../.." ABSOLUTE)
get_filename_component(_trampedach_prefix "$PREFIX" ABSOLUTE)
foreach(_lib trampedach trampedach_ilp64)
  if(EXISTS "\${_trampedach_libdir}/lib\${_lib}.so.$VERSION" AND NOT TARGET trampedach::\${_lib})
    add_library(trampedach::\${_lib} SHARED IMPORTED)
    set_target_properties(trampedach::\${_lib} PROPERTIES
      IMPORTED_LOCATION "\${_trampedach_libdir}/lib\${_lib}.so.$VERSION"
      IMPORTED_SONAME "lib\${_lib}.so.$major"
      INTERFACE_INCLUDE_DIRECTORIES "\${_trampedach_prefix}/include")
  endif()
  if(EXISTS "\${_trampedach_libdir}/lib\${_lib}.a" AND NOT TARGET trampedach::\${_lib}_static)
    add_library(trampedach::\${_lib}_static STATIC IMPORTED)
    set_target_properties(trampedach::\${_lib}_static PROPERTIES
      IMPORTED_LOCATION "\${_trampedach_libdir}/lib\${_lib}.a"
      IMPORTED_LINK_INTERFACE_LANGUAGES C
      INTERFACE_LINK_LIBRARIES "$STATIC_LIBS"
      INTERFACE_INCLUDE_DIRECTORIES "\${_trampedach_prefix}/include")
  endif()
endforeach()
foreach(_target trampedach_ilp64 trampedach_ilp64_static)
  if(TARGET trampedach::\${_target})
    set_property(TARGET trampedach::\${_target} PROPERTY INTERFACE_COMPILE_DEFINITIONS TRAMPEDACH_ILP64)
  endif()
endforeach()
set(trampedach_VERSION $VERSION)
CMAKE
cat > "$DESTDIR$cmakedir/trampedachConfigVersion.cmake" <<CMAKE
# What the SONAME says: libtrampedach.so.$major serves every $major.x up to
# $VERSION, so a request for the same major that is not newer is met
# ($major, $major.0 and $minor_version all take $VERSION); another major, or a
# newer version, is not.
# A range (min...max) is met when $VERSION lies in it and min has this major.
set(PACKAGE_VERSION "$VERSION")
set(PACKAGE_VERSION_COMPATIBLE FALSE)
if(NOT PACKAGE_FIND_VERSION_MAJOR EQUAL $major)
elseif(PACKAGE_FIND_VERSION VERSION_GREATER PACKAGE_VERSION)
elseif(PACKAGE_FIND_VERSION_RANGE AND PACKAGE_FIND_VERSION_RANGE_MAX STREQUAL "INCLUDE" AND PACKAGE_VERSION VERSION_GREATER PACKAGE_FIND_VERSION_MAX)
elseif(PACKAGE_FIND_VERSION_RANGE AND PACKAGE_FIND_VERSION_RANGE_MAX STREQUAL "EXCLUDE" AND NOT PACKAGE_VERSION VERSION_LESS PACKAGE_FIND_VERSION_MAX)
else()
  set(PACKAGE_VERSION_COMPATIBLE TRUE)
  if(PACKAGE_FIND_VERSION STREQUAL PACKAGE_VERSION)
    set(PACKAGE_VERSION_EXACT TRUE)
  endif()
endif()
CMAKE
entries="$entries
file $cmakedir/trampedachConfig.cmake
file $cmakedir/trampedachConfigVersion.cmake"

put fortran/trampedach.F90 "$PREFIX/share/trampedach/fortran"
put data/trampedach2014_table1.dat "$PREFIX/share/trampedach/data"
[ -f data/TtauFeH0.dat ] && put data/TtauFeH0.dat "$PREFIX/share/trampedach/data"
for doc in README.md LICENSE-MIT LICENSE-APACHE CITATION.cff CHANGELOG.md docs/*.md; do
  [ -f "$doc" ] && put "$doc" "$PREFIX/share/doc/trampedach"
done
[ -x "$built/ttau" ] && put "$built/ttau" "$PREFIX/bin" 0755

mkdirs "$PREFIX/share/trampedach"
printf '%s\n' "$entries" | sed '/^$/d' > "$manifest"
echo "make install: installed trampedach $VERSION in $PREFIX (list: $PREFIX/share/trampedach/install-manifest.txt)"
echo "  link with: cc ... \$(pkg-config --cflags --libs trampedach)   (PKG_CONFIG_PATH=$LIBDIR/pkgconfig)"
echo "  at run time the loader must find $LIBDIR: -Wl,-rpath,$LIBDIR, LD_LIBRARY_PATH, or ldconfig"

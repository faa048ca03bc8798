#!/bin/sh
# The documentation names the version and SONAME that Cargo.toml builds:
# every libtrampedach*.so.N[.N.N], every "trampedach X.Y.Z" and every
# TRAMPEDACH_VERSION_STRING in README.md and docs/*.md is checked against
# VERSION (x.y.z). Usage: scripts/check_docs.sh VERSION
set -u
version=$1
major=${version%%.*}
bad=0
n=0
for f in README.md docs/*.md examples/*/README.md python/README.md; do
  [ -f "$f" ] || continue
  # Library file names with a version: .so.MAJOR or .so.X.Y.Z.
  for name in $(grep -oE 'libtrampedach(_ilp64)?\.so\.[0-9]+(\.[0-9]+\.[0-9]+)?' "$f"); do
    n=$((n + 1))
    v=${name#*.so.}
    case $v in
      "$major" | "$version") ;;
      *) echo "$f: names $name, but this is version $version (SONAME .so.$major)"; bad=$((bad + 1)) ;;
    esac
  done
  for v in $(grep -oE '(trampedach|TRAMPEDACH_VERSION_STRING|version) "?[0-9]+\.[0-9]+\.[0-9]+' "$f" | grep -oE '[0-9]+\.[0-9]+\.[0-9]+$'); do
    n=$((n + 1))
    # Older versions named as such ("before": 0.1.0 in a comparison) are
    # fine only below the current one.
    if [ "$v" != "$version" ] && [ "$(printf '%s\n%s\n' "$v" "$version" | sort -V | tail -1)" != "$version" ]; then
      echo "$f: names version $v, newer than this one ($version)"; bad=$((bad + 1))
    fi
  done
done
echo "version and SONAME in the docs ($n mentions, checked against $version): $((n - bad)) passed, $bad failed"
[ $bad = 0 ]

#!/bin/sh
# make-lninclude.sh SRC DST: a wmake-style lnInclude farm of SRC in DST (flat symlinks to every
# header and template source below SRC, pruning lnInclude, Make, config and noLink, as
# wmake/wmakeLnInclude does). Writes only into DST, never into the OpenFOAM tree.
set -eu
src=$1; dst=$2
[ -d "$src" ] || { echo "make-lninclude: no directory $src" >&2; exit 1; }
rm -rf "$dst.tmp"; mkdir -p "$dst.tmp"
find "$src" \( -name lnInclude -o -name Make -o -name config -o -name noLink \) -prune -o \
  \( -name '*.[CHch]' -o -name '*.cc' -o -name '*.hh' -o -name '*.[ch]xx' -o -name '*.[ch]pp' \
     -o -name '*.type' \) -type f -exec ln -sf -t "$dst.tmp" {} +
rm -rf "$dst"; mv "$dst.tmp" "$dst"

#!/bin/sh
# A STAND-IN for a user's own renderer, so that the project's suite exercises the
# "command" path of phongdiff regress (docs/regress.md) end to end. It is not an
# independent renderer: it calls `phongdiff render` with the double-precision oracle
# and writes an 8-bit PNG, which the suite compares with a GL golden, as a user's
# renderer would be. Replace the last line by your renderer's command.
#
# usage: outside_renderer.sh SCENE WIDTH HEIGHT OUT.png
# PHONGDIFF: the phongdiff executable; phongdiff regress sets it to itself (default,
# when run by hand: phongdiff on PATH).
set -eu
if [ "$#" -ne 4 ]; then
  echo "usage: outside_renderer.sh SCENE WIDTH HEIGHT OUT.png" >&2
  exit 2
fi
exec "${PHONGDIFF:-phongdiff}" render "$1" --renderer oracle --size "$2x$3" -o "$4"

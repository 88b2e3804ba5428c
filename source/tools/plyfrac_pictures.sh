#!/bin/sh
# plyfrac-pictures RUN_FOLDER [options]: PNG pictures of a plyfrac run's
# fields (deformed shape, each ply, interface damage, crack faces), drawn
# by ParaView's pvpython from plyfrac_pictures.py; `plyfrac-pictures
# --help` lists the options. Needs pvpython (Debian: python3-paraview) and,
# without a display, xvfb-run (Debian: xvfb).
here=$(dirname "$0")
script=
for candidate in "$here/plyfrac_pictures.py" \
                 "$here/../share/plyfrac/plyfrac_pictures.py"; do
  if [ -f "$candidate" ]; then script=$candidate; break; fi
done
if [ -z "$script" ]; then
  echo "plyfrac-pictures: error: plyfrac_pictures.py is not next to $0" >&2
  exit 1
fi
if ! command -v pvpython > /dev/null 2>&1; then
  echo "plyfrac-pictures: error: pvpython is missing" \
       "(Debian: apt-get install python3-paraview xvfb)" >&2
  exit 1
fi
if [ -n "$DISPLAY" ]; then
  exec pvpython "$script" "$@"
fi
if ! command -v xvfb-run > /dev/null 2>&1; then
  echo "plyfrac-pictures: error: no display, and xvfb-run is missing" \
       "(Debian: apt-get install xvfb)" >&2
  exit 1
fi
# A virtual display. Its server sometimes is not ready when pvpython
# connects ("bad X server connection", a signal): try again then; an error
# of the script itself (exit code 1 or 2) is final.
attempt=1
while :; do
  xvfb-run -a -s "-screen 0 1280x1024x24" pvpython "$script" "$@"
  code=$?
  if [ "$code" -lt 128 ] || [ "$attempt" -ge 4 ]; then
    exit "$code"
  fi
  echo "plyfrac-pictures: the virtual display failed (exit $code);" \
       "trying again" >&2
  attempt=$((attempt + 1))
done

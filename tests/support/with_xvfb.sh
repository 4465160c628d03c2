#!/bin/bash
# with_xvfb.sh CMD [ARGS...]: run CMD with DISPLAY set to a fresh Xvfb server (1280x720x24, or
# $XVFB_SCREEN), then stop the server; exits with CMD's status.
# Unlike `xvfb-run -a`, the server picks its own free display number (-displayfd) and retries
# taken ones itself, so two of these started at the same moment never share a display.
set -u
screen="${XVFB_SCREEN:-1280x720x24}"
fdfile=$(mktemp)
trap 'rm -f "$fdfile"' EXIT
Xvfb -displayfd 3 -screen 0 "$screen" -nolisten tcp 3>"$fdfile" 2>/dev/null &
server=$!
for _ in $(seq 200); do
  [ -s "$fdfile" ] && break
  kill -0 "$server" 2>/dev/null || { echo "with_xvfb.sh: Xvfb did not start" >&2; exit 2; }
  sleep 0.05
done
[ -s "$fdfile" ] || { echo "with_xvfb.sh: Xvfb gave no display number in 10 s" >&2; kill "$server"; exit 2; }
export DISPLAY=":$(head -n1 "$fdfile" | tr -d '[:space:]')"
"$@"
status=$?
kill "$server" 2>/dev/null
wait "$server" 2>/dev/null
exit $status

#!/usr/bin/env bash
# Renders DIR/report.html (written by `sgfpt report DIR`) to OUT.png with Debian's chromium,
# headless: the top WIDTHxHEIGHT pixels of the page (default 1280x2000). Chromium is needed only
# here (not by the build, the tests or CI): when it is missing it is installed with apt-get if
# this runs as root, else the script says how and exits 2. OUT is written beside its final name
# and renamed; an existing OUT that is not a PNG is refused (exit 2).
#
#   scripts/report-screenshot.sh DIR OUT.png [WIDTHxHEIGHT]
set -euo pipefail
if [[ $# -lt 2 || $# -gt 3 ]]; then
  echo "usage: $0 DIR OUT.png [WIDTHxHEIGHT]" >&2
  exit 2
fi
dir=$1 out=$2 size=${3:-1280x2000}
html="$dir/report.html"
if [[ ! -f "$html" ]]; then
  echo "error: $html: no such file (write it with: sgfpt report $dir)" >&2
  exit 2
fi
if [[ ! "$size" =~ ^([0-9]{2,5})x([0-9]{2,5})$ ]]; then
  echo "error: size '$size': expected WIDTHxHEIGHT in pixels, e.g. 1280x2000" >&2
  exit 2
fi
width=${BASH_REMATCH[1]} height=${BASH_REMATCH[2]}
if [[ -e "$out" || -L "$out" ]] && ! { [[ -f "$out" && ! -L "$out" ]] && head -c 8 "$out" | od -An -tx1 | tr -d ' \n' | grep -qx 89504e470d0a1a0a; }; then
  echo "error: $out exists and is not a PNG image; not replaced" >&2
  exit 2
fi
out_dir=$(dirname "$out")
if [[ ! -d "$out_dir" ]]; then
  echo "error: $out_dir: no such directory" >&2
  exit 2
fi

chromium=$(command -v chromium || true)
if [[ -z "$chromium" ]]; then
  if [[ $(id -u) -eq 0 ]]; then
    echo "report-screenshot.sh: chromium is missing; installing Debian's chromium with apt-get" >&2
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends chromium >&2 ||
      { apt-get update >&2 && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends chromium >&2; } ||
      true
    chromium=$(command -v chromium || true)
  fi
  if [[ -z "$chromium" ]]; then
    echo "error: chromium not found; install it with: sudo apt-get install chromium" >&2
    exit 2
  fi
fi

flags=(--headless --disable-gpu --hide-scrollbars --no-first-run --disable-dev-shm-usage
       --force-device-scale-factor=1 "--window-size=$width,$height")
[[ $(id -u) -eq 0 ]] && flags+=(--no-sandbox)  # chromium refuses to run as root with its sandbox
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT  # the profile and the screenshot before its rename, nothing else
abs_html=$(realpath "$html")
"$chromium" "${flags[@]}" "--user-data-dir=$tmp/profile" "--screenshot=$tmp/shot.png" \
  "file://$abs_html" >"$tmp/chromium.log" 2>&1 || {
  cat "$tmp/chromium.log" >&2
  echo "error: chromium failed to render $html" >&2
  exit 1
}
if [[ ! -s "$tmp/shot.png" ]]; then
  cat "$tmp/chromium.log" >&2
  echo "error: chromium wrote no screenshot of $html" >&2
  exit 1
fi
part="$out_dir/.$(basename "$out").tmp-$$"
cp "$tmp/shot.png" "$part"
mv -f "$part" "$out"
echo "$out"

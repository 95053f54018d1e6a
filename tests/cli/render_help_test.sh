#!/usr/bin/env bash
# `mot3d render --help` lists the render options without loading the renderer: traced with
# strace, neither the plugin nor any VTK, OSMesa or FFmpeg library is opened.
set -euo pipefail
# LeakSanitizer cannot run under ptrace: in a sanitized build the traced run checks no leaks.
mot3d=$1
command -v strace > /dev/null || { echo "strace is not installed (scripts/install-deps.sh installs it)"; exit 1; }
out=$(mktemp); trace=$(mktemp)
trap 'rm -f "$out" "$trace"' EXIT
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" strace -f -qq -e trace=openat -o "$trace" "$mot3d" render --help > "$out"
for opt in --points --tracks --color-by --output; do
  grep -q -- "$opt" "$out" || { echo "FAIL: render --help does not list $opt"; exit 1; }
done
loaded=$(grep -E 'libmot3d_visual|libvtk|OSMesa|libavcodec' "$trace" | grep -v ENOENT || true)
[ -z "$loaded" ] || { echo "FAIL: render --help loaded:"; echo "$loaded" | head -5; exit 1; }
echo "render --help: every option listed, no renderer library opened"

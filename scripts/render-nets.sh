#!/usr/bin/env bash
# Renders every team net (cortex/nets/team/*.pnml) to docs/figures/nets/<Net>.svg
# with `pnet render --format svg` (Graphviz), for docs/nets.md.
# Usage: scripts/render-nets.sh [BUILD_DIR] [--check]
#   --check: render into a temporary folder and fail if a committed figure is
#            missing or a net has no figure (the figures are not compared byte
#            for byte: Graphviz versions lay out differently).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build"
check=0
for arg in "$@"; do
  case "$arg" in
    --check) check=1 ;;
    *) build="$arg" ;;
  esac
done
pnet="$build/bin/pnet"
[ -x "$pnet" ] || { echo "render-nets: $pnet not found (build first)" >&2; exit 1; }
command -v dot >/dev/null || { echo "render-nets: Graphviz dot not found (apt-get install graphviz)" >&2; exit 1; }
out="$root/docs/figures/nets"
[ "$check" = 1 ] && out="$(mktemp -d)"
mkdir -p "$out"
n=0
for net in "$root"/cortex/nets/team/*.pnml; do
  name="$(basename "$net" .pnml)"
  "$pnet" render "$net" --format svg -o "$out/$name.svg"
  grep -q '<svg' "$out/$name.svg" || { echo "render-nets: $name.svg is not an SVG" >&2; exit 1; }
  if [ "$check" = 1 ] && [ ! -f "$root/docs/figures/nets/$name.svg" ]; then
    echo "render-nets: docs/figures/nets/$name.svg is missing (run scripts/render-nets.sh)" >&2
    exit 1
  fi
  n=$((n + 1))
done
if [ "$check" = 1 ]; then
  for fig in "$root"/docs/figures/nets/*.svg; do
    name="$(basename "$fig" .svg)"
    [ -f "$root/cortex/nets/team/$name.pnml" ] || { echo "render-nets: $fig has no net" >&2; exit 1; }
  done
  rm -rf "$out"
fi
echo "render-nets: $n nets $([ "$check" = 1 ] && echo checked || echo "rendered into docs/figures/nets")"

#!/usr/bin/env bash
# The main job on the built-in demo study: installs what it needs, builds, generates the demo
# phantom CT and prepares it (once), then opens the workstation on it. Without a display it
# does the real work headless: it renders snapshots and a composed handheld frame sequence
# and says where they are. Output: out/demo/ (override with WVC_DEMO_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
bin=${WVC_BUILD_DIR:-build}/bin
demo=${WVC_DEMO_DIR:-out/demo}
size=${WVC_DEMO_SIZE:-medium}
mkdir -p "$demo"
if [ ! -f "$demo/ct.nii.gz" ]; then
  "$bin/wvc-phantom" -o "$demo/ct.nii.gz" --size "$size" --seed 1
fi
"$bin/wvc-prepare" "$demo/ct.nii.gz" -o "$demo/study"
if [ -n "${DISPLAY:-}" ] && [ -x "$bin/wvc-workstation" ]; then
  exec "$bin/wvc-workstation" "$demo/study"
fi
echo "no display: rendering headless"
snap="$demo/snapshots"
run_render() {
  if [ -n "${DISPLAY:-}" ]; then "$bin/wvc-render" "$@"
  else xvfb-run -a -s '-screen 0 1280x1024x24' "$bin/wvc-render" "$@"; fi
}
run_render "$demo/study" --view composed --frames 0:10 --size 480x576 --overlay -o "$snap/composed"
run_render "$demo/study" --view endoscopic --frames 0:10 --size 480x480 --overlay -o "$snap/endoscopic"
echo "study:     $demo/study"
echo "snapshots: $snap/composed/frame_00000.png ... and $snap/endoscopic/"

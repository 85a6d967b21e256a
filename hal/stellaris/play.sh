#!/usr/bin/env bash
# play.sh: the Stellaris board in QEMU for a person: a window where QEMU
# has one (gtk or sdl, with X or Wayland), else VNC on 127.0.0.1.
# Usage: hal/stellaris/play.sh TOY.elf
set -u
# shellcheck source=tests/boards/qemu_for.sh
. "$(dirname "$0")/../../tests/boards/qemu_for.sh"
elf=${1:?usage: hal/stellaris/play.sh TOY.elf}
backends=$(qemu-system-arm -display help 2>/dev/null)
display=
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    for d in gtk sdl; do
        if printf '%s\n' "$backends" | grep -qx "$d"; then display=$d; break; fi
    done
fi
echo "keys: right next, left restart, up/down scale, Ctrl impulse (hold 1 s: help)"
echo "type 'quit' at the (qemu) prompt to leave; the presses are logged below as 'button F NAME'"
if [ -n "$display" ]; then
    echo "the OLED in a QEMU window ($display)"
else
    display=vnc=127.0.0.1:0,to=10
    echo "no QEMU window here (needs X or Wayland and QEMU's gtk or sdl display):"
    echo "the OLED is on VNC at 127.0.0.1:5900 (or the next free port to 5910:"
    echo "'info vnc' at the prompt says which); e.g. vncviewer 127.0.0.1:0"
fi
# shellcheck disable=SC2046
exec $(qemu_for stellaris) -kernel "$elf" -serial none -display "$display" \
    -semihosting-config enable=on,target=native -monitor stdio

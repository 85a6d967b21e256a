# qemu_for.sh: the QEMU machine each port runs on, the one table of it;
# sourced by the scripts that start the boards (and read by
# hal/stellaris/board.mk). Usage: $(qemu_for PORT)
# The display each port's demo draws, as the host is to be given it:
# $(display_for PORT)
qemu_for() {
    case $1 in
    cortex-m0) echo "qemu-system-arm -M microbit" ;;
    cortex-m3) echo "qemu-system-arm -M mps2-an385" ;;
    cortex-m4) echo "qemu-system-arm -M mps2-an386" ;;
    riscv32) echo "qemu-system-riscv32 -M virt -bios none" ;;
    stellaris) echo "qemu-system-arm -M lm3s6965evb" ;;
    avr) echo "qemu-system-avr -M mega2560" ;;
    *) echo "qemu_for: no machine for port '$1'" >&2; return 1 ;;
    esac
}
display_for() {
    case $1 in
    avr) echo "128x64" ;;   # the Makefile's AVR_DISPLAY
    *) echo "320x240" ;;
    esac
}

# Runs an image on its port's machine and leaves what it printed in OUT;
# returns the program's exit status (124: it never said). Semihosting
# prints on QEMU's stderr and exits QEMU; the AVR prints on its USART,
# says "exit N" and sleeps, so it is stopped once that line has come (the
# line is taken out of OUT). EXTRA: more QEMU options (-icount ...). The
# timeout is the watchdog.
board_run() { # port elf out [extra...]
    local port=$1 elf=$2 out=$3 pid status waited=0
    shift 3
    if [ "$port" = avr ]; then
        : > "$out" # there before the wait below reads it
        # shellcheck disable=SC2046
        $(qemu_for avr) "$@" -display none -monitor none -serial stdio -bios "$elf" > "$out" 2>&1 &
        pid=$!
        while ! grep -q '^exit ' "$out" && kill -0 "$pid" 2>/dev/null && [ $waited -lt 6000 ]; do
            sleep 0.1
            waited=$((waited + 1))
        done
        kill "$pid" 2>/dev/null
        wait "$pid" 2>/dev/null
        status=$(awk '$1 == "exit" { print $2 }' "$out")
        grep -v '^exit \|^qemu-system-avr: terminating' "$out" > "$out.lines"
        mv "$out.lines" "$out"
        return "${status:-124}"
    fi
    # shellcheck disable=SC2046
    timeout 600 $(qemu_for "$port") "$@" -display none -monitor none -serial none \
        -semihosting-config enable=on,target=native -kernel "$elf" > "$out" 2>&1
}

# qemu_for.sh: the QEMU machine each port runs on, the one table of it;
# sourced by the scripts that start the boards (and read by
# hal/stellaris/board.mk). Usage: $(qemu_for PORT)
# The display each port's demo draws, and the band's rows, as the host is
# to be given them: $(display_for PORT)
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
    avr) echo "128x64 2" ;;   # the Makefile's AVR_DISPLAY and AVR_BAND
    *) echo "320x240 8" ;;
    esac
}

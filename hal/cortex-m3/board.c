/* board.c: MPS2 AN385 specifics for the shared Cortex-M startup: none
 * needed before main (no FPU, no clock set-up under QEMU). */
void board_early_init(void) {}

/* link.ld: the Stellaris LM3S6965 (Cortex-M3) as QEMU's lm3s6965evb maps
 * it: 256 KB of flash at 0, 64 KB of SRAM at 0x20000000. */
MEMORY
{
    FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 256K
    RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 64K
}
INCLUDE hal/cortex-m/sections.ld

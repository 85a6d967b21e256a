/* link.ld: ARM MPS2 AN385 (Cortex-M3), as QEMU's mps2-an385 maps it: 4 MB
 * of SSRAM for code at 0, 4 MB at 0x20000000 for data. */
MEMORY
{
    FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 4M
    RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
INCLUDE hal/cortex-m/sections.ld

/* link.ld: ARM MPS2 AN386 (Cortex-M4F), as QEMU's mps2-an386 maps it: 4 MB
 * of SSRAM for code at 0, 4 MB at 0x20000000 for data. */
MEMORY
{
    FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 4M
    RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
INCLUDE hal/cortex-m/sections.ld

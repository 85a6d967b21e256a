/* link.ld: QEMU's RISC-V virt machine: RAM at 0x80000000, where -bios none
 * starts. Code and data share it; 64 KB of stack after .bss. */
ENTRY(_start)
MEMORY
{
    RAM (rwx) : ORIGIN = 0x80000000, LENGTH = 1M
}
SECTIONS
{
    .text : { KEEP(*(.text.start)) *(.text*) } > RAM
    .rodata : { *(.rodata*) *(.srodata*) } > RAM
    .data : {
        *(.data*)
        __global_pointer$ = . + 0x800;
        *(.sdata*)
        . = ALIGN(4);
    } > RAM
    .bss (NOLOAD) : {
        __bss_start = .;
        *(.sbss*) *(.bss*) *(COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM
    board_stack_bottom = __bss_end;
    board_stack_top = __bss_end + 64K;
    /DISCARD/ : { *(.comment) *(.riscv.attributes) }
}

/* start.S: entry on QEMU's RISC-V virt machine (-bios none jumps to the
 * ELF entry in RAM): set the stack and global pointers, then C. */
    .section .text.start
    .globl _start
_start:
    .option push
    .option norelax
    la gp, __global_pointer$
    .option pop
    la sp, board_stack_top
    call reset_c
1:  j 1b

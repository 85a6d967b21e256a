/* link.ld: the ATmega2560's memories for the demo and the benchmark:
 * 256 KB of flash from 0, 8 KB of RAM from 0x200 (the linker sees data
 * addresses from 0x800000, as avr-gcc puts them).
 *
 * The order in flash differs from avr-libc's usual one in one thing: the
 * initial values of .data come before the code, low in flash. avr-libc's
 * start-up code copies them to RAM with ELPM, and QEMU 7.2's mega2560
 * reads flash above 64 KB as zeros that way; below it, LPM and ELPM
 * agree. On a real part either order works. */
OUTPUT_FORMAT("elf32-avr", "elf32-avr", "elf32-avr")
OUTPUT_ARCH(avr:6)

MEMORY
{
    text (rx) : ORIGIN = 0, LENGTH = 256K
    data (rw!x) : ORIGIN = 0x800200, LENGTH = 8K
}

SECTIONS
{
    /* The vectors, the tables kept in flash (CORE_ROM, read by LPM: they
     * must stay in the low 64 KB), the jumps to code above 128 KB, the
     * constructor table and the start-up code, which runs through
     * .init0 to .init9 and calls main. */
    .text :
    {
        KEEP(*(.vectors))
        *(.progmem*)
        . = ALIGN(2);
        __trampolines_start = .;
        *(.trampolines*)
        __trampolines_end = .;
        *(.jumptables*)
        *(.lowtext*)
        __ctors_start = .;
        KEEP(*(.ctors))
        __ctors_end = .;
        __dtors_start = .;
        KEEP(*(.dtors))
        __dtors_end = .;
        KEEP(*(.init0)) KEEP(*(.init1)) KEEP(*(.init2)) KEEP(*(.init3)) KEEP(*(.init4))
        KEEP(*(.init5)) KEEP(*(.init6)) KEEP(*(.init7)) KEEP(*(.init8)) KEEP(*(.init9))
    } > text

    /* RAM's initial values, stored next in flash. */
    .data :
    {
        PROVIDE(__data_start = .);
        *(.data) *(.data*) *(.rodata) *(.rodata*)
        . = ALIGN(2);
        _edata = .;
        PROVIDE(__data_end = .);
    } > data AT> text
    __data_load_start = LOADADDR(.data);
    __data_load_end = __data_load_start + SIZEOF(.data);

    /* The code, and the exit's sections after main. */
    .code :
    {
        *(.text) *(.text.*)
        . = ALIGN(2);
        KEEP(*(.fini9)) KEEP(*(.fini8)) KEEP(*(.fini7)) KEEP(*(.fini6)) KEEP(*(.fini5))
        KEEP(*(.fini4)) KEEP(*(.fini3)) KEEP(*(.fini2)) KEEP(*(.fini1)) KEEP(*(.fini0))
        _etext = .;
    } > text

    .bss ADDR(.data) + SIZEOF(.data) (NOLOAD) :
    {
        PROVIDE(__bss_start = .);
        *(.bss) *(.bss*) *(COMMON)
        PROVIDE(__bss_end = .);
    } > data
    /* The stack runs from the top of RAM down to here. */
    __heap_start = .;
    __stack = 0x8021FF;
}

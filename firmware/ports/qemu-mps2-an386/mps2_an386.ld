/* MPS2 AN386 (Cortex-M4): 4 MiB ZBT SSRAM1 at 0 holds code and the vector table, 4 MiB SSRAM2/3
 * at 0x20000000 the data and the stack. The simulator's motion is loaded at 0x21000000 (PSRAM). */
MEMORY
{
  CODE (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(reset_handler)

SECTIONS
{
  .text : {
    KEEP(*(.vectors))
    *(.text*)
    *(.rodata*)
  } > CODE

  .ARM.exidx : {
    *(.ARM.exidx*)
    . = ALIGN(4);
    _etext = .;
  } > CODE

  .data : AT(_etext) {
    _sdata = .;
    *(.data*)
    . = ALIGN(4);
    _edata = .;
  } > RAM

  .bss (NOLOAD) : {
    _sbss = .;
    *(.bss*)
    *(COMMON)
    . = ALIGN(4);
    _ebss = .;
  } > RAM

  _stack_top = ORIGIN(RAM) + LENGTH(RAM);
}

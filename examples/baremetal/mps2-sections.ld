/* mps2-sections.ld -- output sections shared by mps2-an386.ld and mps2-an500.ld.
 * Needs MEMORY regions ROM (code, read-only data, vector table at its start)
 * and RAM (data, bss, stack at its top). */
ENTRY(Reset_Handler)

SECTIONS
{
  .text : {
    KEEP(*(.vectors))          /* vector table first: the core reads SP and PC from ROM address 0 */
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > ROM

  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > ROM
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > ROM

  .data : {
    . = ALIGN(4);
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > RAM AT > ROM
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) : {
    . = ALIGN(4);
    __bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > RAM

  /* newlib's malloc (not used by slopesim) would grow from here */
  end = .;
  _end = .;

  __stack_top = ORIGIN(RAM) + LENGTH(RAM);
  __stack_size = 0x10000;      /* 64 KB reserved for the stack: checked below */
  ASSERT(__bss_end + __stack_size <= __stack_top, "RAM overflow: .data + .bss + stack")
}

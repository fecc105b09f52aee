/* mps2-an386.ld -- QEMU mps2-an386 (Cortex-M4F, Arm AN386).  QEMU's map (hw/arm/mps2.c):
 * ZBT SSRAM1 0x00000000-0x003fffff (used as ROM: the vector table is read at 0),
 * ZBT SSRAM2&3 0x20000000-0x203fffff (RAM). */
MEMORY
{
  ROM (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
INCLUDE mps2-sections.ld

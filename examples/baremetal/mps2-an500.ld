/* mps2-an500.ld -- QEMU mps2-an500 (Cortex-M7, Arm AN500).  QEMU's map (hw/arm/mps2.c):
 * ZBT SSRAM1 0x00000000-0x003fffff (used as ROM), ZBT SSRAM2&3 0x20000000-0x203fffff (RAM);
 * the same as the AN386 for these two (the AN500 adds 16 MB PSRAM at 0x60000000). */
MEMORY
{
  ROM (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
INCLUDE mps2-sections.ld

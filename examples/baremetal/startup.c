/* startup.c -- minimal Cortex-M startup for the slopesim bare-metal test
 * (QEMU mps2-an386 = Cortex-M4F, mps2-an500 = Cortex-M7; any ARMv7E-M part).
 *
 * The vector table (initial stack pointer, reset and fault handlers) sits at
 * the start of ROM (section .vectors, placed first by mps2-sections.ld).
 * Reset_Handler: enables the FPU (CPACR CP10/CP11 full access) BEFORE any
 * floating-point instruction can run -- with -mfloat-abi=hard even a memcpy
 * or a double argument may use the FP registers -- then copies .data from
 * ROM to RAM, zeroes .bss and calls main(); main's return value is the exit
 * status (reported through semihosting, semihost.c).
 *
 * Keep this file free of floating point: it runs before the FPU is on. */
#include <stdint.h>
#include "semihost.h"

extern uint32_t __stack_top;                     /* from the linker script */
extern uint32_t __data_load, __data_start, __data_end, __bss_start, __bss_end;
extern int main(void);

void Reset_Handler(void);
void Default_Handler(void);
void HardFault_Handler(void);

#define SCB_CPACR (*(volatile uint32_t *)0xE000ED88u)

void Reset_Handler(void) {
  uint32_t *src, *dst;
#if defined(__ARM_FP)
  SCB_CPACR |= (0xFu << 20);  /* CP10, CP11: full access */
  __asm volatile("dsb\n\tisb" ::: "memory");
#endif
  for (src = &__data_load, dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (dst = &__bss_start; dst < &__bss_end;) *dst++ = 0;
  sh_exit(main());
}

void HardFault_Handler(void) {
  sh_write0("FAIL: HardFault\n");
  sh_exit(99);
}

void Default_Handler(void) {
  sh_write0("FAIL: unexpected exception\n");
  sh_exit(98);
}

/* ARMv7-M: 16 system exceptions; no device interrupts are used here. */
__attribute__((section(".vectors"), used))
static void (*const vector_table[16])(void) = {
  (void (*)(void))(uintptr_t)&__stack_top,  /* 0: initial SP */
  Reset_Handler,                            /* 1: reset */
  Default_Handler,                          /* 2: NMI */
  HardFault_Handler,                        /* 3: HardFault */
  Default_Handler,                          /* 4: MemManage */
  Default_Handler,                          /* 5: BusFault */
  Default_Handler,                          /* 6: UsageFault (e.g. FPU still disabled) */
  0, 0, 0, 0,                               /* 7-10: reserved */
  Default_Handler,                          /* 11: SVCall */
  Default_Handler,                          /* 12: DebugMonitor */
  0,                                        /* 13: reserved */
  Default_Handler,                          /* 14: PendSV */
  Default_Handler,                          /* 15: SysTick (not enabled as an interrupt) */
};

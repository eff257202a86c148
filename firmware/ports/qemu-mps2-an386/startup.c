/* Vector table and reset handler for the Cortex-M4 of the MPS2 AN386. */
#include <stdint.h>
#include <string.h>

extern uint32_t _etext, _sdata, _edata, _sbss, _ebss, _stack_top;
int main(void);
void reset_handler(void);
void timer0_irq_handler(void);
void uart0_rx_irq_handler(void);

static void default_handler(void) {
  for (;;) {
  }
}

#define CPACR (*(volatile uint32_t*)0xE000ED88u)

void reset_handler(void) {
  memcpy(&_sdata, &_etext, (size_t)((char*)&_edata - (char*)&_sdata));
  memset(&_sbss, 0, (size_t)((char*)&_ebss - (char*)&_sbss));
  CPACR |= 0xFu << 20; /* FPU: CP10 and CP11 full access */
  __asm volatile("dsb\n isb");
  main();
  for (;;) {
  }
}

/* 16 system exceptions, then IRQ 0 (UART0 RX) ... IRQ 8 (TIMER0). */
__attribute__((section(".vectors"), used)) static void (*const vectors[16 + 32])(void) = {
    (void (*)(void))(&_stack_top),
    reset_handler,
    default_handler, /* NMI */
    default_handler, /* HardFault */
    default_handler,
    default_handler,
    default_handler,
    0,
    0,
    0,
    0,
    default_handler, /* SVC */
    default_handler,
    0,
    default_handler, /* PendSV */
    default_handler, /* SysTick */
    [16 + 0] = uart0_rx_irq_handler,
    [16 + 8] = timer0_irq_handler,
};

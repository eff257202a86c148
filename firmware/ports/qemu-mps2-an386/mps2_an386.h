/* The few MPS2 AN386 peripherals the port uses (ARM CMSDK APB UART and timer). */
#ifndef MPS2_AN386_H
#define MPS2_AN386_H

#include <stdint.h>

#define MPS2_SYSCLK_HZ 25000000u

typedef struct {
  volatile uint32_t data;
  volatile uint32_t state; /* bit 0 TX full, bit 1 RX full */
  volatile uint32_t ctrl;  /* bit 0 TX enable, bit 1 RX enable, bit 3 RX interrupt */
  volatile uint32_t intstatus;
  volatile uint32_t bauddiv;
} cmsdk_uart_t;

typedef struct {
  volatile uint32_t ctrl; /* bit 0 enable, bit 3 interrupt enable */
  volatile uint32_t value;
  volatile uint32_t reload;
  volatile uint32_t intstatus;
} cmsdk_timer_t;

#define UART0 ((cmsdk_uart_t*)0x40004000u) /* the SINS stream: -serial #1 */
#define UART1 ((cmsdk_uart_t*)0x40005000u) /* the console: -serial #2 */
#define TIMER0 ((cmsdk_timer_t*)0x40000000u)
#define TIMER1 ((cmsdk_timer_t*)0x40001000u)
#define NVIC_ISER0 (*(volatile uint32_t*)0xE000E100u)

#define UART_STATE_TX_FULL 0x1u
#define UART_STATE_RX_FULL 0x2u
#define UART_CTRL_TX_EN 0x1u
#define UART_CTRL_RX_EN 0x2u
#define UART_CTRL_RX_IRQ 0x8u
#define UART_INT_RX 0x2u
#define TIMER_CTRL_EN 0x1u
#define TIMER_CTRL_IRQ 0x8u
#define IRQ_UART0_RX 0
#define IRQ_TIMER0 8

#endif /* MPS2_AN386_H */

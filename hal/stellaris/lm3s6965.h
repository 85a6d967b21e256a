/* lm3s6965.h: the LM3S6965's registers that this port uses, each named
 * once: system control's clock gating, the GPIO ports, SSI0, general-
 * purpose timer 0, and the Cortex-M3's SysTick and NVIC. Addresses and
 * offsets are the part's data sheet's. */
#ifndef BS_LM3S6965_H
#define BS_LM3S6965_H

#include <stdint.h>

#define REG(a) (*(volatile uint32_t *)(a))
#define PIN(n) (1u << (n))

/* System control: clock gating (a real part ignores a peripheral's
 * registers until its clock is on). RCGC1 bit 4 is SSI0, bit 16 timer 0;
 * RCGC2 bit n is GPIO port A + n. */
#define RCGC1 REG(0x400FE104u)
#define RCGC2 REG(0x400FE108u)
#define RCGC1_SSI0 PIN(4)
#define RCGC1_TIMER0 PIN(16)

/* GPIO: direction, alternate function, pull-up, digital enable; the data
 * register is address-masked, bits 2..9 of the address choosing the pins
 * read or written. */
#define PORT_A 0x40004000u
#define PORT_C 0x40006000u
#define PORT_D 0x40007000u
#define PORT_E 0x40024000u
#define PORT_F 0x40025000u
#define GPIO_DIR(port) REG((port) + 0x400)
#define GPIO_AFSEL(port) REG((port) + 0x420)
#define GPIO_PUR(port) REG((port) + 0x510)
#define GPIO_DEN(port) REG((port) + 0x51C)
#define GPIO_DATA(port, pins) REG((port) + ((uint32_t)(pins) << 2))

/* SSI0, a PL022: control, data, status, clock prescale. */
#define SSI0 0x40008000u
#define SSI_CR0 REG(SSI0 + 0x00)
#define SSI_CR1 REG(SSI0 + 0x04)
#define SSI_DR REG(SSI0 + 0x08)
#define SSI_SR REG(SSI0 + 0x0C)
#define SSI_CPSR REG(SSI0 + 0x10)
#define SR_TNF 0x02u   /* transmit FIFO not full */
#define SR_RNE 0x04u   /* receive FIFO not empty */
#define SR_BSY 0x10u   /* a frame is being shifted */

/* General-purpose timer 0. */
#define GPTM0 0x40030000u
#define GPTM_CFG REG(GPTM0 + 0x00)
#define GPTM_TAMR REG(GPTM0 + 0x04)
#define GPTM_CTL REG(GPTM0 + 0x0C)
#define GPTM_IMR REG(GPTM0 + 0x18)
#define GPTM_ICR REG(GPTM0 + 0x24)
#define GPTM_TAILR REG(GPTM0 + 0x28)
#define IRQ_TIMER0A 19

/* The Cortex-M3's SysTick and NVIC. */
#define SYST_CSR REG(0xE000E010u)
#define SYST_RVR REG(0xE000E014u)
#define SYST_CVR REG(0xE000E018u)
#define NVIC_ISER0 REG(0xE000E100u)
#define NVIC_ICPR0 REG(0xE000E280u)

#endif

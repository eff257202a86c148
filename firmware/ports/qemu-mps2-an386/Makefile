# The reference firmware for QEMU's mps2-an386 (Cortex-M4F), bare metal, newlib-nano.
#   make [BUILD=dir]      -> $(BUILD)/sins_fw_mps2_an386.elf, prints flash and RAM use
# Run: see docs/firmware.md ("QEMU port").
ROOT := ../../..
BUILD ?= build
CC := arm-none-eabi-gcc
SIZE := arm-none-eabi-size
ARCH := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
CFLAGS := $(ARCH) -std=c99 -Os -Wall -Wextra -Werror -ffunction-sections -fdata-sections -MMD -MP \
          -I. -I$(ROOT)/firmware/core -I$(ROOT)/firmware/models -I$(ROOT)/io/wire
LDFLAGS := $(ARCH) -T mps2_an386.ld -nostartfiles --specs=nano.specs --specs=nosys.specs \
           -Wl,--gc-sections -Wl,-Map=$(BUILD)/sins_fw_mps2_an386.map
SRCS := startup.c main.c motion_feed.c $(wildcard $(ROOT)/firmware/core/*.c) \
        $(wildcard $(ROOT)/firmware/models/*.c)
OBJS := $(patsubst %.c,$(BUILD)/obj/%.o,$(notdir $(SRCS)))
ELF := $(BUILD)/sins_fw_mps2_an386.elf

vpath %.c . $(ROOT)/firmware/core $(ROOT)/firmware/models

all: $(ELF)
	@$(SIZE) $(ELF) | awk 'NR==2 { printf "sins_fw_mps2_an386: flash %d bytes (text %d + data %d), RAM %d bytes (data %d + bss %d)\n", $$1+$$2, $$1, $$2, $$2+$$3, $$2, $$3 }'

$(ELF): $(OBJS) mps2_an386.ld Makefile
	$(CC) $(LDFLAGS) -o $@ $(OBJS)

$(BUILD)/obj/%.o: %.c | $(BUILD)/obj
	$(CC) $(CFLAGS) -c -o $@ $<

$(BUILD)/obj:
	mkdir -p $@

-include $(OBJS:.o=.d)

clean:
	rm -rf $(BUILD)

.PHONY: all clean

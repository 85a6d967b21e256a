# board.mk: the Stellaris LM3S6965 board (QEMU's lm3s6965evb): the toy on a
# 128 x 64 SSD0323 OLED over SPI with a five-key gamepad.
#   make cross          also builds build/cross/stellaris/toy.elf, with its size
#   make play-board     plays it in a QEMU window (or on VNC)
#   make board-test     drives it through QEMU's monitor against the host
#   make board-bench    instructions and SPI bytes per frame under -icount
#   make board-picture  docs/board-oled.png, the OLED from a screen dump

stellaris_CC = arm-none-eabi-gcc
stellaris_ARCH = -mcpu=cortex-m3 -mthumb -mfloat-abi=soft
stellaris_SRC = hal/cortex-m/startup.c hal/stellaris/pl022.c hal/stellaris/ssd0323.c \
                hal/stellaris/display.c hal/stellaris/gamepad.c
stellaris_PROGRAMS = hal/stellaris
# The image (toy.elf, or bench.elf for make board-bench) by the Makefile's
# IMAGE rule, as every board's.
$(eval $(call IMAGE,stellaris,stellaris,))
STELLARIS_ELF = build/cross/stellaris/toy.elf
STELLARIS_QEMU = $(shell . tests/boards/qemu_for.sh && qemu_for stellaris) -serial none -semihosting-config enable=on,target=native
OLED_PPM = build/test/oled_ppm

# Its size: flash (text, rodata, data), static RAM (data, bss: the band,
# the panel's copy and the game state among it).
.PHONY: stellaris-size
stellaris-size: $(STELLARIS_ELF)
	@size -A -d $< | awk '$$1 ~ /^\.(text|rodata|ARM\.exidx)$$/ { t += $$2 } $$1 == ".data" { d += $$2 } \
	    $$1 == ".bss" { b += $$2 } END { printf "stellaris: flash %d, static RAM %d bytes (%s)\n", t + d, d + b, "$<" }'

# The screen-dump converter the test and the picture use (host code).
$(OLED_PPM): $(call obj,san,tests/boards/oled_ppm.c host/png.c host/outfile.c)
	$(call link,$(CC),$(SAN))

# make cross and make test build these too (make test's recipe reads the
# variables when it runs; cross's prerequisites were read above).
CROSS_ELF += $(STELLARIS_ELF)
TEST_BINS += $(OLED_PPM)
cross: stellaris-size

.PHONY: play-board board-test board-bench board-picture
play-board: $(STELLARIS_ELF)
	hal/stellaris/play.sh $(STELLARIS_ELF)

board-test: $(STELLARIS_ELF) build/test/ballspring $(OLED_PPM)
	tests/boards/board_test.sh $(STELLARIS_ELF) build/test/ballspring $(OLED_PPM)

board-bench: build/cross/stellaris/bench.elf
	$(STELLARIS_QEMU) -icount shift=0 -display none -monitor none -kernel $<

board-picture: $(STELLARIS_ELF) build/test/ballspring $(OLED_PPM)
	BOARD_PICTURE=docs/board-oled.png tests/boards/board_test.sh $(STELLARIS_ELF) build/test/ballspring $(OLED_PPM)

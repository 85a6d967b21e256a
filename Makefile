# Makefile: every entry point of the project.
#   make            the host toy, build/host/ballspring
#   make check      the quick check: host unit tests, the command line and
#                   the golden values, with gcc and make alone (under 2 min)
#   make golden     rewrites tests/golden.txt from this build, says what changed
#   make test       unit tests (ASan + UBSan), float, double and exact-solve
#                   smoke builds, the command line, the firmware's symbols,
#                   the stress and fuzz runs in short, and the QEMU boards
#                   against the host (qemu-test); "N passed, N failed" last
#   make cross      the firmware for Cortex-M0, M3, M4F, RISC-V and the AVR, with sizes
#   make qemu-test  the demo on the four emulated boards, bit for bit
#   make bench-target  instructions per frame on every board (CSV, table)
#   make profile-target  the M0's instructions by function in one scene
#                   (SCENE=Wheel6, a label as the bench prints it)
#   make bench      host time per physics frame in Q16.16, float and double
#   make accuracy   the lab's accuracy runs and sweep (build/accuracy/)
#   make charts     the lab's charts in docs/ from those CSVs
#   make stability  the stability maps and charts in docs/
#   make stress     the long randomised run of the core, three scalars
#   make fuzz       the libFuzzer harnesses, FUZZ_SECONDS (60) each
#   make web        the toy as one web page, build/web/index.html
#   make web-test   that page in headless Chromium against the host
#   make docs       screenshots of every body type into docs/
#   make docs-figures  the documents' figures from the build (sizes, counts)
#   make clean      removes build/
#
# Every object is compiled once per configuration, by one pattern rule, into
# build/obj/CONFIG/ with its dependency file (-MMD): touching a file rebuilds
# what depends on it and nothing else, and make -j works.

CC      ?= gcc
# -Wdeclaration-after-statement keeps the one style of declarations: at the
# top of the block (docs/contributing.md).
CSTD     = -std=c11 -Wall -Wextra -Werror -Wshadow -Wstrict-prototypes -Wdeclaration-after-statement
OPT      = -O2 -g
SAN      = -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
# -fno-math-errno lets __builtin_sqrt become an instruction in the float builds.
FLOATOPT = -fno-math-errno -ffp-contract=off
FUZZ_CC ?= clang
FUZZ_FLAGS = -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer

# ------------------------------------------------------------ sources ----
# The drawing, a room per thing drawn (firmware/render/).
RENDER_SRC = $(addprefix firmware/render/,render.c shapes.c balls.c bars.c wood.c coils.c background.c overlay.c)
# The world's stages (firmware/world/); the lab's methods are built only
# into the lab (LAB_METHODS_SRC, with WORLD_LAB_METHODS: LABOBJ below).
WORLD_SRC = firmware/world/build.c firmware/world/step.c firmware/world/walls.c \
            firmware/world/passes.c firmware/world/rigid.c firmware/world/push.c firmware/world/settings.c
LAB_METHODS_SRC = firmware/world/lab_methods.c
FW_SRC   = firmware/q16.c $(WORLD_SRC) firmware/scene.c firmware/ragdoll.c \
           firmware/game.c $(RENDER_SRC) firmware/font.c firmware/crc32.c firmware/sound.c
# The physics alone, which the labs build in three scalars.
PHYS_SRC = firmware/q16.c $(WORLD_SRC) firmware/scene.c firmware/ragdoll.c
HOST_SRC = host/hal_host.c host/png.c host/outfile.c host/script.c host/cli.c host/wav.c
TOY_SRC  = host/main.c host/term.c
# What the toy's own code takes from the firmware beside the cores.
TOY_FW   = firmware/crc32.c
# The game core in three scalars for the toy's --scalar, combined objects
# (rules under "cores").
CORE_SRC = $(FW_SRC) hal/core_api.c
CORE_OBJ = build/host/core-q16.o build/host/core-float.o build/host/core-double.o
CORE_TEST_OBJ = build/test/core-q16.o build/test/core-float.o build/test/core-double.o
LAB_SRC  = host/lab/svg.c host/lab/lab_charts.c
STAB_SRC = host/lab/stability_kernels.c
# The unit suites: each tests/unit/test_*.c that defines a TEST_SUITE, listed for
# test_main.c in build/test/suites.h; a new suite is a new file and no more.
SUITE_SRC = $(shell grep -l '^TEST_SUITE' tests/unit/test_*.c)
TEST_SRC = tests/unit/test_main.c tests/unit/test_run.c tests/unit/test_files.c $(SUITE_SRC)
SMOKE_SRC = tests/unit/test_smoke.c tests/unit/test_run.c tests/unit/test_physics.c host/hal_host.c host/png.c host/outfile.c
# The lab's physics in three scalars, combined objects (rules under "lab").
LAB_OBJ = build/lab/lab-q16.o build/lab/lab-float.o build/lab/lab-double.o
LAB_TEST_OBJ = build/test/lab-q16.o build/test/lab-float.o build/test/lab-double.o

# ------------------------------------------------------ configurations ----
# CONFIG(name, compiler, flags): objects build/obj/NAME/PATH.o from PATH.c.
# Each configuration's flags are written to build/obj/NAME/flags, which is
# rewritten only when they change and which every object depends on: a
# different CC or OPT rebuilds what it changes.
define CONFIG
build/obj/$(1)/flags: FORCE
	@mkdir -p $$(@D)
	@echo '$(2) $$(CSTD) $(3)' | cmp -s - $$@ || echo '$(2) $$(CSTD) $(3)' > $$@
build/obj/$(1)/%.o: %.c build/obj/$(1)/flags
	@mkdir -p $$(@D)
	$(2) $$(CSTD) $(3) -MMD -MP -c -o $$@ $$<
endef
.PHONY: FORCE
FORCE:
$(eval $(call CONFIG,host,$$(CC),$$(OPT) $$(FLOATOPT)))
$(eval $(call CONFIG,float,$$(CC),$$(OPT) $$(FLOATOPT) -DSCALAR=SCALAR_FLOAT))
$(eval $(call CONFIG,double,$$(CC),$$(OPT) $$(FLOATOPT) -DSCALAR=SCALAR_DOUBLE))
$(eval $(call CONFIG,san,$$(CC),$$(OPT) $$(FLOATOPT) $$(SAN)))
$(eval $(call CONFIG,san-float,$$(CC),$$(OPT) $$(FLOATOPT) $$(SAN) -DSCALAR=SCALAR_FLOAT))
$(eval $(call CONFIG,san-double,$$(CC),$$(OPT) $$(FLOATOPT) $$(SAN) -DSCALAR=SCALAR_DOUBLE))
$(eval $(call CONFIG,san-exact,$$(CC),$$(OPT) $$(FLOATOPT) $$(SAN) -DSIM_LINK_SOLVE=LINK_EXACT))
# The lab's builds of the physics, with its methods built in.
LAB_FLAGS = -DWORLD_LAB_METHODS=1
$(eval $(call CONFIG,lab,$$(CC),$$(OPT) $$(FLOATOPT) $$(LAB_FLAGS)))
$(eval $(call CONFIG,lab-float,$$(CC),$$(OPT) $$(FLOATOPT) $$(LAB_FLAGS) -DSCALAR=SCALAR_FLOAT))
$(eval $(call CONFIG,lab-double,$$(CC),$$(OPT) $$(FLOATOPT) $$(LAB_FLAGS) -DSCALAR=SCALAR_DOUBLE))
$(eval $(call CONFIG,san-lab,$$(CC),$$(OPT) $$(FLOATOPT) $$(SAN) $$(LAB_FLAGS)))
$(eval $(call CONFIG,san-lab-float,$$(CC),$$(OPT) $$(FLOATOPT) $$(SAN) $$(LAB_FLAGS) -DSCALAR=SCALAR_FLOAT))
$(eval $(call CONFIG,san-lab-double,$$(CC),$$(OPT) $$(FLOATOPT) $$(SAN) $$(LAB_FLAGS) -DSCALAR=SCALAR_DOUBLE))
# The firmware on its own, freestanding, for the symbol check.
$(eval $(call CONFIG,free,$$(CC),-O2 -ffreestanding))
# The same sources at -O3, whose deeper analysis warns of more: built (not
# linked) by make test, so that OPT=-O3 keeps building.
$(eval $(call CONFIG,o3,$$(CC),-O3 $$(FLOATOPT)))
O3_OBJ = $(call obj,o3,$(FW_SRC) $(HOST_SRC) $(TOY_SRC) hal/core_api.c)
$(eval $(call CONFIG,fuzz,$$(FUZZ_CC),$$(FUZZ_FLAGS)))
# obj(config, sources): their objects in that configuration.
obj = $(patsubst %.c,build/obj/$(1)/%.o,$(2))
# link(compiler, flags): a program from the prerequisites' objects.
link = @mkdir -p $(@D) && $(1) $(2) -o $@ $(filter %.o,$^)

# ---------------------------------------------------------------- host ----
BIN = build/host/ballspring
.PHONY: all test check golden cross qemu-test bench-target profile-target fuzz bench accuracy charts stability stress docs docs-before-after clean docs-figures
all: $(BIN)
$(BIN): $(call obj,host,$(HOST_SRC) $(TOY_SRC) $(TOY_FW)) $(CORE_OBJ)
	$(call link,$(CC),)

# --------------------------------------------------------------- cores ----
# The game core in three scalars in one program, as the lab has its physics:
# the firmware and hal/core_api.c compiled per scalar and combined (ld -r)
# into one object that keeps only its core_api_SCALAR global, so the three
# link side by side and main.c calls the one --scalar names.
# COREOBJ(output, config, scalar): the combined object.
define COREOBJ
$(1): $$(call obj,$(2),$$(CORE_SRC))
	@mkdir -p $$(@D)
	ld -r -o $$@.tmp $$^
	objcopy --keep-global-symbol=core_api_$(3) $$@.tmp $$@ && rm $$@.tmp
endef
$(eval $(call COREOBJ,build/host/core-q16.o,host,q16))
$(eval $(call COREOBJ,build/host/core-float.o,float,float))
$(eval $(call COREOBJ,build/host/core-double.o,double,double))
$(eval $(call COREOBJ,build/test/core-q16.o,san,q16))
$(eval $(call COREOBJ,build/test/core-float.o,san-float,float))
$(eval $(call COREOBJ,build/test/core-double.o,san-double,double))
# The same without the balls' store (RENDER_SPRITE_STORE=0, as the AVR
# draws for want of RAM): make test holds its pictures to the golden ones.
NOSTORE = -DRENDER_SPRITE_STORE=0
$(eval $(call CONFIG,nostore,$$(CC),$$(OPT) $$(FLOATOPT) $$(NOSTORE)))
$(eval $(call CONFIG,nostore-float,$$(CC),$$(OPT) $$(FLOATOPT) $$(NOSTORE) -DSCALAR=SCALAR_FLOAT))
$(eval $(call CONFIG,nostore-double,$$(CC),$$(OPT) $$(FLOATOPT) $$(NOSTORE) -DSCALAR=SCALAR_DOUBLE))
$(eval $(call COREOBJ,build/nostore/core-q16.o,nostore,q16))
$(eval $(call COREOBJ,build/nostore/core-float.o,nostore-float,float))
$(eval $(call COREOBJ,build/nostore/core-double.o,nostore-double,double))
build/nostore/ballspring: $(call obj,nostore,$(HOST_SRC) $(TOY_SRC) $(TOY_FW)) \
                          build/nostore/core-q16.o build/nostore/core-float.o build/nostore/core-double.o
	$(call link,$(CC),)

# ---------------------------------------------------------------- test ----
# The unit tests and the program under test, both with the sanitizers on;
# the smoke builds run the physics tests as float, double and with the
# exact link solve.
# The program carries the core in all three scalars (--scalar), so the
# golden values of each come from it (tests/golden.sh).
build/test/ballspring: $(call obj,san,$(HOST_SRC) $(TOY_SRC) $(TOY_FW)) $(CORE_TEST_OBJ)
	$(call link,$(CC),$(SAN))
GOLDEN_BINS = build/test/ballspring
build/test/suites.h: FORCE
	@mkdir -p $(@D)
	@sed -n 's/^TEST_SUITE(\([a-z0-9_]*\).*/SUITE(\1)/p' $(SUITE_SRC) | cmp -s - $@ || \
	    sed -n 's/^TEST_SUITE(\([a-z0-9_]*\).*/SUITE(\1)/p' $(SUITE_SRC) > $@
build/obj/san/tests/unit/test_main.o: build/test/suites.h
build/test/unit: $(call obj,san,$(FW_SRC) $(HOST_SRC) host/term.c $(LAB_SRC) $(STAB_SRC) $(TEST_SRC)) $(LAB_TEST_OBJ) \
                 $(CORE_TEST_OBJ)
	$(call link,$(CC),$(SAN)) -lm
build/test/smoke_float: $(call obj,san-float,$(FW_SRC) $(SMOKE_SRC))
	$(call link,$(CC),$(SAN)) -lm
build/test/smoke_double: $(call obj,san-double,$(FW_SRC) $(SMOKE_SRC))
	$(call link,$(CC),$(SAN)) -lm
build/test/smoke_exact: $(call obj,san-exact,$(FW_SRC) $(SMOKE_SRC))
	$(call link,$(CC),$(SAN)) -lm
# Seeded random button sequences through game_step, every frame checked
# against the core's invariants (tests/stress/stress.c), in each scalar.
build/test/stress: $(call obj,san,tests/stress/stress.c $(FW_SRC))
	$(call link,$(CC),$(SAN)) -lm
build/test/stress_float: $(call obj,san-float,tests/stress/stress.c $(FW_SRC))
	$(call link,$(CC),$(SAN)) -lm
build/test/stress_double: $(call obj,san-double,tests/stress/stress.c $(FW_SRC))
	$(call link,$(CC),$(SAN)) -lm
FREE_OBJ = $(call obj,free,$(FW_SRC))

TEST_BINS = build/test/unit $(GOLDEN_BINS) build/nostore/ballspring build/test/smoke_float build/test/smoke_double \
            build/test/smoke_exact build/test/stress build/test/stress_float build/test/stress_double
test:
	$(MAKE) --no-print-directory $(TEST_BINS) $(LAB) $(FUZZ_BINS) $(FREE_OBJ) $(O3_OBJ) $(CROSS_ELF) $(AVR_ELF) $(FLOAT_DEMO_ELF) $(WEB_TEST_DEPS) $(FIGURE_DEPS) \
	    build/cross/cortex-m0-profile/bench.elf
	FREE_OBJ="$(FREE_OBJ)" FW_SRC="$(FW_SRC)" tests/run.sh "$(DEMO_FRAMES)" "$(DEMO_CRC_EVERY)" "$(FLOAT_IMAGES)" $(CROSS_PORTS) avr

# The quick check for the edit-test loop, with gcc and make alone: the host
# toy, the unit tests, the command line and the golden values.
check:
	$(MAKE) --no-print-directory $(BIN) build/test/unit $(GOLDEN_BINS) $(LAB)
	tests/check.sh

# Rewrites tests/golden.txt from this build and prints what changed: for a
# change that means to alter the pictures or the physics (say why in the
# commit).
golden:
	$(MAKE) --no-print-directory $(GOLDEN_BINS)
	tests/golden.sh --update build/test/ballspring

# ---------------------------------------------------------------- docs ----
# One picture per body type, each from a headless run at the frame named
# here (just after the bodies land, springs squashed); and the help overlay.
DOC_SHOTS = chain2:64 chain3:64 chain4:70 wheel4:64 wheel5:64 wheel6:64 ragdoll:200
docs: $(BIN)
	@mkdir -p build/docs
	@set -e; for shot in $(DOC_SHOTS); do \
	    scene=$${shot%%:*}; frame=$${shot##*:}; \
	    $(BIN) --headless --frames $$frame --scene $$scene --screenshot-at $$frame --out build/docs; \
	    mv build/docs/frame-$$(printf %06d $$frame).png docs/$$scene.png; \
	    echo "docs/$$scene.png"; \
	done
	@$(BIN) --headless --frames 30 --scene wheel5 --script 1:help --screenshot-at 30 --out build/docs
	@mv build/docs/frame-000030.png docs/help.png && echo docs/help.png
	@# the stick chain picked up by its first ball (where it starts) and held up
	@$(BIN) --headless --frames 700 --scene chain4 --script "1:drag 488 318,2:drag 700 690" \
	    --screenshot-at 700 --out build/docs
	@mv build/docs/frame-000700.png docs/held.png && echo docs/held.png

# The picture before the drawing's work for the micro:bit (BEFORE: the
# commit before the springs became a wire) and now, side by side in
# docs/microcontrollers.md: Woody and Wheel6 at their DOC_SHOTS frames, at
# 320 x 240, 640 x 480 and on the Stellaris board's 128 x 64 panel. The old
# tree is taken from git (git archive) and built in build/before.
BEFORE = f557643
BEFORE_SHOTS = ragdoll:200 wheel6:64
docs-before-after: $(BIN)
	rm -rf build/before && mkdir -p build/before/shots docs/before-after
	git archive $(BEFORE) | tar -x -C build/before
	$(MAKE) --no-print-directory -C build/before build/host/ballspring
	@set -e; for shot in $(BEFORE_SHOTS); do \
	    scene=$${shot%%:*}; frame=$${shot##*:}; \
	    for size in 320x240 640x480 board; do \
	        look="--size $$size"; [ $$size = board ] && look="--size 128x64 --gray4 --keys gamepad"; \
	        for bin in before:build/before/build/host/ballspring after:$(BIN); do \
	            $${bin#*:} --headless --frames $$frame --scene $$scene $$look --screenshot-at $$frame \
	                --out build/before/shots --quiet; \
	            mv build/before/shots/frame-$$(printf %06d $$frame).png docs/before-after/$$scene-$$size-$${bin%%:*}.png; \
	            echo docs/before-after/$$scene-$$size-$${bin%%:*}.png; \
	        done; \
	    done; \
	done

clean:
	rm -rf build

# --------------------------------------------------------------- cross ----
# One firmware image per core: the same firmware/ sources, the board
# programs (hal/programs: the demo, the benchmark), the board support every
# port shares (semihosting, C library stand-ins), and the port's startup
# code and linker script. No C library: -nostdlib, libgcc for what the core
# lacks (division on M0, 64-bit division everywhere). The machine each
# port runs on under QEMU is in tests/boards/qemu_for.sh.
CROSS_PORTS = cortex-m0 cortex-m3 cortex-m4 riscv32
DEMO_FRAMES = 1800
DEMO_CRC_EVERY = 180
BOARD_SRC = hal/board.c hal/semihost.c hal/libc/mem.c hal/libc/sqrtf.c
XFLAGS = -std=c11 -Wall -Wextra -Werror -Wdeclaration-after-statement -Os -g -ffreestanding -nostdlib \
         -ffunction-sections -fdata-sections -fstack-usage -MMD -MP \
         -DDEMO_FRAMES=$(DEMO_FRAMES) -DDEMO_CRC_EVERY=$(DEMO_CRC_EVERY) -Ibuild/cross

cortex-m0_CC = arm-none-eabi-gcc
cortex-m0_ARCH = -mcpu=cortex-m0 -mthumb -mfloat-abi=soft
cortex-m0_SRC = hal/cortex-m/startup.c hal/cortex-m0/board.c
# The micro:bit's nRF51822 feeds its SPI master a byte at a time from the
# processor (no DMA to overlap with the drawing): its demo and bench draw
# into one band of 4 rows, the bytes of the others' two bands of 2.
cortex-m0_DEFS = -DBANDS=1 -DBAND_LINES=4
cortex-m3_CC = arm-none-eabi-gcc
cortex-m3_ARCH = -mcpu=cortex-m3 -mthumb -mfloat-abi=soft
cortex-m3_SRC = hal/cortex-m/startup.c hal/cortex-m3/board.c
cortex-m4_CC = arm-none-eabi-gcc
cortex-m4_ARCH = -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard
cortex-m4_SRC = hal/cortex-m/startup.c hal/cortex-m4/board.c
riscv32_CC = riscv64-unknown-elf-gcc
riscv32_ARCH = -march=rv32imac -mabi=ilp32 -mcmodel=medany
riscv32_SRC = hal/riscv32/start.S hal/riscv32/startup.c

build/cross/demo_script.h: tests/demo.script hal/programs/script2c.awk firmware/io.h
	@mkdir -p $(dir $@)
	awk -f hal/programs/script2c.awk firmware/io.h $< > $@.tmp && mv $@.tmp $@

# Compiled object by object in a folder per image, so each .su file (stack
# use per function) stays beside its object. IMAGE(dir, port, flags): the
# objects and programs of build/cross/DIR for a port, with extra flags.
# The programs (main) are in hal/programs, or in PORT_PROGRAMS where a port
# has its own (the Stellaris board's toy and bench). The image's flags are
# in build/cross/DIR/flags, a dependency of its objects, so a different
# DEMO_FRAMES rebuilds the demo.
define IMAGE
$(1)_OBJ = $$(patsubst %,build/cross/$(1)/%.o,$$(basename $$(FW_SRC) $$(BOARD_SRC) $$($(2)_SRC)))
build/cross/$(1)/flags: FORCE
	@mkdir -p $$(@D)
	@echo '$$($(2)_CC) $$(XFLAGS) $$($(2)_ARCH) $$($(2)_DEFS) $(3)' | cmp -s - $$@ || echo '$$($(2)_CC) $$(XFLAGS) $$($(2)_ARCH) $$($(2)_DEFS) $(3)' > $$@
build/cross/$(1)/%.o: %.c build/cross/$(1)/flags
	@mkdir -p $$(@D)
	$$($(2)_CC) $$(XFLAGS) $$($(2)_ARCH) $$($(2)_DEFS) $(3) -c -o $$@ $$<
build/cross/$(1)/%.o: %.S build/cross/$(1)/flags
	@mkdir -p $$(@D)
	$$($(2)_CC) $$($(2)_ARCH) -c -o $$@ $$<
build/cross/$(1)/hal/programs/demo.o: build/cross/demo_script.h
build/cross/$(1)/%.elf: build/cross/$(1)/$(or $($(2)_PROGRAMS),hal/programs)/%.o $$($(1)_OBJ) hal/$(2)/link.ld
	$$($(2)_CC) $$($(2)_ARCH) -nostdlib -Wl,--gc-sections -Wl,-Map=$$(basename $$@).map \
	    -T hal/$(2)/link.ld -o $$@ $$(filter %.o,$$^) -lgcc
# Every board's bench is the one benchmark (hal/programs/bench.h) with the
# board's display, and a port's own lines where it has a program of its own.
build/cross/$(1)/bench.elf: build/cross/$(1)/hal/programs/bench_game.o
endef
$(foreach p,$(CROSS_PORTS),$(eval $(call IMAGE,$(p),$(p),)))
# The float build of the same physics, for the benchmark and the demo
# against the host's --scalar float: soft float on the M0, the FPU on the M4F.
FLOAT_PORTS = cortex-m0 cortex-m4
$(foreach p,$(FLOAT_PORTS),$(eval $(call IMAGE,$(p)-float,$(p),-DSCALAR=SCALAR_FLOAT -fno-math-errno -ffp-contract=off)))
# The images are kept with their objects' .su files (not intermediate).
.SECONDARY:

# The Arduino Mega 2560 (hal/avr): an 8-bit AVR, where int is 16 bits, with
# 8 KB of RAM. avr-libc's start-up code, linker script and mem*; the core's
# big tables kept in flash (CORE_ROM, firmware/rom.h: __flash is GNU C); a
# 128 x 64 display drawn in bands of AVR_BAND rows, the host given the same
# size (tests/qemu_test.sh). The stack runs from the end of .bss to the top
# of RAM (0x21FF; the linker sees data addresses from 0x800000).
AVR_DISPLAY = 128x64
AVR_BAND = 1
AVR_FLAGS = -mmcu=atmega2560 -std=gnu11 -DCORE_ROM=__flash -DRENDER_SPRITE_STORE=0 -Wall -Wextra -Werror -Wdeclaration-after-statement \
            -Os -g -ffunction-sections -fdata-sections -fstack-usage -MMD -MP -Ibuild/cross \
            -DDEMO_FRAMES=$(DEMO_FRAMES) -DDEMO_CRC_EVERY=$(DEMO_CRC_EVERY) -DBAND_LINES=$(AVR_BAND) \
            -DDISPLAY_W=$(firstword $(subst x, ,$(AVR_DISPLAY))) -DDISPLAY_H=$(lastword $(subst x, ,$(AVR_DISPLAY)))
AVR_OBJ = $(patsubst %.c,build/cross/avr/%.o,$(FW_SRC) hal/board.c hal/avr/board.c)
AVR_ELF = build/cross/avr/demo.elf
build/cross/avr/flags: FORCE
	@mkdir -p $(@D)
	@echo 'avr-gcc $(AVR_FLAGS)' | cmp -s - $@ || echo 'avr-gcc $(AVR_FLAGS)' > $@
build/cross/avr/%.o: %.c build/cross/avr/flags
	@mkdir -p $(@D)
	avr-gcc $(AVR_FLAGS) -c -o $@ $<
build/cross/avr/hal/programs/demo.o: build/cross/demo_script.h
# The benchmark runs under simavr, whose Timer1 counts the processor's
# cycles exactly (QEMU's AVR timer refuses -icount): its loader takes
# .text and .data alone, so this image keeps avr-libc's own layout.
AVR_LINK = avr-gcc -mmcu=atmega2560 -Wl,--gc-sections -Wl,-Map=$(basename $@).map \
           -Wl,--defsym=board_stack_bottom=__heap_start -Wl,--defsym=board_stack_top=0x802200
build/cross/avr/bench.elf: build/cross/avr/hal/programs/bench.o build/cross/avr/hal/programs/bench_game.o $(AVR_OBJ)
	$(AVR_LINK) -o $@ $(filter %.o,$^)
build/cross/avr/%.elf: build/cross/avr/hal/programs/%.o $(AVR_OBJ) hal/avr/link.ld
	$(AVR_LINK) -T hal/avr/link.ld -o $@ $(filter %.o,$^)

CROSS_ELF = $(foreach p,$(CROSS_PORTS),build/cross/$(p)/demo.elf)
FLOAT_IMAGES = $(foreach p,$(FLOAT_PORTS),$(p)-float)
FLOAT_DEMO_ELF = $(foreach p,$(FLOAT_IMAGES),build/cross/$(p)/demo.elf)
BENCH_ELF = $(foreach p,$(CROSS_PORTS),build/cross/$(p)/bench.elf) \
            $(foreach p,$(FLOAT_PORTS),build/cross/$(p)-float/bench.elf) build/cross/avr/bench.elf
cross: $(CROSS_ELF) $(AVR_ELF)
	@tests/boards/sizes.sh $(CROSS_PORTS) avr

# Instructions per physics frame and per drawn frame on every core, and for
# the float build on M0 (soft float) and M4F (FPU): a table and a CSV.
bench-target: $(BENCH_ELF)
	tests/boards/bench_target.sh build/bench/target.csv $(CROSS_PORTS) $(foreach p,$(FLOAT_PORTS),$(p)-float) avr

# Where the M0's instructions go in one scene's frames, by function
# (tests/boards/profile_target.sh): make profile-target SCENE=RagDoll.
# The benchmark's image built to run PROFILE_FRAMES frames of the scene.
SCENE = Wheel6
PROFILE_FRAMES = 10
$(eval $(call IMAGE,cortex-m0-profile,cortex-m0,-DPROFILE_SCENE=$(SCENE) -DPROFILE_FRAMES=$(PROFILE_FRAMES)))
build/cross/cortex-m0-profile/bench.elf: build/cross/cortex-m0-profile/hal/programs/profile.o
profile-target: build/cross/cortex-m0-profile/bench.elf
	tests/boards/profile_target.sh $< $(PROFILE_FRAMES) build/bench/profile-$(SCENE).csv

# The demo on every board against the host, bit for bit; then the budgets
# and the no-float checks (the stack peaks come from the QEMU runs).
# The float images run the same demo against the host's --scalar float.
qemu-test: $(CROSS_ELF) $(AVR_ELF) $(FLOAT_DEMO_ELF) build/test/ballspring
	tests/boards/qemu_test.sh build/test/ballspring $(DEMO_FRAMES) $(DEMO_CRC_EVERY) $(CROSS_PORTS) avr $(FLOAT_IMAGES)
	tests/boards/cross_checks.sh $(CROSS_PORTS) avr
	@tests/boards/sizes.sh $(CROSS_PORTS) avr $(FLOAT_IMAGES)

# ---------------------------------------------------------------- fuzz ----
# libFuzzer harnesses (clang): the script parser, the command-line parser,
# the core fed arbitrary button streams, and the terminal's input decoder
# (tests/fuzz/fuzz_*.c). make test runs
# each for a few seconds (tests/run.sh); make fuzz for FUZZ_SECONDS each, in
# build/fuzz/corpus-NAME, seeded from tests/fuzz/corpus/NAME and tests/fuzz/crashes/
# and kept between runs, so tests/ is never written.
FUZZ_SECONDS ?= 60
FUZZ_BINS = build/fuzz/script build/fuzz/cli build/fuzz/core build/fuzz/term
build/fuzz/script: $(call obj,fuzz,tests/fuzz/fuzz_script.c host/script.c)
	$(call link,$(FUZZ_CC),$(FUZZ_FLAGS))
build/fuzz/cli: $(call obj,fuzz,tests/fuzz/fuzz_cli.c host/cli.c host/script.c)
	$(call link,$(FUZZ_CC),$(FUZZ_FLAGS))
build/fuzz/core: $(call obj,fuzz,tests/fuzz/fuzz_core.c $(FW_SRC))
	$(call link,$(FUZZ_CC),$(FUZZ_FLAGS))
build/fuzz/term: $(call obj,fuzz,tests/fuzz/fuzz_term.c host/term.c)
	$(call link,$(FUZZ_CC),$(FUZZ_FLAGS))
fuzz: $(FUZZ_BINS)
	tests/fuzz/fuzz.sh $(FUZZ_SECONDS) build/fuzz

# ----------------------------------------------------------------- lab ----
# The physics in three scalars in one program: host/lab/lab_variant.c and
# the physics with the lab's methods (WORLD_LAB_METHODS), compiled per
# scalar and combined (ld -r) into one object that keeps only its
# lab_api_SCALAR global, so the three link side by side.
# LABOBJ(output, config, scalar): the combined object.
define LABOBJ
$(1): $$(call obj,$(2),$$(PHYS_SRC) $$(LAB_METHODS_SRC) host/lab/lab_variant.c)
	@mkdir -p $$(@D)
	ld -r -o $$@.tmp $$^
	objcopy --keep-global-symbol=lab_api_$(3) $$@.tmp $$@ && rm $$@.tmp
endef
$(eval $(call LABOBJ,build/lab/lab-q16.o,lab,q16))
$(eval $(call LABOBJ,build/lab/lab-float.o,lab-float,float))
$(eval $(call LABOBJ,build/lab/lab-double.o,lab-double,double))
# The same, sanitized, for tests/unit/test_lab.c.
$(eval $(call LABOBJ,build/test/lab-q16.o,san-lab,q16))
$(eval $(call LABOBJ,build/test/lab-float.o,san-lab-float,float))
$(eval $(call LABOBJ,build/test/lab-double.o,san-lab-double,double))

LAB = build/lab/lab
$(LAB): $(call obj,host,host/lab/lab.c $(LAB_SRC)) $(LAB_OBJ)
	$(call link,$(CC),) -lm
# Host time per physics frame, every scene and scalar (build/bench/host.csv).
bench: $(LAB)
	$(LAB) bench
# Deviation, constraints, energy, creep, free fall, the sweep (build/accuracy/).
accuracy: $(LAB)
	$(LAB) accuracy
# The charts in docs/ from the CSVs of bench and accuracy (and bench-target's
# build/bench/target.csv when it is there). The two whose axis is host time
# differ from run to run, so they go to build/charts/ and docs/ keeps only
# what a second run draws the same.
HOST_TIME_CHARTS = cost-error-host.svg cost-error-methods.svg
charts: $(LAB)
	@[ -f build/bench/host.csv ] || $(LAB) bench
	@[ -f build/accuracy/sweep.csv ] || $(LAB) accuracy
	$(LAB) charts
	@mkdir -p build/charts
	@for f in $(HOST_TIME_CHARTS); do mv docs/$$f build/charts/$$f && echo "moved: build/charts/$$f"; done

# Where each integrator, relaxation and Q16.16 itself break: the kernels
# (host/lab/stability_kernels.c) in Q16.16 and float, the toy's limits
# through the lab's three physics builds; maps and charts in docs/, each
# part's CSV in build/stability/ and beside them in docs/.
STABILITY = build/lab/stability
$(STABILITY): $(call obj,host,host/lab/stability.c $(STAB_SRC) host/lab/svg.c firmware/q16.c) $(LAB_OBJ)
	$(call link,$(CC),) -lm
stability: $(STABILITY)
	$(STABILITY)

# -------------------------------------------------------------- stress ----
# make test runs a bounded number of sequences (tests/run.sh); make stress
# the long run, STRESS_SEQUENCES of STRESS_FRAMES frames on each build,
# printing what it covered.
STRESS_SEQUENCES ?= 5000
STRESS_FRAMES ?= 2000
stress: build/test/stress build/test/stress_float build/test/stress_double
	tests/stress/stress.sh $(STRESS_SEQUENCES) $(STRESS_SEQUENCES) $(STRESS_FRAMES)

# The browser port: make web, make web-test (hal/web/web.mk).
include hal/web/web.mk
# The Stellaris board with its OLED and gamepad (hal/stellaris/board.mk).
include hal/stellaris/board.mk

# ------------------------------------------------------------ figures ----
# The figures in README.md and docs/*.md that change with the code (sizes,
# the page's bytes, instructions per frame) sit in marked blocks that
# tests/static/docs_figures.sh writes from the build; make test checks them
# against the build exactly. The stack peaks come from make qemu-test.
FIGURE_DEPS = $(BENCH_ELF) build/cross/stellaris/bench.elf $(STELLARIS_ELF) $(WEB_PAGE)
docs-figures: qemu-test $(FIGURE_DEPS)
	tests/static/docs_figures.sh --measure --update

-include $(shell find build -name '*.d' 2>/dev/null)

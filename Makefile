# Makefile: every entry point of the project.
#   make          the host toy, build/host/ballspring
#   make test     from clean: unit tests (ASan + UBSan), float and double
#                 smoke builds, the program's command line, firmware symbols,
#                 and the QEMU boards against the host (qemu-test)
#   make cross    the firmware for Cortex-M0, M3, M4F and RISC-V, with sizes
#   make qemu-test  the demo on the four emulated boards, bit for bit
#   make fuzz     the libFuzzer harnesses, FUZZ_SECONDS (60) each
#   make docs     screenshots of every body type into docs/ from headless runs
#   make stability  the stability maps and charts in docs/, CSVs in build/stability/

CC      ?= gcc
CSTD     = -std=c11 -Wall -Wextra -Werror -Wshadow -Wstrict-prototypes
OPT      = -O2 -g
SAN      = -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
# -fno-math-errno lets __builtin_sqrt become an instruction in the float builds.
FLOATOPT = -fno-math-errno -ffp-contract=off

FW_SRC   = firmware/q16.c firmware/world.c firmware/scene.c firmware/ragdoll.c \
           firmware/game.c firmware/render.c firmware/font.c
HOST_SRC = host/hal_host.c host/png.c host/script.c host/cli.c hal/crc32.c
# The labs: charts and the three-scalar measurements (make bench, accuracy).
LAB_SRC  = host/svg.c host/lab_charts.c
# The stability experiments' kernels (make stability), in the unit tests too.
STAB_SRC = host/stability_kernels.c
HDRS     = $(wildcard firmware/*.h hal/*.h host/*.h tests/*.h)
TEST_SRC = tests/test_main.c tests/test_run.c tests/test_files.c tests/test_q16.c tests/test_physics.c \
           tests/test_ragdoll.c tests/test_game.c tests/test_host.c tests/test_svg.c \
           tests/test_lab_charts.c tests/test_lab.c tests/test_stability.c
# The lab's three physics builds, sanitized, for tests/test_lab.c (rules below).
LAB_TEST_OBJ = build/test/lab-q16.o build/test/lab-float.o build/test/lab-double.o

BIN = build/host/ballspring

.PHONY: all test unit docs clean cross qemu-test bench-target fuzz bench accuracy charts stress stability
# Objects made through pattern rules are kept (and their .su files with them).
.SECONDARY:
all: $(BIN)

$(BIN): $(FW_SRC) $(HOST_SRC) host/main.c host/term.c $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(OPT) $(FLOATOPT) -o $@ $(FW_SRC) $(HOST_SRC) host/main.c host/term.c

# The unit tests and the program under test, both with the sanitizers on.
build/test/unit: $(FW_SRC) $(HOST_SRC) $(LAB_SRC) $(STAB_SRC) $(TEST_SRC) $(LAB_TEST_OBJ) $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(OPT) $(SAN) $(FLOATOPT) -o $@ $(FW_SRC) $(HOST_SRC) $(LAB_SRC) $(STAB_SRC) $(TEST_SRC) \
	    $(LAB_TEST_OBJ) -lm

build/test/ballspring: $(FW_SRC) $(HOST_SRC) host/main.c host/term.c $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(OPT) $(SAN) $(FLOATOPT) -o $@ $(FW_SRC) $(HOST_SRC) host/main.c host/term.c

# The same physics source as float and as double (issue: one source, three scalars).
# And the exact link solve, which the fast one replaces (config.h).
SMOKE_SRC = tests/test_smoke.c tests/test_run.c tests/test_physics.c host/hal_host.c host/png.c
build/test/smoke_float: SMOKE_DEF = -DSCALAR=SCALAR_FLOAT
build/test/smoke_double: SMOKE_DEF = -DSCALAR=SCALAR_DOUBLE
build/test/smoke_exact: SMOKE_DEF = -DSIM_LINK_SOLVE=LINK_EXACT
build/test/smoke_%: $(FW_SRC) $(SMOKE_SRC) $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(OPT) $(SAN) $(FLOATOPT) $(SMOKE_DEF) -o $@ $(FW_SRC) $(SMOKE_SRC) -lm

# Firmware objects compiled on their own, freestanding, for the symbol check.
FREE_OBJ = $(patsubst firmware/%.c,build/free/%.o,$(FW_SRC))
build/free/%.o: firmware/%.c $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) -O2 -ffreestanding -c -o $@ $<

TEST_BINS = build/test/unit build/test/ballspring build/test/smoke_float build/test/smoke_double \
            build/test/smoke_exact

test:
	rm -rf build/test build/free build/cross
	$(MAKE) --no-print-directory $(TEST_BINS) $(FUZZ_BINS) $(STRESS_BINS) $(FREE_OBJ) $(CROSS_ELF)
	tests/run.sh "$(DEMO_FRAMES)" "$(DEMO_CRC_EVERY)" $(CROSS_PORTS)

# One picture per body type, each from a headless run at the frame named
# here (just after the bodies land, springs squashed); and the help overlay.
DOC_SHOTS = chain2:64 chain3:64 chain4:70 wheel4:64 wheel5:64 wheel6:64 ragdoll:200
build/docs:
	mkdir -p $@

docs: $(BIN) | build/docs
	@set -e; for shot in $(DOC_SHOTS); do \
	    scene=$${shot%%:*}; frame=$${shot##*:}; \
	    $(BIN) --headless --frames $$frame --scene $$scene --screenshot-at $$frame --out build/docs; \
	    mv build/docs/frame-$$(printf %06d $$frame).png docs/$$scene.png; \
	    echo "docs/$$scene.png"; \
	done
	@$(BIN) --headless --frames 30 --scene wheel5 --script 1:help --screenshot-at 30 --out build/docs
	@mv build/docs/frame-000030.png docs/help.png && echo docs/help.png

clean:
	rm -rf build

# ---------------------------------------------------------------- cross ----
# One firmware image per core: the same firmware/ sources, the shared board
# code (hal/qemu: the demo loop, frame CRCs, semihosting output), and the
# port's startup code and linker script. No C library: -nostdlib, libgcc
# for what the core lacks (division on M0, 64-bit division everywhere).
CROSS_PORTS = cortex-m0 cortex-m3 cortex-m4 riscv32
DEMO_FRAMES = 1800
DEMO_CRC_EVERY = 180
XFLAGS = -std=c11 -Wall -Wextra -Werror -Os -g -ffreestanding -nostdlib \
         -ffunction-sections -fdata-sections -fstack-usage \
         -DDEMO_FRAMES=$(DEMO_FRAMES) -DDEMO_CRC_EVERY=$(DEMO_CRC_EVERY) -Ibuild/cross

cortex-m0_CC = arm-none-eabi-gcc
cortex-m0_ARCH = -mcpu=cortex-m0 -mthumb -mfloat-abi=soft
cortex-m0_SRC = hal/cortex-m/startup.c hal/cortex-m0/board.c
cortex-m0_QEMU = qemu-system-arm -M microbit
cortex-m3_CC = arm-none-eabi-gcc
cortex-m3_ARCH = -mcpu=cortex-m3 -mthumb -mfloat-abi=soft
cortex-m3_SRC = hal/cortex-m/startup.c hal/cortex-m3/board.c
cortex-m3_QEMU = qemu-system-arm -M mps2-an385
cortex-m4_CC = arm-none-eabi-gcc
cortex-m4_ARCH = -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard
cortex-m4_SRC = hal/cortex-m/startup.c hal/cortex-m4/board.c
cortex-m4_QEMU = qemu-system-arm -M mps2-an386
riscv32_CC = riscv64-unknown-elf-gcc
riscv32_ARCH = -march=rv32imac -mabi=ilp32 -mcmodel=medany
riscv32_SRC = hal/riscv32/start.S hal/riscv32/startup.c
riscv32_QEMU = qemu-system-riscv32 -M virt -bios none

build/cross/demo_script.h: tests/demo.script hal/qemu/script2c.awk
	@mkdir -p $(dir $@)
	awk -f hal/qemu/script2c.awk $< > $@.tmp && mv $@.tmp $@

# Compiled object by object in a folder per image, so each .su file (stack
# use per function) stays beside its object. VARIANT(dir, port, flags):
# the objects of build/cross/dir for a port, with extra compiler flags.
define VARIANT
$(1)_OBJ = $$(patsubst %,build/cross/$(1)/%.o,$$(basename $$(FW_SRC) hal/qemu/mem.c hal/qemu/semihost.c hal/qemu/sqrtf.c hal/crc32.c $$($(2)_SRC)))
build/cross/$(1)/%.o: %.c $$(HDRS) build/cross/demo_script.h
	@mkdir -p $$(dir $$@)
	$$($(2)_CC) $$(XFLAGS) $$($(2)_ARCH) $(3) -c -o $$@ $$<
build/cross/$(1)/%.o: %.S
	@mkdir -p $$(dir $$@)
	$$($(2)_CC) $$($(2)_ARCH) -c -o $$@ $$<
build/cross/$(1)/%.elf: build/cross/$(1)/hal/qemu/%.o $$($(1)_OBJ) hal/$(2)/link.ld
	$$($(2)_CC) $$($(2)_ARCH) -nostdlib -Wl,--gc-sections -Wl,-Map=$$(basename $$@).map \
	    -T hal/$(2)/link.ld -o $$@ $$< $$($(1)_OBJ) -lgcc
endef
$(foreach p,$(CROSS_PORTS),$(eval $(call VARIANT,$(p),$(p),)))
# The float build of the same physics, for the benchmark: soft float on the
# M0, the FPU on the M4F.
FLOAT_PORTS = cortex-m0 cortex-m4
$(foreach p,$(FLOAT_PORTS),$(eval $(call VARIANT,$(p)-float,$(p),-DSCALAR=SCALAR_FLOAT -fno-math-errno -ffp-contract=off)))

CROSS_ELF = $(foreach p,$(CROSS_PORTS),build/cross/$(p)/demo.elf)
BENCH_ELF = $(foreach p,$(CROSS_PORTS),build/cross/$(p)/bench.elf) \
            $(foreach p,$(FLOAT_PORTS),build/cross/$(p)-float/bench.elf)
cross: $(CROSS_ELF)
	@tests/sizes.sh $(CROSS_PORTS)

# Instructions per physics frame and per drawn frame on every core, and for
# the float build on M0 (soft float) and M4F (FPU): a table and a CSV.
bench-target: $(BENCH_ELF)
	tests/bench_target.sh build/bench/target.csv $(CROSS_PORTS) $(foreach p,$(FLOAT_PORTS),$(p)-float)

# The demo on every board against the host, bit for bit; then the budgets
# and the no-float checks (the stack peaks come from the QEMU runs).
qemu-test: $(CROSS_ELF) build/test/ballspring
	tests/qemu_test.sh build/test/ballspring $(DEMO_FRAMES) $(DEMO_CRC_EVERY) $(CROSS_PORTS)
	tests/cross_checks.sh $(CROSS_PORTS)
	@tests/sizes.sh $(CROSS_PORTS)

# ----------------------------------------------------------------- fuzz ----
# libFuzzer harnesses (clang): the script parser, the command-line parser,
# and the core fed arbitrary button streams (tests/fuzz_*.c). make test runs
# each for a few seconds (tests/run.sh); make fuzz for FUZZ_SECONDS each, in
# build/fuzz/corpus-NAME, seeded from tests/corpus/NAME and tests/crashes/
# and kept between runs, so tests/ is never written.
FUZZ_CC ?= clang
FUZZ_SECONDS ?= 60
FUZZ_FLAGS = $(CSTD) -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
             -fno-omit-frame-pointer
FUZZ_BINS = build/fuzz/script build/fuzz/cli build/fuzz/core
build/fuzz/script: tests/fuzz_script.c host/script.c $(HDRS)
build/fuzz/cli: tests/fuzz_cli.c host/cli.c host/script.c $(HDRS)
build/fuzz/core: tests/fuzz_core.c $(FW_SRC) $(HDRS)
$(FUZZ_BINS):
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_FLAGS) -o $@ $(filter %.c,$^)

fuzz: $(FUZZ_BINS)
	tests/fuzz.sh $(FUZZ_SECONDS) build/fuzz

# ------------------------------------------------------------------ lab ----
# The physics in three scalars in one program: host/lab_variant.c and the
# physics it needs, compiled per scalar and combined (ld -r) into one object
# that keeps only its lab_api global, so the three link side by side.
# LABVAR(dir, scalar, flags): build/DIR/lab-SCALAR.o.
LAB_PHYS = firmware/q16.c firmware/world.c firmware/scene.c firmware/ragdoll.c host/lab_variant.c
define LABVAR
build/$(1)/lab-$(2).o: $$(LAB_PHYS) $$(HDRS)
	@mkdir -p build/$(1)/lab-$(2)
	set -e; for f in $$(LAB_PHYS); do \
	    $$(CC) $$(CSTD) $$(OPT) $(3) $$(FLOATOPT) -DSCALAR=SCALAR_$$(shell echo $(2) | tr a-z A-Z) \
	        -c -o build/$(1)/lab-$(2)/$$$$(basename $$$$f .c).o $$$$f; done
	ld -r -o $$@.tmp $$(patsubst %.c,build/$(1)/lab-$(2)/%.o,$$(notdir $$(LAB_PHYS)))
	objcopy --keep-global-symbol=lab_api_$(2) $$@.tmp $$@ && rm $$@.tmp
endef
LAB_SCALARS = q16 float double
$(foreach s,$(LAB_SCALARS),$(eval $(call LABVAR,lab,$(s),)))
$(foreach s,$(LAB_SCALARS),$(eval $(call LABVAR,test,$(s),$(SAN))))
LAB_OBJ = $(foreach s,$(LAB_SCALARS),build/lab/lab-$(s).o)
LAB = build/lab/lab
$(LAB): host/lab.c $(LAB_SRC) $(LAB_OBJ) $(HDRS)
	$(CC) $(CSTD) $(OPT) $(FLOATOPT) -o $@ host/lab.c $(LAB_SRC) $(LAB_OBJ) -lm

# Host time per physics frame, every scene and scalar (build/bench/host.csv).
bench: $(LAB)
	$(LAB) bench
# Deviation, constraints, energy, creep, free fall, the sweep (build/accuracy/).
accuracy: $(LAB)
	$(LAB) accuracy
# The charts in docs/ from the CSVs of bench and accuracy (and bench-target's
# build/bench/target.csv when it is there).
charts: $(LAB)
	@[ -f build/bench/host.csv ] || $(LAB) bench
	@[ -f build/accuracy/sweep.csv ] || $(LAB) accuracy
	$(LAB) charts

# ------------------------------------------------------------ stability ----
# Where each integrator, relaxation and Q16.16 itself break (issue 5): the
# kernels (host/stability_kernels.c) in Q16.16 and float, the toy's limits
# through the lab's three physics builds; maps and charts in docs/, each
# part's CSV in build/stability/ and beside them in docs/.
STABILITY = build/lab/stability
$(STABILITY): host/stability.c $(STAB_SRC) host/svg.c firmware/q16.c $(LAB_OBJ) $(HDRS)
	$(CC) $(CSTD) $(OPT) $(FLOATOPT) -o $@ host/stability.c $(STAB_SRC) host/svg.c firmware/q16.c $(LAB_OBJ) -lm
stability: $(STABILITY)
	$(STABILITY)

# --------------------------------------------------------------- stress ----
# Seeded random button sequences through game_step, every frame checked
# against the core's invariants (tests/stress.c), as Q16.16, float and
# double, under ASan and UBSan. make test runs a bounded number of them
# (tests/run.sh); make stress the long run, STRESS_SEQUENCES of
# STRESS_FRAMES frames on each build, printing what it covered.
STRESS_SEQUENCES ?= 5000
STRESS_FRAMES ?= 2000
STRESS_BINS = build/test/stress build/test/stress_float build/test/stress_double
build/test/stress_float: STRESS_DEF = -DSCALAR=SCALAR_FLOAT
build/test/stress_double: STRESS_DEF = -DSCALAR=SCALAR_DOUBLE
$(STRESS_BINS): tests/stress.c $(FW_SRC) $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(OPT) $(SAN) $(FLOATOPT) $(STRESS_DEF) -o $@ tests/stress.c $(FW_SRC) -lm

stress: $(STRESS_BINS)
	tests/stress.sh $(STRESS_SEQUENCES) $(STRESS_SEQUENCES) $(STRESS_FRAMES)
include hal/stellaris/board.mk

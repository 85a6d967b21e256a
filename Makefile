# Makefile: every entry point of the project.
#   make          the host toy, build/host/ballspring
#   make test     from clean: unit tests (ASan + UBSan), float and double
#                 smoke builds, the program's command line, firmware symbols
#   make docs     screenshots of every body type into docs/ from headless runs

CC      ?= gcc
CSTD     = -std=c11 -Wall -Wextra -Werror -Wshadow -Wstrict-prototypes
OPT      = -O2 -g
SAN      = -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
# -fno-math-errno lets __builtin_sqrt become an instruction in the float builds.
FLOATOPT = -fno-math-errno -ffp-contract=off

FW_SRC   = firmware/q16.c firmware/world.c firmware/scene.c firmware/ragdoll.c \
           firmware/game.c firmware/render.c firmware/font.c
HOST_SRC = host/hal_host.c host/png.c host/script.c host/cli.c
HDRS     = $(wildcard firmware/*.h hal/*.h host/*.h tests/*.h)
TEST_SRC = tests/test_main.c tests/test_run.c tests/test_q16.c tests/test_physics.c \
           tests/test_ragdoll.c tests/test_game.c tests/test_host.c

BIN = build/host/ballspring

.PHONY: all test unit docs clean
all: $(BIN)

$(BIN): $(FW_SRC) $(HOST_SRC) host/main.c host/term.c $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(OPT) $(FLOATOPT) -o $@ $(FW_SRC) $(HOST_SRC) host/main.c host/term.c

# The unit tests and the program under test, both with the sanitizers on.
build/test/unit: $(FW_SRC) $(HOST_SRC) $(TEST_SRC) $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(OPT) $(SAN) $(FLOATOPT) -o $@ $(FW_SRC) $(HOST_SRC) $(TEST_SRC) -lm

build/test/ballspring: $(FW_SRC) $(HOST_SRC) host/main.c host/term.c $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(OPT) $(SAN) $(FLOATOPT) -o $@ $(FW_SRC) $(HOST_SRC) host/main.c host/term.c

# The same physics source as float and as double (issue: one source, three scalars).
SMOKE_SRC = tests/test_smoke.c tests/test_run.c tests/test_physics.c host/hal_host.c host/png.c
build/test/smoke_float: SCALAR_DEF = SCALAR_FLOAT
build/test/smoke_double: SCALAR_DEF = SCALAR_DOUBLE
build/test/smoke_%: $(FW_SRC) $(SMOKE_SRC) $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) $(OPT) $(SAN) $(FLOATOPT) -DSCALAR=$(SCALAR_DEF) -o $@ $(FW_SRC) $(SMOKE_SRC) -lm

# Firmware objects compiled on their own, freestanding, for the symbol check.
FREE_OBJ = $(patsubst firmware/%.c,build/free/%.o,$(FW_SRC))
build/free/%.o: firmware/%.c $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CSTD) -O2 -ffreestanding -c -o $@ $<

TEST_BINS = build/test/unit build/test/ballspring build/test/smoke_float build/test/smoke_double

test:
	rm -rf build/test build/free
	$(MAKE) --no-print-directory $(TEST_BINS) $(FREE_OBJ)
	tests/run.sh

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

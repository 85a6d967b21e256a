# web.mk: the browser port: the firmware as WebAssembly (clang and wasm-ld,
# no C library), inlined with hal/web/hal.js into one page, and its test.
#   make web       build/web/index.html, one file that runs from file://
#   make web-test  headless Chromium against the host, bit for bit
#   make web-bench physics and drawing per frame, page against host; live fps
#   make web-shot  docs/web.png, the live page in headless Chromium

WASM_CC ?= clang
WASM_LD ?= wasm-ld
# Bulk memory turns the compiler's struct copies and clears into
# memory.copy and memory.fill, so the module needs no memcpy or memset.
WASM_FLAGS = --target=wasm32 -O2 -ffreestanding -nostdlib -mbulk-memory
WEB_SRC = $(FW_SRC) hal/web/web.c
$(eval $(call CONFIG,wasm,$$(WASM_CC),$$(WASM_FLAGS)))
WEB_OBJ = $(call obj,wasm,$(WEB_SRC))
WEB_PAGE = build/web/index.html
# What make test needs built for tests/web_test.sh.
WEB_TEST_DEPS = $(WEB_PAGE)

.PHONY: web web-test web-bench web-shot
web: $(WEB_PAGE)

# Only the names web.c exports (export_name) leave the module.
build/web/core.wasm: $(WEB_OBJ)
	@mkdir -p $(@D)
	$(WASM_LD) --no-entry --strip-all --gc-sections -o $@ $(WEB_OBJ)

$(WEB_PAGE): hal/web/index.html build/web/core.wasm hal/web/hal.js tests/demo.script hal/web/page.sh
	hal/web/page.sh hal/web/index.html build/web/core.wasm hal/web/hal.js tests/demo.script $@

web-test: $(WEB_PAGE) $(BIN)
	tests/web_test.sh $(WEB_PAGE) $(BIN)

web-bench: $(WEB_PAGE) $(BIN)
	tests/web_test.sh --bench $(WEB_PAGE) $(BIN)

web-shot: $(WEB_PAGE)
	tests/web_test.sh --shot $(WEB_PAGE) docs/web.png

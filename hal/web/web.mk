# web.mk: the browser port: the firmware as WebAssembly (clang and wasm-ld,
# no C library), inlined with hal/web/hal.js into one page, and its test.
#   make web       build/web/index.html, one file that runs from file://
#   make web-test  headless Chromium against the host, bit for bit
#   make web-bench physics and drawing per frame, page against host; live fps
#   make web-shot  docs/web.png and docs/compare.png, the live page and the
#                  compare page in headless Chromium

WASM_CC ?= clang
WASM_LD ?= wasm-ld
# Bulk memory turns the compiler's struct copies and clears into
# memory.copy and memory.fill, so the module needs no memcpy or memset.
WASM_FLAGS = --target=wasm32 -O2 -ffreestanding -nostdlib -mbulk-memory
# The module carries the core in three scalars (hal/core_api.h), for the
# compare page. wasm has no objcopy that hides an object's names as the
# host's cores are hidden (llvm-objcopy does only sections for wasm), so
# the float and double builds are compiled with every global name of the
# core prefixed instead: a header of #defines made from the Q16.16 build's
# own symbol list, so that a name added to the firmware is renamed too (and
# one the list missed would fail the link as a duplicate, never mix cores).
WEB_SRC = $(FW_SRC) hal/core_api.c hal/web/web.c
WEB_FLOAT_FLAGS = -fno-math-errno -ffp-contract=off
$(eval $(call CONFIG,wasm,$$(WASM_CC),$$(WASM_FLAGS)))
$(eval $(call CONFIG,wasm-float,$$(WASM_CC),$$(WASM_FLAGS) $$(WEB_FLOAT_FLAGS) -DSCALAR=SCALAR_FLOAT -include build/web/names-float.h))
$(eval $(call CONFIG,wasm-double,$$(WASM_CC),$$(WASM_FLAGS) $$(WEB_FLOAT_FLAGS) -DSCALAR=SCALAR_DOUBLE -include build/web/names-double.h))
WEB_Q16_OBJ = $(call obj,wasm,$(FW_SRC))
WEB_OBJ = $(call obj,wasm,$(WEB_SRC)) $(call obj,wasm-float,$(CORE_SRC)) $(call obj,wasm-double,$(CORE_SRC))
# names-SCALAR.h: "#define name SCALAR_name" for each global the core defines.
build/web/names-%.h: $(WEB_Q16_OBJ)
	@mkdir -p $(@D)
	llvm-nm --defined-only --extern-only --format=just-symbols $(WEB_Q16_OBJ) | \
	    awk 'NF == 1 && $$1 !~ /:$$/ { print "#define " $$1 " $*_" $$1 }' | sort -u > $@.tmp && mv $@.tmp $@
$(call obj,wasm-float,$(CORE_SRC)): build/web/names-float.h
$(call obj,wasm-double,$(CORE_SRC)): build/web/names-double.h
WEB_PAGE = build/web/index.html
# What make test needs built for tests/web/web_test.sh.
WEB_TEST_DEPS = $(WEB_PAGE)

.PHONY: web web-test web-bench web-shot
web: $(WEB_PAGE)

# Only the names web.c exports (export_name) leave the module.
build/web/core.wasm: $(WEB_OBJ)
	@mkdir -p $(@D)
	$(WASM_LD) --no-entry --strip-all --gc-sections -o $@ $(WEB_OBJ)

$(WEB_PAGE): hal/web/index.html build/web/core.wasm hal/web/hal.js hal/web/compare.js tests/demo.script hal/web/page.sh
	hal/web/page.sh hal/web/index.html build/web/core.wasm hal/web/hal.js hal/web/compare.js tests/demo.script $@

web-test: $(WEB_PAGE) $(BIN)
	tests/web/web_test.sh $(WEB_PAGE) $(BIN)

web-bench: $(WEB_PAGE) $(BIN)
	tests/web/web_test.sh --bench $(WEB_PAGE) $(BIN)

web-shot: $(WEB_PAGE)
	tests/web/web_test.sh --shot $(WEB_PAGE) docs/web.png
	tests/web/web_test.sh --shot $(WEB_PAGE) docs/compare.png '?compare&scene=ragdoll'

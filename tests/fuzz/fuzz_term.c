/* fuzz_term.c: libFuzzer harness for the terminal's input decoder
 * (term_parse in host/term.c), the bytes a user types or pastes into the
 * live toy. The input is cut into reads at the places its first byte names
 * (so that sequences arrive cut in half, as reads deliver them), then read
 * with a final byte that ends any sequence left cut off (so that no input
 * leaves state for the next), and once with nothing (a release held back). Every read must
 * give only the buttons a key has, and a mouse report only at a cell on
 * the screen (0-based, held below the decoder's bound). */
#include "../../host/term.h"

#include <stdio.h>
#include <stdlib.h>

#define CHECK(cond, ...)                                                       \
    do {                                                                       \
        if (!(cond)) {                                                         \
            fprintf(stderr, "fuzz_term: " __VA_ARGS__);                        \
            fputc('\n', stderr);                                               \
            abort();                                                           \
        }                                                                      \
    } while (0)

#define KEYS ((1u << BUTTON_COUNT) - 1u)

static void check(term_input in)
{
    CHECK((in.buttons & ~(uint32_t)KEYS) == 0, "buttons %#x", (unsigned)in.buttons);
    if (in.mouse) {
        CHECK(in.col >= 0 && in.row >= 0 && in.col <= 1000000 && in.row <= 1000000, "mouse at %d, %d", in.col,
              in.row);
        CHECK(in.down == 0 || in.down == 1, "down %d", in.down);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    size_t at = 1, step;
    if (size == 0) return 0;
    /* The first byte: reads of 1 to 16 bytes, in turn. */
    step = (size_t)(data[0] & 15) + 1;
    while (at < size) {
        size_t n = size - at < step ? size - at : step;
        check(term_parse(data + at, (int)n));
        at += n;
        step = step % 16 + 1;
    }
    check(term_parse((const unsigned char *)"Z", 1));
    check(term_parse(data, 0)); /* a held-back release comes here */
    return 0;
}

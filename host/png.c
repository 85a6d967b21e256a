/* png.c: encodes RGB565 frames as 8-bit RGB PNG files, zlib stream included.
 * DEFLATE is fixed-Huffman with greedy LZ77: simple, and flat colours shrink well. */
#include "png.h"
#include "outfile.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#define PNG_MAX_DIM 8192

/* DEFLATE limits: distances reach back at most 32 KB, matches are 3..258. */
#define WIN_SIZE  32768u
#define WIN_MASK  (WIN_SIZE - 1u)
#define MIN_MATCH 3u
#define MAX_MATCH 258u

/* 2^15 hash heads keep collisions rare for 32 KB windows; the chain limit
 * bounds the time spent on noisy images, where matches are rare anyway. */
#define HASH_BITS 15
#define HASH_SIZE (1u << HASH_BITS)
#define MAX_CHAIN 64u

/* The zlib stream is cut into IDAT chunks of this size, so the compressed
 * output never needs a buffer of its own. */
#define IDAT_MAX 65536u

enum { ENC_OK = 0, ENC_IO = -1, ENC_NOMEM = -2, ENC_ARG = -3 };

struct enc {
    FILE *f;
    int failed;      /* sticky, so the bit writer needs no error plumbing */
    int saved_errno; /* errno of the first failed write, for the message */
    uint32_t crctab[256];
    uint64_t bitbuf; /* DEFLATE packs bits LSB first */
    unsigned bitcnt;
    size_t idat_len;
    uint8_t idat[IDAT_MAX];
    int32_t head[HASH_SIZE]; /* newest position per 3-byte hash, or -1 */
    int32_t prev[WIN_SIZE];  /* older position with the same hash, by pos mod 32 KB */
};

/* ---- checksums ---- */

/* The table lives in the encoder context rather than a static so that
 * concurrent encoders never race on a lazily built global. */
static void crc_init(uint32_t t[256])
{
    uint32_t n;
    int k;
    for (n = 0; n < 256; n++) {
        uint32_t c = n;
        for (k = 0; k < 8; k++)
            c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        t[n] = c;
    }
}

static uint32_t crc_update(const uint32_t t[256], uint32_t crc, const uint8_t *p, size_t n)
{
    for (; n > 0; n--)
        crc = t[(crc ^ *p++) & 0xFFu] ^ (crc >> 8);
    return crc;
}

static uint32_t adler32(const uint8_t *p, size_t n)
{
    uint32_t a = 1, b = 0;
    while (n > 0) {
        /* 5552 is the largest run for which b cannot overflow 32 bits
         * before the modulo, so the division happens once per block. */
        size_t k = n < 5552 ? n : 5552;
        n -= k;
        for (; k > 0; k--) {
            a += *p++;
            b += a;
        }
        a %= 65521u;
        b %= 65521u;
    }
    return (b << 16) | a;
}

/* ---- output ---- */

static void put_be32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}

static void write_raw(struct enc *e, const void *p, size_t n)
{
    if (e->failed || n == 0)
        return;
    errno = 0;
    if (fwrite(p, 1, n, e->f) != n) {
        e->failed = 1;
        /* Not every stdio sets errno on a short write; EIO beats "Success". */
        e->saved_errno = errno ? errno : EIO;
    }
}

static void put_chunk(struct enc *e, const char type[4], const uint8_t *data, size_t len)
{
    uint8_t hdr[8], tail[4];
    uint32_t crc;
    put_be32(hdr, (uint32_t)len);
    memcpy(hdr + 4, type, 4);
    /* The CRC covers the type and the data but not the length. */
    crc = crc_update(e->crctab, 0xFFFFFFFFu, hdr + 4, 4);
    crc = crc_update(e->crctab, crc, data, len) ^ 0xFFFFFFFFu;
    put_be32(tail, crc);
    write_raw(e, hdr, sizeof hdr);
    write_raw(e, data, len);
    write_raw(e, tail, sizeof tail);
}

static void zbyte(struct enc *e, uint8_t b)
{
    e->idat[e->idat_len++] = b;
    if (e->idat_len == IDAT_MAX) {
        put_chunk(e, "IDAT", e->idat, e->idat_len);
        e->idat_len = 0;
    }
}

/* n <= 16 per call; bitcnt stays below 8 between calls, so 64 bits suffice. */
static void put_bits(struct enc *e, uint32_t val, unsigned n)
{
    e->bitbuf |= (uint64_t)val << e->bitcnt;
    e->bitcnt += n;
    while (e->bitcnt >= 8) {
        zbyte(e, (uint8_t)e->bitbuf);
        e->bitbuf >>= 8;
        e->bitcnt -= 8;
    }
}

static void align_byte(struct enc *e)
{
    if (e->bitcnt > 0)
        put_bits(e, 0, 8 - e->bitcnt);
}

/* ---- DEFLATE, fixed Huffman (RFC 1951 section 3.2.6) ---- */

/* Huffman codes are defined MSB first but the bit stream is LSB first. */
static uint32_t bit_reverse(uint32_t code, unsigned len)
{
    uint32_t r = 0;
    for (; len > 0; len--) {
        r = (r << 1) | (code & 1u);
        code >>= 1;
    }
    return r;
}

static void put_litlen(struct enc *e, unsigned sym)
{
    uint32_t code;
    unsigned len;
    if (sym < 144) {
        code = 0x30u + sym;
        len = 8;
    } else if (sym < 256) {
        code = 0x190u + (sym - 144);
        len = 9;
    } else if (sym < 280) {
        code = sym - 256;
        len = 7;
    } else {
        code = 0xC0u + (sym - 280);
        len = 8;
    }
    put_bits(e, bit_reverse(code, len), len);
}

static const uint16_t len_base[29] = {
    3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31,
    35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
static const uint8_t len_extra[29] = {
    0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2,
    3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
static const uint16_t dist_base[30] = {
    1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129,
    193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097,
    6145, 8193, 12289, 16385, 24577};
static const uint8_t dist_extra[30] = {
    0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6,
    6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

static void put_match(struct enc *e, unsigned len, unsigned dist)
{
    unsigned i = 28, j = 29;
    while (len_base[i] > len)
        i--;
    put_litlen(e, 257 + i);
    put_bits(e, len - len_base[i], len_extra[i]);

    while (dist_base[j] > dist)
        j--;
    put_bits(e, bit_reverse(j, 5), 5); /* fixed distance codes are 5 bits */
    put_bits(e, dist - dist_base[j], dist_extra[j]);
}

static uint32_t hash3(const uint8_t *p)
{
    uint32_t v = ((uint32_t)p[0] << 16) | ((uint32_t)p[1] << 8) | p[2];
    /* Multiplicative hashing (wrapping mod 2^32 on purpose) spreads the
     * input into the top bits, which are the ones kept. */
    return (v * 2654435761u) >> (32 - HASH_BITS);
}

static void insert(struct enc *e, const uint8_t *data, size_t pos)
{
    uint32_t h = hash3(data + pos);
    e->prev[pos & WIN_MASK] = e->head[h];
    e->head[h] = (int32_t)pos;
}

static void deflate_fixed(struct enc *e, const uint8_t *data, size_t n)
{
    size_t k, p, i = 0;
    for (k = 0; k < HASH_SIZE; k++)
        e->head[k] = -1;
    /* prev[] needs no init: a slot is only read after its position was inserted. */

    put_bits(e, 1, 1); /* BFINAL: one block holds everything */
    put_bits(e, 1, 2); /* BTYPE 01: fixed Huffman */

    while (i < n) {
        size_t best_len = 0, best_dist = 0;
        if (n - i >= MIN_MATCH) {
            size_t maxlen = n - i < MAX_MATCH ? n - i : MAX_MATCH;
            int32_t cand = e->head[hash3(data + i)];
            unsigned chain = MAX_CHAIN;
            for (; cand >= 0 && chain > 0; chain--) {
                size_t dist = i - (size_t)cand;
                const uint8_t *a = data + cand, *b = data + i;
                int32_t next;
                /* Checking the distance before reading prev[] also matters
                 * for correctness: slots further back than the window have
                 * been reused by newer positions. */
                if (dist > WIN_SIZE)
                    break;
                /* A candidate can only win if it also matches at best_len. */
                if (a[best_len] == b[best_len]) {
                    size_t l = 0;
                    while (l < maxlen && a[l] == b[l])
                        l++;
                    if (l > best_len) {
                        best_len = l;
                        best_dist = dist;
                        if (l == maxlen)
                            break;
                    }
                }
                next = e->prev[(size_t)cand & WIN_MASK];
                if (next >= cand)
                    break; /* chains only go backwards; never loop */
                cand = next;
            }
            insert(e, data, i);
        }
        if (best_len >= MIN_MATCH) {
            put_match(e, (unsigned)best_len, (unsigned)best_dist);
            /* Index the covered bytes too, or later runs would miss them. */
            for (p = i + 1; p < i + best_len && n - p >= MIN_MATCH; p++)
                insert(e, data, p);
            i += best_len;
        } else {
            put_litlen(e, data[i]);
            i++;
        }
    }
    put_litlen(e, 256); /* end of block */
}

/* ---- PNG ---- */

/* Expands RGB565 to RGB888 (or takes a grey byte into every channel, when
 * grey is given instead) and applies filter 1 (Sub) to every row: the
 * left-neighbour difference turns flat runs into zeros that LZ77 eats. */
static void filter_image(uint8_t *out, const uint16_t *px, const uint8_t *grey, int w, int h)
{
    size_t stride = 1 + 3 * (size_t)w;
    int x, y;
    for (y = 0; y < h; y++) {
        uint8_t *row = out + (size_t)y * stride;
        const uint16_t *src = px ? px + (size_t)y * (size_t)w : NULL;
        uint8_t pr = 0, pg = 0, pb = 0; /* Sub treats the pixel left of x=0 as 0 */
        row[0] = 1;
        for (x = 0; x < w; x++) {
            unsigned v = src ? src[x] : 0;
            unsigned r5 = v >> 11, g6 = (v >> 5) & 0x3Fu, b5 = v & 0x1Fu;
            /* Bit replication maps full scale to 255 and 0 to 0 exactly. */
            uint8_t r = (uint8_t)((r5 << 3) | (r5 >> 2));
            uint8_t g = (uint8_t)((g6 << 2) | (g6 >> 4));
            uint8_t b = (uint8_t)((b5 << 3) | (b5 >> 2));
            uint8_t *o;
            if (grey) r = g = b = grey[(size_t)y * (size_t)w + (size_t)x];
            o = row + 1 + 3 * (size_t)x;
            o[0] = (uint8_t)(r - pr);
            o[1] = (uint8_t)(g - pg);
            o[2] = (uint8_t)(b - pb);
            pr = r;
            pg = g;
            pb = b;
        }
    }
}

static int dims_ok(int w, int h)
{
    return w > 0 && h > 0 && w <= PNG_MAX_DIM && h <= PNG_MAX_DIM;
}

static int encode(FILE *f, const uint16_t *px, const uint8_t *grey, int w, int h, int *err_no)
{
    static const uint8_t sig[8] = {137, 'P', 'N', 'G', '\r', '\n', 26, '\n'};
    uint8_t ihdr[13];
    uint32_t ad;
    int rc;
    size_t n;
    uint8_t *img;
    struct enc *e;
    *err_no = 0;
    if (!f || !(px || grey) || !dims_ok(w, h))
        return ENC_ARG;

    /* At most 8192 * 24577 bytes, which fits even a 32-bit size_t. */
    n = (1 + 3 * (size_t)w) * (size_t)h;
    img = malloc(n);
    e = malloc(sizeof *e);
    if (!img || !e) {
        free(img);
        free(e);
        return ENC_NOMEM;
    }
    e->f = f;
    e->failed = 0;
    e->saved_errno = 0;
    e->bitbuf = 0;
    e->bitcnt = 0;
    e->idat_len = 0;
    crc_init(e->crctab);

    filter_image(img, px, grey, w, h);

    write_raw(e, sig, sizeof sig);

    put_be32(ihdr, (uint32_t)w);
    put_be32(ihdr + 4, (uint32_t)h);
    ihdr[8] = 8;  /* bits per channel */
    ihdr[9] = 2;  /* colour type: truecolour RGB */
    ihdr[10] = 0; /* compression: deflate */
    ihdr[11] = 0; /* filter method: adaptive (per-row type byte) */
    ihdr[12] = 0; /* no interlace */
    put_chunk(e, "IHDR", ihdr, sizeof ihdr);

    /* zlib header: deflate with a 32 KB window, no dictionary; 0x7801 is a
     * multiple of 31 as the FCHECK bits require. */
    zbyte(e, 0x78);
    zbyte(e, 0x01);
    deflate_fixed(e, img, n);
    align_byte(e);
    ad = adler32(img, n);
    zbyte(e, (uint8_t)(ad >> 24));
    zbyte(e, (uint8_t)(ad >> 16));
    zbyte(e, (uint8_t)(ad >> 8));
    zbyte(e, (uint8_t)ad);
    if (e->idat_len > 0)
        put_chunk(e, "IDAT", e->idat, e->idat_len);
    put_chunk(e, "IEND", NULL, 0);

    /* Buffered data may only fail to reach the file here (e.g. ENOSPC). */
    if (!e->failed) {
        errno = 0;
        if (fflush(f) != 0 || ferror(f)) {
            e->failed = 1;
            e->saved_errno = errno ? errno : EIO;
        }
    }

    rc = e->failed ? ENC_IO : ENC_OK;
    *err_no = e->saved_errno;
    free(e);
    free(img);
    return rc;
}

int png_write_stream(FILE *f, const uint16_t *rgb565, int w, int h)
{
    int err_no;
    return encode(f, rgb565, NULL, w, h, &err_no) == ENC_OK ? 0 : -1;
}

static void set_err(char *err, size_t errlen, const char *path, const char *why)
{
    if (err && errlen > 0)
        snprintf(err, errlen, "cannot write %s: %s", path, why);
}

static int write_file(const char *path, const uint16_t *rgb565, const uint8_t *grey, int w, int h,
                      char *err, size_t errlen)
{
    outfile o;
    char why[200];
    int err_no, rc;
    if (err && errlen > 0)
        err[0] = '\0';
    if (!path || !*path) {
        set_err(err, errlen, "(no path)", "empty file name");
        return -1;
    }
    if (!dims_ok(w, h)) {
        if (err && errlen > 0)
            snprintf(err, errlen, "cannot write %s: image size %dx%d is outside 1..%d",
                     path, w, h, PNG_MAX_DIM);
        return -1;
    }
    if (!rgb565 && !grey) {
        set_err(err, errlen, path, "no pixel data");
        return -1;
    }

    /* Through outfile.h: a regular file is written beside the target and
     * renamed over it, so readers of path only ever see a complete image. */
    if (outfile_open(&o, path, why, sizeof why) < 0) {
        set_err(err, errlen, path, why);
        return -1;
    }
    rc = encode(o.f, rgb565, grey, w, h, &err_no);
    if (rc != ENC_OK) {
        outfile_drop(&o);
        set_err(err, errlen, path, strerror(rc == ENC_NOMEM ? ENOMEM : err_no ? err_no : EIO));
        return -1;
    }
    if (outfile_close(&o, why, sizeof why) < 0) {
        set_err(err, errlen, path, why);
        return -1;
    }
    return 0;
}

int png_write(const char *path, const uint16_t *rgb565, int w, int h, char *err, size_t errlen)
{
    return write_file(path, rgb565, NULL, w, h, err, errlen);
}

int png_write_grey(const char *path, const uint8_t *grey, int w, int h, char *err, size_t errlen)
{
    return write_file(path, NULL, grey, w, h, err, errlen);
}

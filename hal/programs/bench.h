/* bench.h: the benchmark every QEMU board runs (bench_game.c), in timer
 * ticks with the calibration and the empty-measurement overhead that
 * tests/boards/bench_target.sh turns into instructions: the scalar operations of
 * the link solve, a physics frame (step and AI) in each scene, mean and
 * slowest, a whole frame drawn and only what changed each frame with the
 * pixels that flushes, and Woody held and swung. A board's bench program
 * (hal/programs/bench.c, or its port's own) hands it the display the
 * board draws on, and may add lines of its own after it. */
#ifndef BS_BENCH_H
#define BS_BENCH_H

#include <stdint.h>
#include "../../firmware/io.h"

/* Every line above, drawing on d, whose flush adds the pixels it is
 * handed to bench_flushed. */
void bench_game(const display *d);
extern uint32_t bench_flushed;
/* Ticks over `count` as instructions each, by bench_game's calibration. */
uint32_t bench_instructions(uint64_t ticks, uint32_t count);

/* Instead of bench_game, in an image built with PROFILE_SCENE: one scene's
 * frames drawn on d between two marks, for tests/boards/profile_target.sh
 * (profile.c). */
void profile_scene(const display *d);

#endif

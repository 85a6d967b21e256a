/* profile.c: where a board's instructions go while it draws one scene,
 * the benchmark's image built with PROFILE_SCENE (a scene's label, as
 * Wheel6) running this instead (bench.c). The scene runs as the benchmark
 * runs it, an impulse every 120 frames; after 60 frames, PROFILE_FRAMES
 * frames of physics and changed drawing run between two calls of
 * profile_mark, which tests/boards/profile_target.sh finds in QEMU's trace
 * of every block of instructions it runs, and counts what ran between
 * them by function. */
#include "bench.h"
#include "../board.h"
#include "../../firmware/game.h"
#include "../../firmware/scene.h"

#ifndef PROFILE_FRAMES
#define PROFILE_FRAMES 10
#endif
#define LABEL_OF(s) #s
#define LABEL(s) LABEL_OF(s)

static game g;

/* Where the counting starts and ends (its calls are not counted). */
__attribute__((noinline)) void profile_mark(int on);
void profile_mark(int on) { board_write(on ? "profile on\n" : "profile off\n"); }

static int same(const char *a, const char *b)
{
    while (*a && *a == *b) a++, b++;
    return *a == *b;
}

void profile_scene(const display *d)
{
    int s;
    uint32_t f;
    for (s = 0; s < SCENE_COUNT && !same(scene_label((scene_id)s), LABEL(PROFILE_SCENE)); s++) {}
    if (s == SCENE_COUNT) {
        board_write("profile: no scene " LABEL(PROFILE_SCENE) "\n");
        board_exit(1);
    }
    game_init(&g, 1, (scene_id)s);
    for (f = 1; f <= 60 + PROFILE_FRAMES; f++) {
        uint32_t b = f % 120 == 60 ? BTN_IMPULSE : 0;
        if (f == 61) profile_mark(1);
        game_step(&g, b);
        if (f >= 60) game_draw(&g, d);
    }
    profile_mark(0);
}

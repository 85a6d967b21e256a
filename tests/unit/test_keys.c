/* test_keys.c: the key map (firmware/io.h KEY_TABLE) as the terminal
 * expands it: each key the help names, typed as a terminal sends it, does
 * what the help says beside it; every row of the map decodes to its own
 * action, and no key is in it twice. */
#include "test.h"
#include "../../firmware/game.h"
#include "../../host/cli.h"
#include "../../host/term.h"

#include <string.h>

static game g;

/* The bytes a terminal sends for a key the help names, or the map's name
 * of it: written here as terminals send them, not taken from term.c. */
static const char *bytes_of(const char *name)
{
    static const char *const named[][2] = {
        { "Space", " " }, { "Esc", "\x1b" }, { "Escape", "\x1b" }, { "Up", "\x1b[A" }, { "ArrowUp", "\x1b[A" },
        { "Down", "\x1b[B" }, { "ArrowDown", "\x1b[B" }, { "F1", "\x1bOP" }, { "Backspace", "\x7f" },
        { "Enter", "\r" },
    };
    size_t i;
    for (i = 0; i < sizeof named / sizeof named[0]; i++)
        if (strcmp(named[i][0], name) == 0) return named[i][1];
    return strlen(name) == 1 ? name : NULL;
}

static term_input typed(const char *name)
{
    const char *b = bytes_of(name);
    term_input none;
    memset(&none, 0, sizeof none);
    if (!b) return none;
    /* A lone Esc is only one once the read ends with it. */
    return term_parse((const unsigned char *)b, (int)strlen(b));
}

/* Whether stepping the game with `buttons` does what `does` (BUTTON_TABLE's
 * words, as the help shows them) says. */
static int does_it(const char *does, uint32_t buttons)
{
    game_events ev;
    uint32_t h0;
    int scene, level, help;
    game_init(&g, 1, SCENE_chain2);
    if (strcmp(does, "bigger") == 0) game_step(&g, BTN_SCALE_DOWN);
    game_step(&g, 0);
    game_step(&g, 0);
    scene = g.scene;
    level = g.scale_level;
    help = g.help;
    h0 = game_hash(&g);
    ev = game_step(&g, buttons);
    if (strcmp(does, "this help") == 0) return g.help != help;
    if (strcmp(does, "restart") == 0) {
        /* The scene begun again: where a fresh one is after its first step. */
        static game fresh;
        game_init(&fresh, 1, SCENE_chain2);
        game_step(&fresh, 0);
        return g.scene == scene && h0 != game_hash(&g) &&
               memcmp(g.world.pt, fresh.world.pt, sizeof g.world.pt[0] * g.world.npoints) == 0;
    }
    if (strcmp(does, "next body") == 0) return g.scene == scene + 1;
    if (strcmp(does, "impulse") == 0) return world_velocity(&g.world, 0).y > 0;
    if (strcmp(does, "screenshot") == 0) return ev.screenshot && !ev.quit;
    if (strcmp(does, "quit") == 0) return ev.quit && !ev.screenshot;
    if (strcmp(does, "bigger") == 0) return g.scale_level == level - 1;
    if (strcmp(does, "smaller") == 0) return g.scale_level == level + 1;
    return 0;
}

/* Each key of a line of the help: "KEYS  does", KEYS split at spaces, the
 * two-space gap before what it does. */
static int split(const char *line, char keys[][16], int max, const char **does)
{
    const char *p = line, *gap = strstr(line, "  ");
    int n = 0;
    if (!gap) return 0;
    for (*does = gap; **does == ' '; (*does)++) {}
    while (p < gap && n < max) {
        int len = 0;
        while (p < gap && *p != ' ' && len < 15) keys[n][len++] = *p++;
        keys[n++][len] = '\0';
        while (p < gap && *p == ' ') p++;
    }
    return n;
}

static void each_button_key_the_help_names_does_what_it_says(void)
{
    char lines[GAME_HELP_LINES][GAME_HELP_CHARS], keys[8][16];
    int n, i, k, nk, named = 0;
    game_init(&g, 1, SCENE_chain2);
    n = game_help_lines(&g, lines);
    for (i = 1; i < n; i++) {
        const char *does = NULL;
        nk = split(lines[i], keys, 8, &does);
        CHECK_MSG(nk > 0, "help line '%s'", lines[i]);
        for (k = 0; k < nk; k++) {
            term_input in = typed(keys[k]);
            CHECK_MSG(bytes_of(keys[k]) != NULL, "'%s': no terminal key of that name", keys[k]);
            CHECK_MSG(in.buttons != 0 && (in.buttons & (in.buttons - 1)) == 0, "'%s' presses %#x", keys[k],
                      (unsigned)in.buttons);
            CHECK_MSG(does_it(does, in.buttons), "'%s' does not do '%s'", keys[k], does);
            named++;
        }
    }
    CHECK_EQ(named, 13); /* h ? F1, r Backspace, n Enter, Space, p, q Esc, Up, Down */
}

static void each_loop_and_setting_key_does_what_the_help_says(void)
{
    char less[16], more[16], keys[8][16], line[64];
    const char *does;
    int i, k, nk;
    for (i = 0; i < LOOP_COUNT; i++) {
        cli_keys_of(line, sizeof line, KEY_LOOP, i);
        strcat(line, "  x");
        nk = split(line, keys, 8, &does);
        CHECK(nk > 0);
        for (k = 0; k < nk; k++) {
            term_input in = typed(keys[k]);
            CHECK_MSG(in.buttons == 0, "'%s' presses a button too", keys[k]);
            CHECK_EQ(in.pause, i == LOOP_PAUSE);
            CHECK_EQ(in.step, i == LOOP_STEP);
            CHECK_EQ(in.defaults, i == LOOP_DEFAULTS);
        }
    }
    for (i = 0; i < SETTING_COUNT; i++) {
        term_input in;
        cli_keys_of(less, sizeof less, KEY_LESS, i);
        cli_keys_of(more, sizeof more, KEY_MORE, i);
        CHECK_MSG(less[0] && more[0], "setting %d has no key", i);
        in = typed(less);
        CHECK_EQ(in.setting[i], -1);
        CHECK_EQ(in.buttons, 0);
        in = typed(more);
        CHECK_EQ(in.setting[i], 1);
        CHECK_EQ(in.pause + in.step + in.defaults, 0);
    }
}

static void every_row_of_the_map_decodes_to_its_action(void)
{
    static const key_row rows[KEY_ROWS] = { KEY_TABLE(KEY_ROW) };
    int i, j;
    for (i = 0; i < KEY_ROWS; i++) {
        term_input in = typed(rows[i].key);
        int acts = 0;
        CHECK_MSG(bytes_of(rows[i].key) != NULL, "'%s': no terminal bytes", rows[i].key);
        switch ((key_kind)rows[i].kind) {
        case KEY_BUTTON: acts = in.buttons == 1u << rows[i].index; break;
        case KEY_LOOP:
            acts = rows[i].index == LOOP_PAUSE ? in.pause == 1 : rows[i].index == LOOP_STEP ? in.step == 1
                                                                                            : in.defaults == 1;
            break;
        case KEY_LESS: acts = in.setting[rows[i].index] == -1; break;
        case KEY_MORE: acts = in.setting[rows[i].index] == 1; break;
        }
        CHECK_MSG(acts, "'%s' (row %d) does not do its row's action", rows[i].key, i);
        for (j = 0; j < i; j++) CHECK_MSG(strcmp(rows[i].key, rows[j].key) != 0, "'%s' twice", rows[i].key);
    }
}

TEST_SUITE(keys, TEST(each_button_key_the_help_names_does_what_it_says),
           TEST(each_loop_and_setting_key_does_what_the_help_says), TEST(every_row_of_the_map_decodes_to_its_action));

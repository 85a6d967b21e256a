# script2c.awk: turns tests/demo.script (one "FRAME button" per line, #
# comments) into the C table the boards compile in, so no copy is kept by
# hand. The button words come from the core's table (firmware/io.h, given
# first). Rejects what the host's parser would reject.
# Usage: awk -f script2c.awk firmware/io.h tests/demo.script
FNR == NR {
    # X(NAME, "word", "help") lines of BUTTON_TABLE, from its #define to
    # the first line that does not go on (the other tables are not buttons)
    if ($0 ~ /^#define BUTTON_TABLE\(X\)/) table = 1
    if (table && match($0, /X\([A-Z_]+, "[a-z_]+"/)) {
        entry = substr($0, RSTART + 2, RLENGTH - 2)
        split(entry, part, /, /)
        gsub(/"/, "", part[2])
        known[part[2]] = part[1]
    }
    if ($0 !~ /\\$/) table = 0
    next
}
FNR == 1 { n = 0; last = 0 }
{
    line = $0
    sub(/#.*/, "", line)
    sub(/\r$/, "", line)
    if (line ~ /^[ \t]*$/) next
    split(line, f, /[ \t]+/)
    k = (f[1] == "") ? 2 : 1
    frame = f[k]; button = f[k + 1]
    if (frame !~ /^[0-9]+$/ || frame + 0 < 1 || frame + 0 < last || !(button in known) || f[k + 2] != "") {
        printf "%s:%d: expected 'FRAME button' with frames from 1, not decreasing\n", FILENAME, FNR > "/dev/stderr"
        bad = 1; exit 1
    }
    last = frame + 0
    ev[n++] = sprintf("    { %d, BTN_%s },", frame, known[button])
}
END {
    if (bad) exit 1
    if (length(known) == 0) { print "script2c.awk: no BUTTON_TABLE in the first file" > "/dev/stderr"; exit 1 }
    print "/* demo_script.h: generated from tests/demo.script by hal/programs/script2c.awk. */"
    print "#include <stdint.h>"
    print "typedef struct { uint16_t frame; uint8_t buttons; } demo_event;"
    printf "#define DEMO_EVENTS %d\n", n
    print "static const demo_event demo[DEMO_EVENTS] = {"
    for (i = 0; i < n; i++) print ev[i]
    print "};"
}

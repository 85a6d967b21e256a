# script2c.awk: turns tests/demo.script (one "FRAME button" per line, #
# comments) into the C table the boards compile in, so no copy is kept by
# hand. Rejects what the host's parser would reject.
BEGIN {
    split("help restart next impulse screenshot quit scale_up scale_down", names, " ")
    for (i in names) known[names[i]] = 1
    n = 0; last = 0
}
{
    line = $0
    sub(/#.*/, "", line)
    sub(/\r$/, "", line)
    if (line ~ /^[ \t]*$/) next
    split(line, f, /[ \t]+/)
    k = (f[1] == "") ? 2 : 1
    frame = f[k]; button = f[k + 1]
    if (frame !~ /^[0-9]+$/ || frame + 0 < 1 || frame + 0 < last || !(button in known) || f[k + 2] != "") {
        printf "%s:%d: expected 'FRAME button' with frames from 1, not decreasing\n", FILENAME, NR > "/dev/stderr"
        bad = 1; exit 1
    }
    last = frame + 0
    ev[n++] = sprintf("    { %d, HAL_BTN_%s },", frame, toupper(button))
}
END {
    if (bad) exit 1
    print "/* demo_script.h: generated from tests/demo.script by hal/qemu/script2c.awk. */"
    print "#include <stdint.h>"
    print "typedef struct { uint16_t frame; uint8_t buttons; } demo_event;"
    printf "#define DEMO_EVENTS %d\n", n
    print "static const demo_event demo[DEMO_EVENTS] = {"
    for (i = 0; i < n; i++) print ev[i]
    print "};"
}

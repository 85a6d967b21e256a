// hal.js: the browser's half of the web board: it loads the core (web.c as
// WebAssembly), runs it live on the canvas, or as a self-test (?demo, ?frames=N);
// with ?compare, in its three scalars at once (compare.js).
'use strict';

(function () {
    const STEP_MS = 1000 / 60;            // the core's fixed step
    const MAX_CATCH_UP_MS = 250;          // after a stall, drop time rather than race
    const MAX_FRAME = 100000000;          // host/script.h SCRIPT_MAX_FRAME
    const MAX_EVENTS = 65536;             // host/script.h SCRIPT_MAX_EVENTS
    const MAX_CRC_FRAMES = 256;           // host/cli.h CLI_MAX_FRAMES
    const DEMO_FRAMES = 1800, DEMO_CRC_EVERY = 180;   // the boards' demo (Makefile)
    const SCALES = ['1', '4/5', '16/25'];

    const $ = (id) => document.getElementById(id);

    // ---- the core -------------------------------------------------------
    let core, memory;

    function cString(ptr) {
        const bytes = new Uint8Array(memory.buffer, ptr);
        let n = 0;
        while (bytes[n] !== 0) n++;
        return new TextDecoder().decode(bytes.subarray(0, n));
    }

    let canvas, ctx;
    // The core's flush, for a live frame: a rectangle of what changed,
    // widened to RGBA by web.c, straight from the module's memory to the canvas.
    function putRect(x, y, w, h) {
        const bytes = new Uint8ClampedArray(memory.buffer, core.rgba(), w * h * 4);
        ctx.putImageData(new ImageData(bytes, w, h), x, y);
    }

    async function loadCore() {
        const text = $('core').textContent.replace(/\s+/g, '');
        const bin = atob(text);
        const bytes = new Uint8Array(bin.length);
        for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
        const { instance } = await WebAssembly.instantiate(bytes, { env: { rect: putRect } });
        core = instance.exports;
        memory = core.memory;
    }

    function table(count, name, value) {
        const t = new Map();
        for (let i = 0; i < count; i++) t.set(cString(name(i)), value(i));
        return t;
    }

    // ---- the settings (firmware/io.h SETTING_TABLE, through the module) ----
    // Each with its word, the decimals of its unit, the range the core
    // takes and a key's step; values are integers in that unit.
    function settingsTable() {
        return Array.from({ length: core.setting_count() }, (_, i) => ({
            i, name: cString(core.setting_name(i)), decimals: core.setting_decimals(i),
            lo: core.setting_lo(i), hi: core.setting_hi(i), step: core.setting_step(i),
        }));
    }

    // A value as the host reads one (host/cli.c cli_setting_parse): digits,
    // and up to the unit's decimals after a point; null for anything else.
    function settingValue(text, decimals) {
        const m = /^([0-9]+)(?:\.([0-9]+))?$/.exec(text);
        if (!m || +m[1] > 100000 || (m[2] !== undefined && m[2].length > decimals)) return null;
        return +m[1] * 10 ** decimals + (m[2] ? +m[2].padEnd(decimals, '0') : 0);
    }
    function settingText(v, decimals) {
        if (v < 0) return `-${settingText(-v, decimals)}`;
        const unit = 10 ** decimals, whole = Math.floor(v / unit), frac = v % unit;
        return frac ? `${whole}.${String(frac).padStart(decimals, '0').replace(/0+$/, '')}` : String(whole);
    }
    const notNumber = (s, text) => `${s.name}: '${text}' is not a number` +
        (s.decimals ? ` (up to ${s.decimals} decimals)` : ' of whole passes or steps');
    const refusal = (s, v) => `${s.name} ${settingText(v, s.decimals)} refused: the core takes ` +
        `${settingText(s.lo, s.decimals)} to ${settingText(s.hi, s.decimals)}`;

    // ---- parameters, with the host's checks and messages ------------------
    // Each message is the host's (host/cli.c, host/script.c) less its
    // "argument N: " and the dashes of the option's name, so the test can
    // hold the two side by side.
    class ParamError extends Error {}

    // A decimal number in [lo, hi], digits only (as host/cli.c number()).
    function wholeNumber(s, lo, hi) {
        if (!/^[0-9]+$/.test(s)) return null;
        let x = 0;
        for (const c of s) {
            x = x * 10 + (c.charCodeAt(0) - 48);
            if (x > hi) return null;
        }
        return x < lo ? null : x;
    }

    const utf8 = new TextEncoder(), fromUtf8 = new TextDecoder();
    const isBlank = (b) => b === 0x20 || b === 0x09;
    const isDigit = (b) => b >= 0x30 && b <= 0x39;

    const WORLD_W = 1024, WORLD_H = 768;  // firmware/config.h: a drag's range
    const SCRIPT_BUTTONS = 0, SCRIPT_DRAG = 1, SCRIPT_RELEASE = 2;

    // A coordinate "D[.D...]" (up to 9 decimals) of bytes [p, end) within
    // [0, hi] units, as Q16.16 rounded to nearest, or null (host/script.c).
    function coordinate(text, p, end, hi) {
        let whole = 0, frac = 0, scale = 1, q = p;
        for (; q < end && isDigit(text[q]); q++) {
            whole = whole * 10 + (text[q] - 0x30);
            if (whole > hi) return null;
        }
        if (q === p) return null;
        if (q < end && text[q] === 0x2e) {
            const d = ++q;
            for (; q < end && isDigit(text[q]); q++) {
                if (scale === 1e9) return null;
                frac = frac * 10 + (text[q] - 0x30);
                scale *= 10;
            }
            if (q === d) return null;
        }
        if (q !== end) return null;
        const v = whole * 65536 + Math.floor((frac * 65536 + Math.floor(scale / 2)) / scale);
        return v > hi * 65536 ? null : v;
    }

    // One "F:name" or "F name" item (a button, "drag X Y" or "release") from
    // bytes [p, end) of text, whose columns count from lineStart (host/script.c
    // parse_event). Appends {frame, bit, kind, x, y} to events.
    function parseEvent(events, text, p, end, where, lineStart, buttons) {
        const col = (i) => i - lineStart + 1;
        const str = (a, b) => fromUtf8.decode(text.subarray(a, b));
        let q = p, f = 0;
        const ev = { frame: 0, bit: 0, kind: SCRIPT_BUTTONS, x: 0, y: 0 };
        while (q < end && isBlank(text[q])) q++;
        p = q;
        if (q === end || !isDigit(text[q]))
            throw new ParamError(`${where}, column ${col(q)}: expected a frame number, found '${str(q, end)}'`);
        for (; q < end && isDigit(text[q]); q++) {
            f = f * 10 + (text[q] - 0x30);
            if (f > MAX_FRAME)
                throw new ParamError(`${where}, column ${col(p)}: frame number is over the limit ${MAX_FRAME}`);
        }
        if (f === 0)
            throw new ParamError(`${where}, column ${col(p)}: frame 0 is before the first frame (frames start at 1)`);
        if (q < end && text[q] === 0x3a) {
            q++;
        } else if (q < end && isBlank(text[q])) {
            while (q < end && isBlank(text[q])) q++;
        } else {
            throw new ParamError(`${where}, column ${col(q)}: expected ':' or a space after the frame number`);
        }
        while (end > q && (isBlank(text[end - 1]) || text[end - 1] === 0x0d)) end--;
        const word = q;
        while (q < end && !isBlank(text[q])) q++;
        const verb = str(word, q);
        if (verb === 'drag') {
            ev.kind = SCRIPT_DRAG;
            for (let k = 0; k < 2; k++) {
                if (q === end || !isBlank(text[q]))
                    throw new ParamError(`${where}, column ${col(q)}: drag wants X and Y in units (drag X Y)`);
                while (q < end && isBlank(text[q])) q++;
                const num = q;
                while (q < end && !isBlank(text[q])) q++;
                const v = coordinate(text, num, q, k === 0 ? WORLD_W : WORLD_H);
                if (v === null)
                    throw new ParamError(`${where}, column ${col(num)}: drag ${k === 0 ? 'X' : 'Y'} '${str(num, q)}' ` +
                                         `is not a number of units from 0 to ${k === 0 ? WORLD_W : WORLD_H} ` +
                                         '(decimals allowed)');
                if (k === 0) ev.x = v;
                else ev.y = v;
            }
            while (q < end && isBlank(text[q])) q++;
            if (q !== end)
                throw new ParamError(`${where}, column ${col(q)}: unexpected '${str(q, end)}' after drag X Y`);
        } else if (verb === 'release' && q === end) {
            ev.kind = SCRIPT_RELEASE;
        } else {
            const name = str(word, end), bit = buttons.get(name);
            if (bit === undefined)
                throw new ParamError(`${where}, column ${col(word)}: unknown button '${name}' (expected one of ` +
                                     `${[...buttons.keys()].join(' ')}, or drag X Y, release)`);
            ev.bit = bit;
        }
        const last = events[events.length - 1];
        if (last && f < last.frame)
            throw new ParamError(`${where}, column ${col(p)}: frame ${f} comes before frame ${last.frame} ` +
                                 'above it (frames must not decrease)');
        if (events.length === MAX_EVENTS) throw new ParamError(`${where}: more than ${MAX_EVENTS} events`);
        ev.frame = f;
        events.push(ev);
    }

    // "F:button,F:button" as --script takes it.
    function parseInline(s, buttons) {
        const text = utf8.encode(s), events = [];
        for (let p = 0, item = 1; ; item++) {
            let end = text.indexOf(0x2c, p);
            if (end < 0) end = text.length;
            parseEvent(events, text, p, end, `script item ${item}`, 0, buttons);
            if (end === text.length) return events;
            p = end + 1;
        }
    }

    // One item a line, '#' to the end of a line a comment (the demo).
    function parseFile(name, s, buttons) {
        const events = [];
        s.split('\n').forEach((line, i) => {
            const text = utf8.encode(line.replace(/#.*/, ''));
            if (text.every((b) => isBlank(b) || b === 0x0d)) return;
            parseEvent(events, text, 0, text.length, `${name}:${i + 1}`, 0, buttons);
        });
        return events;
    }

    // "F[,F...]", as --crc-at takes it.
    function parseFrames(v, name) {
        const list = [];
        v.split(',').forEach((item, i) => {
            if (list.length === MAX_CRC_FRAMES)
                throw new ParamError(`${name} lists more than ${MAX_CRC_FRAMES} frames`);
            const x = wholeNumber(item, 0, MAX_FRAME);
            if (x === null)
                throw new ParamError(`${name} item ${i + 1} '${item}' is not a frame number from 0 to ${MAX_FRAME}`);
            const last = list[list.length - 1];
            if (list.length && x < last)
                throw new ParamError(`${name} item ${i + 1}: frame ${x} comes before frame ${last} ` +
                                     '(frames must not decrease)');
            list.push(x);
        });
        return list;
    }

    // The query string as a run: scene, seed, and for a self-test frames,
    // script, crc-at, size (or demo). Throws ParamError on the first bad one.
    function parseRun(query, buttons, scenes, settings) {
        const run = { scene: 0, seed: 1, frames: 0, events: [], crcs: null, width: 640, height: 480, test: false,
                      set: [] };
        let demo = false, script = false;
        const seen = new Set();
        for (const [key, v] of new URLSearchParams(query)) {
            // Each once: a second script or crc-at would pass the checks
            // made on the first alone (the order, the limits, frames).
            if (seen.has(key))
                throw new ParamError(`${key} is given twice: give it once (a list goes in one, as script=10:next,20:help)`);
            seen.add(key);
            if (key === 'demo') {
                demo = true;
                run.test = true;
            } else if (key === 'frames') {
                run.frames = wholeNumber(v, 1, MAX_FRAME);
                if (run.frames === null)
                    throw new ParamError(`frames '${v}' is not a whole number from 1 to ${MAX_FRAME}`);
                run.test = true;
            } else if (key === 'seed') {
                run.seed = wholeNumber(v, 0, 4294967295);
                if (run.seed === null)
                    throw new ParamError(`seed '${v}' is not a whole number from 0 to 4294967295`);
            } else if (key === 'scene') {
                if (!scenes.has(v))
                    throw new ParamError(`unknown scene '${v}' (expected ${[...scenes.keys()].join(' ')})`);
                run.scene = scenes.get(v);
            } else if (key === 'script') {
                run.events = parseInline(v, buttons);
                script = true;
            } else if (key === 'set') {
                // NAME=VALUE[,NAME=VALUE...], as the host's --set each:
                // the core refuses what it does not take.
                for (const item of v.split(',')) {
                    const eq = item.indexOf('='), st = settings.find((x) => eq > 0 && x.name === item.slice(0, eq));
                    if (!st)
                        throw new ParamError(`set '${item}' is not NAME=VALUE with NAME one of ` +
                                             settings.map((x) => x.name).join(' '));
                    const x = settingValue(item.slice(eq + 1), st.decimals);
                    if (x === null) throw new ParamError(`set ${notNumber(st, item.slice(eq + 1))}`);
                    if (core.set(st.i, x) !== 0) throw new ParamError(`set ${refusal(st, x)}`);
                    run.set.push([st.i, x]);
                }
            } else if (key === 'crc-at') {
                run.crcs = parseFrames(v, 'crc-at');
            } else if (key === 'size') {
                const m = /^([^x]*)x(.*)$/.exec(v);
                const w = m && wholeNumber(m[1], 1, core.max_side()), h = m && wholeNumber(m[2], 1, core.max_side());
                if (!w || !h)
                    throw new ParamError(`size '${v}' is not WxH with each side from 1 to ${core.max_side()}`);
                run.width = w;
                run.height = h;
            } else {
                throw new ParamError(`unknown parameter '${key}' (expected demo scene seed frames script crc-at size set)`);
            }
        }
        if (demo) {
            if (script) throw new ParamError('demo runs its own script: give demo or script, not both');
            run.events = parseFile('demo.script', $('demo-script').textContent, buttons);
            if (!run.frames) run.frames = DEMO_FRAMES;
        }
        if (!run.test && (script || run.crcs))
            throw new ParamError('script and crc-at need frames=N (or demo): they are for a self-test');
        if (!run.test) return run;
        const last = run.events[run.events.length - 1];
        if (last && last.frame > run.frames)
            throw new ParamError(`script frame ${last.frame} is beyond frames ${run.frames}`);
        if (run.crcs) {
            const over = run.crcs.find((f) => f > run.frames);
            if (over !== undefined) throw new ParamError(`crc-at frame ${over} is beyond frames ${run.frames}`);
        } else {
            // As the boards' demo: the first frame and every 180th.
            run.crcs = [1];
            for (let f = DEMO_CRC_EVERY; f <= run.frames; f += DEMO_CRC_EVERY) run.crcs.push(f);
        }
        return run;
    }

    const hex = (x) => (x >>> 0).toString(16).padStart(8, '0');

    // ---- the self-test: the host's headless loop (host/main.c) ------------
    function selfTest(run) {
        const crcAt = new Set(run.crcs), out = [];
        let stepMs, drawMs = 0, draws = 0, next = 0, f;
        const crc = (frame) => {
            if (!crcAt.has(frame)) return;
            const t0 = performance.now();
            const c = core.draw(run.width, run.height, 0);
            drawMs += performance.now() - t0;
            draws++;
            out.push(`crc ${frame} ${hex(c)}`);
        };
        core.init(run.seed, run.scene);
        for (const [i, x] of run.set) core.set(i, x);
        crc(0);
        // The clock is coarse (100 us or so) beside a step: the whole loop
        // is timed, and the drawing taken out of it.
        const t0 = performance.now(), drawn0 = drawMs;
        for (f = 1; f <= run.frames; f++) {
            let held = 0, pointer = null;
            for (; next < run.events.length && run.events[next].frame === f; next++) {
                const e = run.events[next];
                held |= e.bit;
                if (e.kind !== SCRIPT_BUTTONS) pointer = e;   // the frame's last
            }
            // A pointer event holds until the next one, as on the host.
            if (pointer && pointer.kind === SCRIPT_DRAG) core.point_world(pointer.x, pointer.y, 1);
            if (pointer && pointer.kind === SCRIPT_RELEASE) core.point_release();
            const ev = core.step(held);
            core.sound();
            crc(f);
            if (ev & 1) break;   // quit
        }
        stepMs = performance.now() - t0 - (drawMs - drawn0);
        out.push(`hash ${hex(core.hash())}`);
        out.push(`sound ${hex(core.sound_crc())}`);
        const stepped = Math.min(f, run.frames);
        $('timing').textContent = `physics ${(stepMs * 1000 / stepped).toFixed(2)} us/frame over ${stepped} frames, ` +
            `draw ${draws ? (drawMs / draws).toFixed(2) : 0} ms/frame at ${run.width}x${run.height} over ${draws} frames`;
        return out.join('\n');
    }

    // ---- live ---------------------------------------------------------------
    // The key map (firmware/io.h KEY_TABLE, through the module), by
    // KeyboardEvent.key, whose names the table uses: what each does (a
    // button, the loop's pause and step, the settings' defaults, a setting
    // down or up) and the help's name of it.
    const KEY_BUTTON = 0, KEY_LOOP = 1, KEY_LESS = 2, KEY_MORE = 3;
    const LOOP_PAUSE = 0, LOOP_STEP = 1, LOOP_DEFAULTS = 2;
    function keyMap() {
        const keys = new Map();
        for (let i = 0; i < core.key_count(); i++)
            keys.set(cString(core.key_name(i)), { kind: core.key_kind(i), index: core.key_index(i),
                                                  shown: cString(core.key_shown(i)) });
        return keys;
    }
    // The keys the help names for a thing, "h ? F1".
    const shownKeys = (keys, kind, index) => [...keys.values()]
        .filter((k) => k.kind === kind && k.index === index && k.shown).map((k) => k.shown).join(' ');

    // In compare mode every input goes to the three cores, Q16.16 last so
    // that it stays the one the other exports speak to; fn(k)'s value for it.
    let cores = 1;
    function onAll(fn) {
        let v;
        for (let k = cores - 1; k >= 0; k--) {
            core.use(k);
            v = fn(k);
        }
        return v;
    }

    // The settings' controls (#settings): a field a setting, its default
    // marked beside it, the keys that step it, and a button back to the
    // defaults; every change goes to all the cores at once, and what the
    // core refuses is said in #settings-note, the field put back.
    function settingsPanel(settings, keys) {
        const rows = $('settings-rows'), note = $('settings-note'), fields = [];
        const say = (text, bad) => {
            note.textContent = text;
            note.classList.toggle('refused', !!bad);
        };
        const show = () => {
            for (const st of settings) {
                const f = fields[st.i], v = core.setting(st.i), d = core.setting_default(st.i);
                f.input.value = settingText(v, st.decimals);
                f.input.classList.toggle('changed', v !== d);
                f.mark.textContent = v === d ? 'default' : `default ${settingText(d, st.decimals)}`;
            }
        };
        // Setting st to v (an integer in its unit) in every core.
        const set = (st, v) => {
            if (onAll(() => core.set(st.i, v)) !== 0) say(refusal(st, v), true);
            else say(`${st.name} ${settingText(v, st.decimals)} (default ` +
                     `${settingText(core.setting_default(st.i), st.decimals)})`);
            show();
        };
        for (const st of settings) {
            const label = document.createElement('label'), input = document.createElement('input');
            const mark = document.createElement('span'), hint = document.createElement('b');
            input.id = `setting-${st.name}`;
            input.size = 6;
            input.inputMode = 'decimal';
            hint.textContent = `${shownKeys(keys, KEY_LESS, st.i)} ${shownKeys(keys, KEY_MORE, st.i)}`;
            label.append(`${st.name} `, input, ' ', mark, ' ', hint);
            rows.append(label);
            fields[st.i] = { input, mark };
            input.addEventListener('change', () => {
                const v = settingValue(input.value.trim(), st.decimals);
                if (v === null) {
                    say(notNumber(st, input.value), true);
                    show();
                } else {
                    set(st, v);
                }
            });
        }
        const defaults = () => {
            onAll(() => core.defaults());
            say("settings: the firmware's");
            show();
        };
        $('settings-defaults').textContent = `defaults (${shownKeys(keys, KEY_LOOP, LOOP_DEFAULTS)})`;
        $('settings-defaults').addEventListener('click', defaults);
        show();
        // A key's step down (-1) or up (+1) of setting i; the defaults.
        return { step: (i, by) => set(settings[i], core.setting(i) + by * settings[i].step), defaults };
    }

    // The legend under the canvas: each button's and the loop's first key
    // in the help, and what it does.
    function legend(keys) {
        const el = $('keys-legend'), first = (kind, i) => shownKeys(keys, kind, i).split(' ')[0];
        const put = (key, does) => {
            const b = document.createElement('b');
            b.textContent = key;
            el.append(b, ` ${does} `);
        };
        for (let i = 0; i < core.button_count(); i++)
            if (first(KEY_BUTTON, i)) put(first(KEY_BUTTON, i), cString(core.button_does(i)));
        put('mouse', 'grab, throw');
        for (const i of [LOOP_PAUSE, LOOP_STEP]) put(first(KEY_LOOP, i), cString(core.loop_does(i)));
    }

    function live(run, buttons) {
        const status = $('status');
        const cmp = run.compare ? Compare.live(core, canvas, $('ghosts'), $('chart'), $('chart-legend')) : null;
        let paused = false, stepOnce = false;
        if (cmp) {
            $('mode').href = '?';
            $('mode').textContent = 'the toy alone';
        }
        let held = 0;        // buttons down now (keys and on-screen buttons)
        let pressed = 0;     // down since the last step, so a tap between steps counts
        let last = null, acc = 0, stopped = false, shots = 0, sound = '-';
        // Shown each second for the second before: a step is a few us, under
        // the browser's coarse clock, so only the sum over many means much.
        let physUs = 0, drawMs = 0, fps = 0, fpsT0 = null, dirty = true;
        let draws = 0, drawSum = 0, steps = 0, stepSum = 0;

        cores = cmp ? 3 : 1;
        onAll(() => {
            core.init(run.seed, run.scene);
            for (const [i, x] of run.set) core.set(i, x);
        });
        const keys = keyMap(), panel = settingsPanel(run.settings, keys);
        legend(keys);

        const press = (bit) => { held |= bit; pressed |= bit; };
        const release = (bit) => { held &= ~bit; };
        addEventListener('keydown', (e) => {
            const k = keys.get(e.key);
            // Typing in a setting's field is not a key of the toy's.
            if (!k || e.ctrlKey || e.metaKey || e.altKey || e.target instanceof HTMLInputElement) return;
            e.preventDefault();
            if (k.kind === KEY_BUTTON) {
                if (!e.repeat) press(1 << k.index);
                return;
            }
            if (k.kind === KEY_LESS || k.kind === KEY_MORE) panel.step(k.index, k.kind === KEY_MORE ? 1 : -1);
            else if (k.index === LOOP_DEFAULTS) panel.defaults();
            else if (k.index === LOOP_PAUSE && !e.repeat) paused = !paused;
            else if (k.index === LOOP_STEP) {
                paused = true;
                stepOnce = true;
            }
            schedule();
        });
        addEventListener('keyup', (e) => {
            const k = keys.get(e.key);
            if (k && k.kind === KEY_BUTTON) release(1 << k.index);
        });
        addEventListener('blur', () => { held = 0; });
        for (const b of document.querySelectorAll('#pad button')) {
            const bit = buttons.get(b.dataset.button);
            b.addEventListener('pointerdown', (e) => { e.preventDefault(); press(bit); });
            for (const up of ['pointerup', 'pointercancel', 'pointerleave']) b.addEventListener(up, () => release(bit));
        }

        // The mouse or a finger on the canvas grabs and throws: its place in
        // canvas pixels, and whether it is down. A press and a release between
        // two steps still reach one step pressed (tap).
        let ptr = null, tap = false;
        const at = (e) => {
            const r = canvas.getBoundingClientRect();
            return { x: Math.floor((e.clientX - r.left) * canvas.width / r.width),
                     y: Math.floor((e.clientY - r.top) * canvas.height / r.height) };
        };
        canvas.addEventListener('pointerdown', (e) => {
            e.preventDefault();
            canvas.setPointerCapture(e.pointerId);
            ptr = { ...at(e), down: true };
            tap = true;
        });
        canvas.addEventListener('pointermove', (e) => { if (ptr && ptr.down) ptr = { ...at(e), down: true }; });
        for (const up of ['pointerup', 'pointercancel'])
            canvas.addEventListener(up, (e) => { ptr = { ...at(e), down: false }; });

        // The core's sound through Web Audio: each step's samples as a
        // buffer queued just ahead of the audio clock, the silent ones
        // skipped. A page may sound only after a key or a touch, so the
        // context is made (or resumed) then.
        let audio = null, audioAt = 0;
        const hear = () => {
            if (!audio && window.AudioContext) audio = new AudioContext();
            if (audio && audio.state === 'suspended') audio.resume();
        };
        addEventListener('keydown', hear);
        addEventListener('pointerdown', hear);
        function play(ptr) {
            const n = core.sound_frame(), s = new Int16Array(memory.buffer, ptr, n);
            if (!audio || audio.state !== 'running' || s.every((v) => v === 0)) return;
            const buf = audio.createBuffer(1, n, core.sound_rate()), ch = buf.getChannelData(0);
            for (let i = 0; i < n; i++) ch[i] = s[i] / 32768;
            const src = audio.createBufferSource();
            src.buffer = buf;
            src.connect(audio.destination);
            const t = Math.max(audioAt, audio.currentTime + 0.05);
            src.start(t);
            audioAt = t + n / core.sound_rate();
        }

        // The canvas at the device's pixel ratio, within the core's largest side.
        function fit() {
            const dpr = window.devicePixelRatio || 1, r = canvas.getBoundingClientRect();
            let w = Math.max(1, Math.round(r.width * dpr)), h = Math.max(1, Math.round(r.height * dpr));
            const k = Math.min(1, core.max_side() / w, core.max_side() / h);
            w = Math.max(1, Math.floor(w * k));
            h = Math.max(1, Math.floor(h * k));
            if (w !== canvas.width || h !== canvas.height) {
                canvas.width = w;
                canvas.height = h;
                dirty = true;
            }
        }
        // One frame callback pending at most, whatever asks for it.
        let scheduled = false;
        const schedule = () => {
            if (scheduled || stopped || document.hidden) return;
            scheduled = true;
            requestAnimationFrame(frame);
        };
        addEventListener('resize', () => {
            fit();
            if (dirty && !stopped) draw();
        });

        function screenshot() {
            const name = `screenshot-${String(++shots).padStart(3, '0')}.png`;
            canvas.toBlob((blob) => {
                const a = document.createElement('a');
                a.href = URL.createObjectURL(blob);
                a.download = name;
                a.click();
                setTimeout(() => URL.revokeObjectURL(a.href), 1000);
            });
        }

        // For a test: the ball held and where ball i is, in world units.
        window.toyPointer = (i) => ({ held: core.held(), x: core.ball_x(i) / 65536, y: core.ball_y(i) / 65536 });
        // For a test: each core's settings, [[value of setting 0, ...], ...].
        window.toySettings = () => {
            const all = [];
            onAll((k) => { all[k] = run.settings.map((st) => core.setting(st.i)); });
            return all;
        };
        // For a test: the CRC-32 of the whole frame the canvas should show.
        window.toyWholeCrc = () => hex(core.whole_crc(canvas.width, canvas.height));
        // and the rectangles it flushed, in order ([x, y, w, h] each)
        window.toyWholeRects = () => Array.from({ length: core.whole_rects() },
            (_, i) => [0, 1, 2, 3].map((k) => core.whole_rect(i, k)));
        function draw() {
            const t0 = performance.now();
            // Only what changed since the last draw reaches the canvas; the
            // core's frame number is there for a test to read.
            core.draw(canvas.width, canvas.height, 1);
            canvas.dataset.frame = core.frame();
            if (cmp) cmp.draw();
            drawSum += performance.now() - t0;
            draws++;
            dirty = false;
        }

        function showStatus() {
            status.textContent = `${cString(core.scene_label(core.scene()))}  scale ${SCALES[core.scale_level()]}  ` +
                `${fps} fps  physics ${physUs.toFixed(1)} us  draw ${drawMs.toFixed(1)} ms  ` +
                `${canvas.width}x${canvas.height}  sound ${sound}${paused ? '  PAUSED (s: go on, .: one step)' : ''}  ` +
                'h: help';
        }

        // The display's refresh paces drawing only: the core steps at 60 Hz
        // of elapsed time, however often this runs.
        function frame(now) {
            scheduled = false;
            if (stopped || document.hidden) return;
            if (last === null) last = now;
            acc += Math.min(now - last, MAX_CATCH_UP_MS);
            last = now;
            // Paused, time stands still but for a single step asked for.
            if (paused) acc = stepOnce ? STEP_MS : 0;
            stepOnce = false;
            while (acc >= STEP_MS) {
                acc -= STEP_MS;
                if (ptr) onAll(() => core.point(ptr.x, ptr.y, ptr.down || tap ? 1 : 0, canvas.width, canvas.height));
                tap = false;
                const ms = [0, 0, 0];
                const ev = onAll((k) => {
                    const t0 = performance.now(), e = core.step(held | pressed);
                    ms[k] = performance.now() - t0;
                    return e;
                });
                stepSum += ms[0];
                steps++;
                if (cmp) cmp.sample(ms);
                play(core.sound());
                pressed = 0;
                dirty = true;
                if (ev >> 8 & 0xff) sound = cString(core.sound_name(ev >> 8 & 0xff));
                if (ev & 2) screenshot();
                if (ev & 1) {
                    stopped = true;
                    status.textContent = 'stopped (quit): reload the page to start again';
                    return;
                }
            }
            if (dirty) draw();
            if (fpsT0 === null) fpsT0 = now;
            if (now - fpsT0 >= 1000) {
                fps = Math.round(draws * 1000 / (now - fpsT0));
                if (draws) drawMs = drawSum / draws;
                if (steps) physUs = stepSum * 1000 / steps;
                draws = drawSum = steps = stepSum = 0;
                fpsT0 = now;
            }
            showStatus();
            schedule();
        }

        // Hidden, the toy stops; back, it goes on from where it was.
        document.addEventListener('visibilitychange', () => {
            last = null;
            fpsT0 = null;
            draws = drawSum = steps = stepSum = 0;
            schedule();
        });
        fit();
        draw();
        showStatus();
        schedule();
    }

    async function main() {
        const result = $('result');
        canvas = $('screen');
        ctx = canvas.getContext('2d');
        try {
            await loadCore();
        } catch (e) {
            throw new Error(`cannot start the core: ${e.message}`);
        }
        const buttons = table(core.button_count(), core.button_name, core.button_bit);
        const scenes = table(core.scene_count(), core.scene_name, (i) => i);
        const settings = settingsTable();
        let run, compare = false;
        try {
            // ?compare is the compare page's; the rest is the run's, as ever.
            const q = new URLSearchParams(location.search), given = q.getAll('compare');
            if (given.length > 1 || (given.length && given[0] !== ''))
                throw new ParamError('compare takes no value and comes once (?compare&scene=...)');
            compare = given.length === 1;
            q.delete('compare');
            run = parseRun(compare ? (q.toString() ? `?${q}` : '') : location.search, buttons, scenes, settings);
        } catch (e) {
            if (!(e instanceof ParamError)) throw e;   // shown by main's caller
            document.body.classList.add('test');
            result.textContent = e.message;
            result.dataset.state = 'error';
            return;
        }
        run.compare = compare;
        run.settings = settings;
        if (!run.test) {
            if (compare) document.body.classList.add('compare');
            live(run, buttons);
            return;
        }
        document.body.classList.add('test');
        result.textContent = 'running';
        result.textContent = compare ? Compare.selfTest(core, run, hex) : selfTest(run);
        result.dataset.state = 'done';
    }

    // Whatever else goes wrong is shown too, never a blank page.
    main().catch((e) => {
        const result = $('result');
        document.body.classList.add('test');
        result.textContent = `the page failed: ${e.message}`;
        result.dataset.state = 'error';
    });
})();

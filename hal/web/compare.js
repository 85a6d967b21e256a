// compare.js: the compare page (index.html?compare): the module's three
// cores (hal/core_api.h: 0 Q16.16, 1 float, 2 double) run the same scene in
// lock step; Q16.16 is drawn as always, float and double as outlines over
// it, and a strip chart shows how far each is from double. hal.js owns the
// loop and the input and calls in here.
'use strict';

const Compare = (function () {
    const NAMES = ['Q16.16', 'float', 'double'];
    // Outline colours of float and double, and the chart's line of each.
    const COLOURS = ['#ffffff', '#ff9f1c', '#36c5ff'];
    const CHART_FRAMES = 600;                 // ten seconds across the chart
    const LOG_LO = -4, LOG_HI = 3;            // the chart's range: 1e-4 to 1e3 units

    // Balls of core k, world units: [{x, y, r}].
    function balls(core, k) {
        core.use(k);
        const n = core.balls(), out = new Array(n);
        for (let i = 0; i < n; i++) out[i] = { x: core.ball_wx(i), y: core.ball_wy(i), r: core.ball_r(i) };
        return out;
    }

    // The largest distance of a ball of a from the same ball of b (units).
    function distance(a, b) {
        let worst = 0;
        for (let i = 0; i < a.length && i < b.length; i++)
            worst = Math.max(worst, Math.hypot(a[i].x - b[i].x, a[i].y - b[i].y));
        return worst;
    }

    // One frame's figures: each core's balls, its distance from double and
    // its worst stick error. Leaves core 0 in use.
    function measure(core) {
        const b = [balls(core, 0), balls(core, 1), balls(core, 2)], stick = [];
        for (let k = 0; k < 3; k++) {
            core.use(k);
            stick.push(core.stick_error());
        }
        core.use(0);
        return { balls: b, dev: [distance(b[0], b[2]), distance(b[1], b[2])], stick };
    }

    // The self-test form (?compare&frames=N...): the run of hal.js's
    // selfTest in all three at once; each one's hash, as the host's
    // --scalar runs print it, and the largest distance from double.
    function selfTest(core, run, hex) {
        const dev = [0, 0];
        let next = 0;
        for (let k = 0; k < 3; k++) {
            core.use(k);
            core.init(run.seed, run.scene);
            for (const [i, x] of run.set) core.set(i, x);
        }
        for (let f = 1; f <= run.frames; f++) {
            let held = 0, pointer = null, quit = false;
            for (; next < run.events.length && run.events[next].frame === f; next++) {
                const e = run.events[next];
                held |= e.bit;
                if (e.kind !== 0) pointer = e;   // the frame's last pointer event
            }
            for (let k = 0; k < 3; k++) {
                core.use(k);
                if (pointer && pointer.kind === 1) core.point_world(pointer.x, pointer.y, 1);
                if (pointer && pointer.kind === 2) core.point_release();
                quit = (core.step(held) & 1) !== 0;
            }
            const m = measure(core);
            dev[0] = Math.max(dev[0], m.dev[0]);
            dev[1] = Math.max(dev[1], m.dev[1]);
            if (quit) break;
        }
        const out = [];
        for (let k = 0; k < 3; k++) {
            core.use(k);
            out.push(`hash ${cString(core, core.scalar_name())} ${hex(core.hash())}`);
        }
        core.use(0);
        out.push(`deviation q16 ${dev[0].toFixed(4)}`, `deviation float ${dev[1].toFixed(4)}`);
        return out.join('\n');
    }

    function cString(core, ptr) {
        const bytes = new Uint8Array(core.memory.buffer, ptr);
        let n = 0;
        while (bytes[n] !== 0) n++;
        return new TextDecoder().decode(bytes.subarray(0, n));
    }

    // The live view's part: the outlines over the canvas and the chart.
    function live(core, screen, ghosts, chart, legend) {
        const history = [];     // per frame: {dev: [q16, float], stick: [q16, float, double]}
        const cost = [0, 0, 0];
        let costShown = [0, 0, 0], costFrames = 0;
        let last = null;

        // After each lock step: the frame's figures, and what each core's
        // step cost (ms).
        function sample(ms) {
            last = measure(core);
            history.push({ dev: last.dev, stick: last.stick });
            if (history.length > CHART_FRAMES) history.shift();
            for (let k = 0; k < 3; k++) cost[k] += ms[k];
            if (++costFrames === 60) {
                costShown = cost.map((c) => c * 1000 / costFrames);
                cost.fill(0);
                costFrames = 0;
            }
        }

        // World units (y up) to canvas pixels, as the core fits and centres
        // the 1024 x 768 world in the canvas.
        function ghostsDraw() {
            const w = screen.width, h = screen.height;
            if (ghosts.width !== w || ghosts.height !== h) {
                ghosts.width = w;
                ghosts.height = h;
            }
            const g = ghosts.getContext('2d'), k = Math.min(w / 1024, h / 768);
            const ox = (w - 1024 * k) / 2, oy = (h - 768 * k) / 2;
            g.clearRect(0, 0, w, h);
            if (!last) return;
            g.lineWidth = Math.max(1.5, 2 * k);
            for (const c of [1, 2]) {
                g.strokeStyle = COLOURS[c];
                g.setLineDash(c === 1 ? [] : [4 * Math.max(1, k), 3 * Math.max(1, k)]);
                for (const b of last.balls[c]) {
                    g.beginPath();
                    g.arc(ox + b.x * k, oy + (768 - b.y) * k, Math.max(2, b.r * k), 0, 2 * Math.PI);
                    g.stroke();
                }
            }
        }

        // Distance from double (solid) and worst stick error (dotted), on a
        // log scale, newest on the right.
        function chartDraw() {
            const dpr = window.devicePixelRatio || 1, r = chart.getBoundingClientRect();
            const w = Math.max(1, Math.round(r.width * dpr)), h = Math.max(1, Math.round(r.height * dpr));
            if (chart.width !== w || chart.height !== h) {
                chart.width = w;
                chart.height = h;
            }
            const g = chart.getContext('2d');
            const y = (v) => {
                const l = Math.log10(Math.max(v, Math.pow(10, LOG_LO)));
                return h - 2 - (Math.min(l, LOG_HI) - LOG_LO) / (LOG_HI - LOG_LO) * (h - 4);
            };
            const x = (i) => w - (history.length - 1 - i) * w / CHART_FRAMES;
            g.fillStyle = '#111';
            g.fillRect(0, 0, w, h);
            g.strokeStyle = '#333';
            g.fillStyle = '#888';
            g.font = `${10 * dpr}px monospace`;
            g.lineWidth = 1;
            g.setLineDash([]);
            for (let l = LOG_LO; l <= LOG_HI; l++) {
                g.beginPath();
                g.moveTo(0, y(Math.pow(10, l)));
                g.lineTo(w, y(Math.pow(10, l)));
                g.stroke();
                g.fillText(`1e${l}`, 2, y(Math.pow(10, l)) - 1);
            }
            const line = (colour, dash, value) => {
                g.strokeStyle = colour;
                g.setLineDash(dash);
                g.lineWidth = 1.5 * dpr;
                g.beginPath();
                history.forEach((s, i) => (i ? g.lineTo(x(i), y(value(s))) : g.moveTo(x(i), y(value(s)))));
                g.stroke();
            };
            line(COLOURS[0], [], (s) => s.dev[0]);
            line(COLOURS[1], [], (s) => s.dev[1]);
            for (let k = 0; k < 3; k++) line(COLOURS[k], [2 * dpr, 3 * dpr], (s) => s.stick[k]);
            g.setLineDash([]);
            const now = history[history.length - 1];
            legend.textContent = now
                ? `from double: Q16.16 ${now.dev[0].toFixed(3)} float ${now.dev[1].toFixed(5)}` +
                  ` | worst stick: ${now.stick.map((v) => v.toFixed(3)).join(' ')}` +
                  ` | step us: ${costShown.map((v) => v.toFixed(1)).join(' ')}`
                : '';
        }

        return { sample, draw() { ghostsDraw(); chartDraw(); } };
    }

    return { NAMES, COLOURS, selfTest, live };
})();

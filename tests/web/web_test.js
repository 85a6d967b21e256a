// web_test.js: drives the page in a running headless Chromium over the
// DevTools protocol (node's built-ins only) and checks it against the host.
// Usage: node tests/web/web_test.js test PORT_FILE PAGE HOST
//        node tests/web/web_test.js bench PORT_FILE PAGE HOST
//        node tests/web/web_test.js shot PORT_FILE PAGE OUT.png [QUERY]
'use strict';
const crypto = require('crypto');
const fs = require('fs');
const http = require('http');
const path = require('path');
const { execFileSync, spawnSync } = require('child_process');

// ---- a WebSocket client, as much of RFC 6455 as the protocol needs -------
function connect(url) {
    return new Promise((resolve, reject) => {
        const u = new URL(url);
        const req = http.request({
            host: u.hostname, port: u.port, path: u.pathname,
            headers: {
                Connection: 'Upgrade', Upgrade: 'websocket', 'Sec-WebSocket-Version': '13',
                'Sec-WebSocket-Key': crypto.randomBytes(16).toString('base64'),
            },
        });
        req.on('upgrade', (res, socket) => resolve(socket));
        req.on('response', (res) => reject(new Error(`no WebSocket upgrade: HTTP ${res.statusCode}`)));
        req.on('error', reject);
        req.end();
    });
}

// A client's frames are masked (RFC 6455 5.3); text, in one frame.
function frame(opcode, payload) {
    const n = payload.length, mask = crypto.randomBytes(4);
    let head;
    if (n < 126) {
        head = Buffer.from([0x80 | opcode, 0x80 | n]);
    } else if (n < 65536) {
        head = Buffer.from([0x80 | opcode, 0x80 | 126, n >> 8, n & 255]);
    } else {
        head = Buffer.alloc(10);
        head[0] = 0x80 | opcode;
        head[1] = 0x80 | 127;
        head.writeBigUInt64BE(BigInt(n), 2);
    }
    const body = Buffer.alloc(n);
    for (let i = 0; i < n; i++) body[i] = payload[i] ^ mask[i & 3];
    return Buffer.concat([head, mask, body]);
}

// The protocol's messages: commands by id, events to whoever waits on them.
class Session {
    constructor(socket) {
        this.socket = socket;
        this.id = 0;
        this.pending = new Map();
        this.buf = Buffer.alloc(0);
        this.parts = [];
        socket.on('data', (d) => this.receive(d));
        socket.on('close', () => {
            for (const { reject } of this.pending.values()) reject(new Error('the browser closed the connection'));
        });
    }

    receive(data) {
        this.buf = Buffer.concat([this.buf, data]);
        for (;;) {
            if (this.buf.length < 2) return;
            const fin = this.buf[0] & 0x80, opcode = this.buf[0] & 15;
            let n = this.buf[1] & 127, at = 2;
            if (n === 126) {
                if (this.buf.length < 4) return;
                n = this.buf.readUInt16BE(2);
                at = 4;
            } else if (n === 127) {
                if (this.buf.length < 10) return;
                n = Number(this.buf.readBigUInt64BE(2));
                at = 10;
            }
            if (this.buf.length < at + n) return;
            const payload = this.buf.subarray(at, at + n);
            this.buf = this.buf.subarray(at + n);
            if (opcode === 9) this.socket.write(frame(10, payload));   // ping: pong
            if (opcode === 8) this.socket.end();
            if (opcode !== 0 && opcode !== 1 && opcode !== 2) continue;
            this.parts.push(Buffer.from(payload));
            if (!fin) continue;
            const msg = JSON.parse(Buffer.concat(this.parts).toString('utf8'));
            this.parts = [];
            if (msg.id !== undefined && this.pending.has(msg.id)) {
                const { resolve, reject, method } = this.pending.get(msg.id);
                this.pending.delete(msg.id);
                if (msg.error) reject(new Error(`${method}: ${msg.error.message}`));
                else resolve(msg.result);
            }
        }
    }

    send(method, params = {}, sessionId) {
        const id = ++this.id;
        const msg = { id, method, params };
        if (sessionId) msg.sessionId = sessionId;
        this.socket.write(frame(1, Buffer.from(JSON.stringify(msg))));
        return new Promise((resolve, reject) => this.pending.set(id, { resolve, reject, method }));
    }

    close() { this.socket.destroy(); }
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// ---- the page -------------------------------------------------------------
class Page {
    constructor(cdp, sessionId, file) {
        this.cdp = cdp;
        this.sid = sessionId;
        this.base = 'file://' + path.resolve(file);
    }

    send(method, params) { return this.cdp.send(method, params, this.sid); }

    async eval(expr) {
        const r = await this.send('Runtime.evaluate', { expression: expr, returnByValue: true });
        if (r.exceptionDetails) {
            const e = r.exceptionDetails;
            throw new Error(`in the page: ${e.exception ? e.exception.description : e.text} (${expr.slice(0, 60)})`);
        }
        return r.result.value;
    }

    // Waits until expr is truthy in the page; its value, or null after ms.
    async until(expr, ms) {
        for (const t0 = Date.now(); Date.now() - t0 < ms; await sleep(50)) {
            const v = await this.eval(expr).catch(() => null);
            if (v) return v;
        }
        return null;
    }

    async open(query) {
        // The page before may answer first, even for the same address: it is
        // marked, and the new document is the one without the mark.
        await this.eval('window.__left = true');
        await this.send('Page.navigate', { url: this.base + query });
        const ok = await this.until(`!window.__left && location.search === ${JSON.stringify(query)} && ` +
                                    `document.readyState === 'complete'`, 10000);
        if (!ok) throw new Error(`the page ${query || 'without parameters'} did not load`);
    }

    // A self-test's #result once it has finished: {state, text}.
    async result(query) {
        await this.open(query);
        const r = await this.until(`(() => { const r = document.getElementById('result');
            return r.dataset.state && { state: r.dataset.state, text: r.textContent,
                timing: document.getElementById('timing').textContent }; })()`, 60000);
        return r || { state: 'timeout', text: '' };
    }
}

// In the page: the CRC of the core drawing the whole frame now, and the
// canvas read back, its RGBA narrowed to RGB565 and folded with the
// CRC-32 the core uses (firmware/crc32.c) as that frame was flushed (its
// rectangles in order, each row by row, its place and then its pixels),
// and its colours. A frame of more rectangles than the page keeps folds
// none, and so fails.
const CANVAS_PROBE = `(() => {
    const c = document.getElementById('screen');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const core = window.toyWholeCrc(), rects = window.toyWholeRects();
    const colours = new Set();
    let crc = 0xffffffff;
    const add = (b) => { crc ^= b; for (let k = 0; k < 8; k++) crc = (crc >>> 1) ^ (0xedb88320 & -(crc & 1)); };
    const word = (v) => { add(v & 255); add(v >> 8 & 255); };
    for (let i = 0; i < c.width * c.height * 4; i += 4)
        if (colours.size < 1000) colours.add(((d[i] >> 3) << 11) | ((d[i + 1] >> 2) << 5) | (d[i + 2] >> 3));
    for (const [x, y0, w, h] of rects.length <= 4096 ? rects : [])
        for (let y = y0; y < y0 + h; y++) {
            word(x); word(y); word(w);
            for (let i = (y * c.width + x) * 4; i < (y * c.width + x + w) * 4; i += 4)
                word(((d[i] >> 3) << 11) | ((d[i + 1] >> 2) << 5) | (d[i + 2] >> 3));
        }
    return { width: c.width, height: c.height, css: [innerWidth, innerHeight], dpr: devicePixelRatio,
             pad: document.getElementById('pad').getBoundingClientRect().height, rects: rects.length,
             colours: colours.size, crc: ((~crc) >>> 0).toString(16).padStart(8, '0'), core,
             status: document.getElementById('status').textContent };
})()`;

// ---- the checks -------------------------------------------------------------
let passed = 0, failed = 0;
function check(ok, what, detail) {
    if (ok) {
        passed++;
        console.log(`ok   ${what}`);
    } else {
        failed++;
        console.log(`FAIL ${what}${detail ? `\n     ${detail.replace(/\n/g, '\n     ')}` : ''}`);
    }
}

function host(bin, args) {
    const r = spawnSync(bin, args, { encoding: 'utf8' });
    return { status: r.status, out: r.stdout.trim(), err: r.stderr.trim() };
}

const everyFrames = (frames, every) => [1, ...Array.from({ length: Math.floor(frames / every) }, (_, i) => (i + 1) * every)];

// Good runs: the page's query, and the same run on the host's command line.
function goodRuns() {
    const demoCrcs = everyFrames(1800, 180).join(',');
    return [
        { name: 'the demo', query: '?demo',
          args: ['--frames', '1800', '--script-file', 'tests/demo.script', '--crc-at', demoCrcs] },
        { name: 'Woody, seed 7, 320x240, from frame 0',
          query: '?scene=ragdoll&seed=7&frames=600&script=' + encodeURIComponent('100:impulse,300:impulse,400:help') +
                 '&crc-at=0,1,300,450,600&size=320x240',
          args: ['--scene', 'ragdoll', '--seed', '7', '--frames', '600', '--script', '100:impulse,300:impulse,400:help',
                 '--crc-at', '0,1,300,450,600', '--size', '320x240'] },
        { name: 'Wheel6, the largest seed, scaled down and up, an odd size',
          query: '?scene=wheel6&seed=4294967295&frames=500&script=' +
                 encodeURIComponent('20:scale_down,21:scale_down,200:impulse,300:scale_up, 350:next ,351:restart') +
                 '&crc-at=60,240,400,500&size=1023x577',
          args: ['--scene', 'wheel6', '--seed', '4294967295', '--frames', '500', '--script',
                 '20:scale_down,21:scale_down,200:impulse,300:scale_up, 350:next ,351:restart',
                 '--crc-at', '60,240,400,500', '--size', '1023x577'] },
        { name: 'Chain4 with the default CRC frames (1 and every 180th)', query: '?scene=chain4&seed=0&frames=540',
          args: ['--scene', 'chain4', '--seed', '0', '--frames', '540', '--crc-at', everyFrames(540, 180).join(',')] },
        { name: 'quit ends the run where the host ends it', query: '?frames=300&script=150:quit&crc-at=100,150,200',
          args: ['--frames', '300', '--script', '150:quit', '--crc-at', '100,150,200'] },
        { name: 'Wheel5 with other settings, as the host\'s --set',
          query: '?scene=wheel5&frames=400&script=60:impulse&set=' +
                 encodeURIComponent('gravity=0.3,passes=3,substeps=2,damping=0.995,springs=0.8'),
          args: ['--scene', 'wheel5', '--frames', '400', '--crc-at', '1,180,360', '--script', '60:impulse',
                 '--set', 'gravity=0.3', '--set', 'passes=3', '--set', 'substeps=2', '--set', 'damping=0.995', '--set', 'springs=0.8'] },
    ];
}

// Bad parameters: the page's message must be the host's for the same
// argument (less "argument N: " and the option's dashes).
const BAD = [
    ['frames', '0'], ['frames', '12x'], ['seed', '4294967296'], ['seed', '-1'], ['scene', 'box'],
    ['script', '10:jump'], ['script', '20:next,10:next'], ['script', '0:help'], ['script', '5-help'],
    ['script', '10:help,'], ['script', '100000001:help'], ['size', '0x10'], ['size', '640x'],
    ['crc-at', '5,3'], ['crc-at', '1,x'],
    ['set', 'passes=33'], ['set', 'damping=0.8'], ['set', 'speed=1'], ['set', 'gravity=0.00001'], ['set', 'passes=1.5'],
];

async function selfTests(page, bin) {
    for (const run of goodRuns()) {
        const want = host(bin, ['--headless', '--hash', '--sound-crc', ...run.args]);
        const got = await page.result(run.query);
        const lines = want.out.split('\n').length;
        check(want.status === 0 && got.state === 'done' && got.text === want.out && lines >= 3,
              `${run.name}: ${lines} lines as the host prints them (${run.query.slice(0, 60)})`,
              `host (exit ${want.status}):\n${want.out}\n${want.err}\npage (${got.state}):\n${got.text}`);
        if (run.query === '?demo') console.log(`     chromium: ${got.timing}`);
    }
    for (const [key, value] of BAD) {
        const frames = key === 'frames' ? [] : ['frames', '1000'];
        const want = host(bin, ['--headless', ...frames.map((a, i) => (i ? a : `--${a}`)), `--${key}`, value]);
        const expect = want.err.replace(/^ballspring: (argument \d+: )?/, '').replace(/--/g, '');
        const got = await page.result('?' + new URLSearchParams([...(frames.length ? [frames] : []), [key, value]]));
        check(want.status === 2 && got.state === 'error' && got.text === expect,
              `${key}=${value}: "${got.text}"`, `host (exit ${want.status}): ${want.err}\npage (${got.state}): ${got.text}`);
    }
    // Checks after the whole command line, which the host makes too.
    for (const [query, args] of [
        ['?frames=100&script=500:next', ['--frames', '100', '--script', '500:next']],
        ['?frames=100&crc-at=50,200', ['--frames', '100', '--crc-at', '50,200']],
    ]) {
        const want = host(bin, ['--headless', ...args]);
        const expect = want.err.replace(/^ballspring: /, '').replace(/--/g, '');
        const got = await page.result(query);
        check(want.status === 2 && got.state === 'error' && got.text === expect, `${query}: "${got.text}"`,
              `host (exit ${want.status}): ${want.err}\npage: ${got.text}`);
    }
    // What only the page takes: its message names the parameter.
    for (const [query, name] of [['?speed=2', 'speed'], ['?demo&script=1:help', 'script'], ['?script=1:help', 'script']]) {
        const got = await page.result(query);
        check(got.state === 'error' && got.text.includes(name), `${query}: "${got.text}"`, `page: ${got.text}`);
    }
    // A parameter given twice is refused by name (the second one passed the
    // checks made on the first: its order, its limits, frames).
    for (const [query, name] of [['?frames=10&script=10:next&script=5:help', 'script'],
                                 ['?frames=100&script=200:help&script=5:next', 'script'],
                                 ['?frames=100&crc-at=5&crc-at=6', 'crc-at'], ['?frames=10&seed=1&seed=1', 'seed'],
                                 ['?demo&demo', 'demo']]) {
        const got = await page.result(query);
        check(got.state === 'error' && got.text.startsWith(`${name} is given twice`), `${query}: "${got.text}"`,
              `page (${got.state}): ${got.text}`);
    }
}

// The compare page's self-test: three cores in lock step, each one's hash
// as the host's --scalar run prints it, and the largest distance from
// double, the same on a second run.
function compareRuns() {
    return [
        { name: 'Wheel5 with impulses', query: '?compare&scene=wheel5&seed=3&frames=900&script=' +
              encodeURIComponent('60:impulse,400:impulse'),
          args: ['--scene', 'wheel5', '--seed', '3', '--frames', '900', '--script', '60:impulse,400:impulse'] },
        { name: 'Woody dragged and let go', query: '?scene=ragdoll&frames=700&compare&script=' +
              encodeURIComponent('100:drag 500 300,101:drag 600 600,200:release,500:impulse'),
          args: ['--scene', 'ragdoll', '--frames', '700', '--script', '100:drag 500 300,101:drag 600 600,200:release,500:impulse'] },
        { name: 'quit part way', query: '?compare&frames=400&script=250:quit',
          args: ['--frames', '400', '--script', '250:quit'] },
        { name: 'Woody with 20 passes and springs 0.5', query: '?compare&scene=ragdoll&frames=500&script=200:impulse' +
              '&set=' + encodeURIComponent('passes=20,springs=0.5'),
          args: ['--scene', 'ragdoll', '--frames', '500', '--script', '200:impulse', '--set', 'passes=20', '--set',
                 'springs=0.5'] },
    ];
}

async function compareTests(page, bin) {
    for (const run of compareRuns()) {
        const want = ['q16', 'float', 'double'].map((s) => {
            const r = host(bin, ['--headless', '--quiet', '--hash', '--scalar', s, ...run.args]);
            return r.status === 0 ? `hash ${s} ${r.out.replace(/^hash /, '')}` : `host exit ${r.status}: ${r.err}`;
        });
        const got = await page.result(run.query), again = await page.result(run.query);
        const lines = got.text.split('\n'), dev = lines.slice(3).map((l) => /^deviation (q16|float) ([0-9]+\.[0-9]{4})$/.exec(l));
        check(got.state === 'done' && lines.slice(0, 3).join('\n') === want.join('\n'),
              `compare, ${run.name}: the three hashes are the host's --scalar runs`,
              `host:\n${want.join('\n')}\npage (${got.state}):\n${got.text}`);
        check(dev.length === 2 && dev.every((m) => m) && dev[0][1] === 'q16' && dev[1][1] === 'float' &&
              +dev[0][2] > 0 && again.text === got.text,
              `compare, ${run.name}: deviations ${dev.map((m) => m && m[2]).join(' and ')} units, repeatable`, got.text);
    }
    for (const query of ['?compare=1&frames=10', '?compare&compare&frames=10']) {
        const got = await page.result(query);
        check(got.state === 'error' && got.text.includes('compare'), `${query}: "${got.text}"`, got.text);
    }
}

// The live compare page: the outlines and the chart drawn, the Q16.16
// canvas still the core's frame, and pause and single step on their keys.
async function compareLiveTests(page) {
    await page.send('Emulation.setDeviceMetricsOverride', { width: 800, height: 600, deviceScaleFactor: 1, mobile: false });
    await page.open('?compare&scene=wheel6');
    const started = await page.until(`/fps/.test(document.getElementById('status').textContent) &&
        /from double/.test(document.getElementById('chart-legend').textContent)`, 10000);
    check(started, 'compare live: the status line and the chart\'s figures come up');
    await sleep(1500);
    const c = await page.eval(CANVAS_PROBE);
    const drawn = await page.eval(`(() => {
        const count = (id) => { const c = document.getElementById(id), d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
            let n = 0; for (let i = 3; i < d.length; i += 4) if (d[i] && (d[i - 3] !== 17 || d[i - 2] !== 17)) n++; return n; };
        return { ghosts: count('ghosts'), chart: count('chart'), legend: document.getElementById('chart-legend').textContent }; })()`);
    check(c.crc === c.core && drawn.ghosts > 100 && drawn.chart > 100,
          `compare live: Q16.16 on the canvas (CRC ${c.crc}), ${drawn.ghosts} outline pixels over it, ${drawn.chart} on the chart`,
          JSON.stringify({ c, drawn }));
    console.log(`     ${drawn.legend}`);
    await press(page, 's');
    await sleep(300);
    const f0 = await page.eval(`+document.getElementById('screen').dataset.frame`);
    await sleep(700);
    const f1 = await page.eval(`+document.getElementById('screen').dataset.frame`);
    const st = await page.eval(`document.getElementById('status').textContent`);
    await press(page, '.');
    const stepped = await page.until(`+document.getElementById('screen').dataset.frame === ${f1 + 1}`, 5000);
    await sleep(500);
    const f2 = await page.eval(`+document.getElementById('screen').dataset.frame`);
    await press(page, 's');
    const going = await page.until(`+document.getElementById('screen').dataset.frame > ${f2 + 10}`, 5000);
    check(f0 === f1 && /PAUSED/.test(st) && stepped && f2 === f1 + 1 && going,
          `compare live: s pauses (frame ${f0} stays ${f1}), . steps one frame (${f2}), s goes on`, st);
    await settingsTests(page, 3);
}

const KEY = {
    n: { key: 'n', code: 'KeyN', text: 'n', windowsVirtualKeyCode: 78 },
    ArrowDown: { key: 'ArrowDown', code: 'ArrowDown', windowsVirtualKeyCode: 40 },
    s: { key: 's', code: 'KeyS', text: 's', windowsVirtualKeyCode: 83 },
    '.': { key: '.', code: 'Period', text: '.', windowsVirtualKeyCode: 190 },
    I: { key: 'I', code: 'KeyI', text: 'I', windowsVirtualKeyCode: 73, modifiers: 8 },
    0: { key: '0', code: 'Digit0', text: '0', windowsVirtualKeyCode: 48 },
};
async function press(page, name) {
    await page.send('Input.dispatchKeyEvent', { type: 'keyDown', ...KEY[name] });
    await page.send('Input.dispatchKeyEvent', { type: 'keyUp', ...KEY[name] });
}

async function liveTests(page) {
    await page.send('Emulation.setDeviceMetricsOverride', { width: 800, height: 600, deviceScaleFactor: 2, mobile: false });
    await page.open('');
    const started = await page.until(`/fps/.test(document.getElementById('status').textContent)`, 10000);
    check(started, 'live: the status line comes up');
    await sleep(2500);   // a few seconds of live drawing
    const c = await page.eval(CANVAS_PROBE);
    // The touch buttons show in headless Chromium (no fine pointer), below
    // the canvas: the canvas is the window above them.
    check(c.width === 1600 && c.height === (600 - c.pad) * 2, `live: the canvas is ${c.width}x${c.height} for an ` +
          `800x600 window (${c.pad} of it the touch buttons) at ` +
          `pixel ratio ${c.dpr}`);
    check(c.colours >= 16 && c.crc === c.core, `live: the canvas shows the core's last frame (${c.colours}+ colours, ` +
          `CRC ${c.crc} read back, ${c.core} drawn)`, JSON.stringify(c));
    check(/^Chain2 /.test(c.status), `live: status "${c.status}"`);
    console.log(`     live status at ${c.width}x${c.height}: ${c.status}`);
    // The mouse grabs and throws: pressed on a ball once it lies still,
    // dragged up and to the right, let go. The window's pixels are half the
    // canvas's.
    // The canvas is 1600 x (1200 - 2 pad): the world's 1.5625 pixels a unit
    // would want 1200, so it is fitted to the height and centred across.
    const k = c.height / 768, ox = (c.width - 1024 * k) / 2;
    const css = (p) => ({ x: (ox + p.x * k) / 2, y: (768 - p.y) * k / 2 });
    const under = (q) => page.eval(`(document.elementFromPoint(${q.x}, ${q.y}) || {}).id || ''`);
    let ball = -1, b = null;
    for (let k = 0; k < 50 && ball < 0; k++) {
        await sleep(200);
        for (let i = 0; i < 4 && ball < 0; i++) {
            const p0 = await page.eval(`window.toyPointer(${i})`);
            await sleep(50);
            const p1 = await page.eval(`window.toyPointer(${i})`);
            if (Math.abs(p1.x - p0.x) < 0.5 && Math.abs(p1.y - p0.y) < 0.5 && await under(css(p1)) === 'screen') {
                ball = i;
                b = p1;
            }
        }
    }
    check(ball >= 0, 'live: a ball lies still where the mouse can reach it');
    if (ball >= 0) {
        const { x: cx, y: cy } = css(b);
        const mouse = (type, x, y, buttons) => page.send('Input.dispatchMouseEvent',
            { type, x, y, button: 'left', buttons, clickCount: 1 });
        await mouse('mousePressed', cx, cy, 1);
        const grabbed = await page.until(`window.toyPointer(${ball}).held === ${ball}`, 5000);
        check(grabbed, `live: a mouse press on ball ${ball} (DevTools Input.dispatchMouseEvent) grabs it`,
              JSON.stringify(b));
        for (let k = 1; k <= 10; k++) {
            await mouse('mouseMoved', cx + 12 * k, cy - 12 * k, 1);
            await sleep(30);
        }
        await sleep(300);
        const held = await page.eval(`window.toyPointer(${ball})`);
        await mouse('mouseReleased', cx + 120, cy - 120, 0);
        const letGo = await page.until(`window.toyPointer(${ball}).held === 255`, 5000);
        check(letGo && held.x > b.x + 100 && held.y > b.y + 100,
              `live: dragged, the ball follows the mouse (from ${b.x.toFixed(1)}, ${b.y.toFixed(1)} to ` +
              `${held.x.toFixed(1)}, ${held.y.toFixed(1)}) and is let go`, JSON.stringify(held));
    }
    await press(page, 'n');
    const next = await page.until(`document.getElementById('status').textContent.startsWith('Chain3 ')`, 10000);
    check(next, 'live: the key n (DevTools Input.dispatchKeyEvent) brings the next body, Chain3');
    await press(page, 'ArrowDown');
    const down = await page.until(`document.getElementById('status').textContent.includes('scale 4/5')`, 10000);
    check(down, 'live: the down arrow scales to 4/5');
    const after = await page.eval(CANVAS_PROBE);
    check(after.crc === after.core && after.crc !== c.crc, `live: the canvas changed with them and still shows the ` +
          `core's frame (${after.crc})`, JSON.stringify(after));
    await page.send('Emulation.setDeviceMetricsOverride', { width: 500, height: 700, deviceScaleFactor: 1, mobile: false });
    const resized = await page.until(`document.getElementById('screen').width === 500`, 10000);
    const portrait = await page.eval(CANVAS_PROBE);
    check(resized && portrait.height === 700 - portrait.pad && portrait.crc === portrait.core,
          `live: resized to a 500x700 window, the canvas follows and shows the core's frame`, JSON.stringify(portrait));
    await settingsTests(page, 1);
}

// The settings' controls: a field takes a value the core takes and
// refuses one it does not, with the message shown and the field put back;
// the keys step a setting; the defaults come back marked; every core gets
// each change (cores: how many the page runs).
const SETTINGS_PROBE = `(() => ({ note: document.getElementById('settings-note').textContent,
    refused: document.getElementById('settings-note').classList.contains('refused'),
    passes: document.getElementById('setting-passes').value,
    gravity: document.getElementById('setting-gravity').value,
    changed: document.querySelectorAll('#settings input.changed').length,
    cores: window.toySettings() }))()`;
async function settingsTests(page, cores) {
    const where = cores === 3 ? 'compare live' : 'live';
    const field = (name, value) => page.eval(`(() => { const f = document.getElementById('setting-${name}');
        f.value = '${value}'; f.dispatchEvent(new Event('change')); })()`);
    const s0 = await page.eval(SETTINGS_PROBE);
    check(s0.passes === '10' && s0.gravity === '0.2' && s0.changed === 0 && s0.cores.length === cores,
          `${where}: the settings' fields show the firmware's defaults`, JSON.stringify(s0));
    await field('gravity', '0.35');
    const s1 = await page.eval(SETTINGS_PROBE);
    check(s1.gravity === '0.35' && !s1.refused && s1.changed === 1 && s1.cores.every((c) => c[2] === 3500),
          `${where}: gravity 0.35 typed in its field reaches every core, marked as not the default ("${s1.note}")`,
          JSON.stringify(s1));
    await field('passes', '40');
    const s2 = await page.eval(SETTINGS_PROBE);
    check(s2.refused && s2.note === 'passes 40 refused: the core takes 1 to 32' && s2.passes === '10' &&
          s2.cores.every((c) => c[0] === 10),
          `${where}: passes 40 is refused with the core's range shown, the field put back ("${s2.note}")`,
          JSON.stringify(s2));
    await press(page, 'I');
    await press(page, 'I');
    const s3 = await page.eval(SETTINGS_PROBE);
    check(s3.passes === '12' && s3.cores.every((c) => c[0] === 12), `${where}: the key I steps passes up (12)`,
          JSON.stringify(s3));
    await press(page, '0');
    const s4 = await page.eval(SETTINGS_PROBE);
    check(s4.passes === '10' && s4.gravity === '0.2' && s4.changed === 0 && s4.cores.every((c) => c[0] === 10 && c[2] === 2000),
          `${where}: the key 0 puts the defaults back in every core ("${s4.note}")`, JSON.stringify(s4));
}

// ---- the benchmark (make web-bench): no assertions, the best of five -------
function hostSeconds(bin, args) {
    let best = Infinity;
    for (let k = 0; k < 5; k++) {
        const t0 = process.hrtime.bigint();
        execFileSync(bin, ['--headless', ...args], { stdio: 'ignore' });
        best = Math.min(best, Number(process.hrtime.bigint() - t0) / 1e9);
    }
    return best;
}

async function bench(page, bin) {
    // The demo, drawn at 640x480 on 256 of its frames (the most --crc-at takes).
    const crcs = Array.from({ length: 256 }, (_, i) => 7 * i + 1).join(',');
    const demo = ['--frames', '1800', '--script-file', 'tests/demo.script'];
    let phys = Infinity, draw = Infinity;
    for (let k = 0; k < 5; k++) {
        const r = await page.result(`?demo&crc-at=${crcs}`);
        const m = /physics ([0-9.]+) us\/frame .* draw ([0-9.]+) ms\/frame/.exec(r.timing);
        if (!m) throw new Error(`no timing from the page: ${r.text} ${r.timing}`);
        phys = Math.min(phys, +m[1]);
        draw = Math.min(draw, +m[2]);
    }
    // The host's process start-up is taken out with a one-frame run.
    const start = hostSeconds(bin, ['--frames', '1']);
    const run = hostSeconds(bin, demo);
    const drawn = hostSeconds(bin, [...demo, '--crc-at', crcs]);
    console.log('the demo (1800 frames), best of five   physics us/frame   draw ms/frame (640x480)');
    console.log(`chromium (wasm)                        ${phys.toFixed(2).padStart(16)}   ${draw.toFixed(2).padStart(13)}`);
    console.log(`host (${path.basename(bin)})${' '.repeat(Math.max(1, 32 - path.basename(bin).length))}` +
                `${((run - start) * 1e6 / 1799).toFixed(2).padStart(16)}   ${((drawn - run) * 1e3 / 256).toFixed(2).padStart(13)}`);
    for (const [w, h, dpr] of [[960, 600, 1], [800, 600, 2]]) {
        await page.send('Emulation.setDeviceMetricsOverride', { width: w, height: h, deviceScaleFactor: dpr, mobile: false });
        await page.open('?scene=ragdoll');
        await sleep(5000);
        console.log(`live, ${w}x${h} at pixel ratio ${dpr}: ${await page.eval(`document.getElementById('status').textContent`)}`);
    }
}

// The display's clock, played by the test: requestAnimationFrame and
// document.hidden replaced before the page's script runs, so frames come
// at the times given here, none of them real.
const FAKE_DISPLAY = `(() => {
    let queue = [], hidden = false;
    window.requestAnimationFrame = (cb) => queue.push(cb);
    Object.defineProperty(Document.prototype, 'hidden', { get: () => hidden });
    window.__display = {
        frame(t) { const q = queue; queue = []; q.forEach((cb) => cb(t)); return q.length; },
        hide(h) { hidden = h; document.dispatchEvent(new Event('visibilitychange')); },
    };
})()`;

// Steps the core made while the fake display showed frames at hz for ten
// seconds after a frame at t0 (and a millisecond more, so rounding cannot
// cost a step). What the time before left over is less than a step: 600
// or 601.
async function stepsOver(page, t0, hz) {
    return page.eval(`(() => {
        __display.frame(${t0});
        const before = +document.getElementById('screen').dataset.frame;
        for (let k = 1; k <= 10 * ${hz}; k++) __display.frame(${t0} + k * 1000 / ${hz} + (k === 10 * ${hz} ? 1 : 0));
        return +document.getElementById('screen').dataset.frame - before;
    })()`);
}

async function pacingTests(page) {
    await page.send('Page.enable');
    const { identifier } = await page.send('Page.addScriptToEvaluateOnNewDocument', { source: FAKE_DISPLAY });
    await page.open('');
    await page.until(`/fps/.test(document.getElementById('status').textContent)`, 10000);
    let t = 1000;
    for (const hz of [60, 120, 144, 30]) {
        const n = await stepsOver(page, t, hz);
        check(n === 600 || n === 601, `pacing: ten seconds of a ${hz} Hz display are 600 steps of the toy (${n})`);
        t += 11000;
    }
    const gap = await page.eval(`(() => { const f0 = +document.getElementById('screen').dataset.frame;
        __display.frame(${t - 999}); __display.frame(${t + 60000});
        return +document.getElementById('screen').dataset.frame - f0; })()`);
    // 250 ms are 15 steps; what was left over before may add up to one, and
    // a leftover of nothing may lose one to rounding.
    check(gap >= 14 && gap <= 16, `pacing: after a minute's stall, 250 ms are made up, not the minute (${gap} steps)`);
    const hidden = await page.eval(`(() => { const f0 = +document.getElementById('screen').dataset.frame;
        __display.hide(true);
        let called = 0;
        for (let k = 1; k <= 60; k++) called += __display.frame(${t + 60000} + k * 1000 / 60);
        __display.hide(false);
        for (let k = 0; k <= 60; k++) __display.frame(${t + 70000} + k * 1000 / 60 + (k === 60 ? 1 : 0));
        return [called, +document.getElementById('screen').dataset.frame - f0]; })()`);
    check(hidden[0] <= 1 && (hidden[1] === 60 || hidden[1] === 61), `pacing: hidden for a second, the toy waits; shown again, it goes on ` +
          `at 60 steps a second (${hidden[1]} steps for the two seconds)`, JSON.stringify(hidden));
    await page.send('Page.removeScriptToEvaluateOnNewDocument', { identifier });
}

async function main() {
    const [mode, portFile, file, arg, query] = process.argv.slice(2);
    const [port, wsPath] = fs.readFileSync(portFile, 'utf8').trim().split('\n');
    const cdp = new Session(await connect(`ws://127.0.0.1:${port}${wsPath}`));
    const { targetId } = await cdp.send('Target.createTarget', { url: 'about:blank' });
    const { sessionId } = await cdp.send('Target.attachToTarget', { targetId, flatten: true });
    const page = new Page(cdp, sessionId, file);
    if (mode === 'shot') {
        await page.send('Emulation.setDeviceMetricsOverride', { width: 960, height: 600, deviceScaleFactor: 1, mobile: false });
        await page.open(query || '?scene=ragdoll');
        await sleep(6000);   // Woody on his feet
        const { data } = await page.send('Page.captureScreenshot', { format: 'png' });
        fs.writeFileSync(arg + '.tmp', Buffer.from(data, 'base64'));
        fs.renameSync(arg + '.tmp', arg);
        console.log(`${arg}: ${await page.eval(`document.getElementById('status').textContent`)}`);
    } else if (mode === 'bench') {
        await bench(page, arg);
    } else {
        const wasm = fs.readFileSync(path.join(path.dirname(file), 'core.wasm'));
        const imports = WebAssembly.Module.imports(new WebAssembly.Module(wasm));
        check(imports.length === 1 && imports[0].module === 'env' && imports[0].name === 'rect',
              `the module (${wasm.length} bytes, the core in three scalars) imports only the rectangle flush`,
              JSON.stringify(imports));
        await selfTests(page, arg);
        await compareTests(page, arg);
        await liveTests(page);
        await compareLiveTests(page);
        await pacingTests(page);
        console.log(`${passed} passed, ${failed} failed`);
    }
    cdp.close();
    process.exitCode = failed ? 1 : 0;
}

main().catch((e) => {
    console.log(`FAIL ${e.message}`);
    console.log(`${passed} passed, ${failed + 1} failed`);
    process.exit(1);
});

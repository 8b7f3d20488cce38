// The case pages' replay and read-out plots in a real browser (headless Chromium, software
// WebGL): a report of the paper's step case (planar, orthographic), the spatial arm
// (perspective) and a UR5-like arm drawn with an OBJ mesh (meshed-arm/) is made by the program; each case page must load without a console error or an
// exception, show its replay and plots, draw at the frames' camera what the OSMesa frame of the
// same instant shows (within kMeanTolerance and kOverTolerance, and farther than that from the
// frame of another instant), read out at a slider position the joint angles and torques of
// trace.csv's row of that instant, and read on hover the values of trace.csv's row under the
// pointer; and the index's system views, each drawn at its picture's camera as the picture
// shows it, turned by a drag. Usage: node replay-browser-test.js SPACEARM CHROMIUM SCENARIO_DIR WORK_DIR
"use strict";
const { execFileSync } = require("child_process");
const fs = require("fs");
const path = require("path");
const { Browser } = require("./cdp.js");
const png = require("./png.js");

const [spacearm, chromium, scenarios, work] = process.argv.slice(2);
// Mean absolute RGB difference (0..255) and share of pixels off by more than kBig levels between
// the replay's canvas and the OSMesa frame: measured 1.46 and 0.38 % (paper-step), 1.00 and 0.16 %
// (spatial arm; docs/replay.md); the frame of another instant is 6.0 and 3.7 %, 7.0 and 4.2 % away.
const kMeanTolerance = 3.0, kBig = 64, kOverTolerance = 0.02;

let failures = 0;
function check(ok, what) {
  console.log((ok ? "ok     " : "FAILED ") + what);
  if (!ok) ++failures;
}

function readTrace(file) {
  const lines = fs.readFileSync(file, "utf8").trim().split("\n");
  const names = lines[0].split(",");
  return { names, rows: lines.slice(1).map((l) => l.split(",").map(Number)) };
}

function near(shown, exact) {
  // The page shows 5 significant digits of a float32, or 4 in exponent form (below 1e-3, as the
  // meshed arm's small errors and torques are): half a unit of the last one, and a little more.
  const rel = exact !== 0 && Math.abs(exact) < 1e-3 ? 5.1e-4 : 6e-5;
  return Math.abs(shown - exact) <= rel * Math.abs(exact) + 1e-12;
}

async function evaluate(page, expression) {
  const r = await page.send("Runtime.evaluate", { expression, returnByValue: true, awaitPromise: true });
  if (r.exceptionDetails) throw new Error(expression + ": " + r.exceptionDetails.text + " " + JSON.stringify(r.exceptionDetails.exception || {}));
  return r.result.value;
}

async function open(browser, file, errors) {
  const page = await browser.page(1400, 1000);
  browser.on((m) => {
    if (m.sessionId !== page.sessionId) return;
    if (m.method === "Runtime.exceptionThrown") errors.push("exception: " + m.params.exceptionDetails.text + " " + JSON.stringify(m.params.exceptionDetails.exception || {}));
    if (m.method === "Runtime.consoleAPICalled" && (m.params.type === "error" || m.params.type === "warning"))
      errors.push("console." + m.params.type + ": " + m.params.args.map((a) => a.value || a.description).join(" "));
    if (m.method === "Log.entryAdded" && m.params.entry.level === "error") errors.push("log: " + m.params.entry.text);
  });
  const loaded = new Promise((resolve) => browser.on((m) => { if (m.sessionId === page.sessionId && m.method === "Page.loadEventFired") resolve(); }));
  await page.send("Page.navigate", { url: "file://" + file });
  await loaded;
  return page;
}

// The replay at slider position k: the row it shows and its read-out, against trace.csv.
async function checkSlider(page, trace, k, label) {
  const r = await evaluate(page, `(() => { const s = document.querySelector('#replay .replay-time');
    s.value = '${k}'; s.dispatchEvent(new Event('input'));
    const cells = [...document.querySelectorAll('#replay .replay-readout tbody tr')].map((tr) => [...tr.cells].slice(1).map((c) => Number(c.textContent)));
    return { row: Number(document.getElementById('replay').dataset.row), cells, symbol: spacearmReplay.data.torque_symbol,
             cursor: window.spacearmPlots.length ? spacearmPlots[0].cursor : null, t: spacearmReplay.time() }; })()`);
  const row = trace.rows[r.row], col = (n) => trace.names.indexOf(n);
  let ok = r.cells.length > 0;
  r.cells.forEach((c, j) => {
    ok = ok && near(c[0], row[col("q" + (j + 2))]) && near(c[1], row[col(r.symbol + (j + 2))]);
  });
  check(ok, `${label}: slider at ${k} reads trace.csv row ${r.row} (t = ${row[0]} s): q and ${r.symbol} of ${r.cells.length} joints`);
  check(r.cursor === r.t, `${label}: the plots' time line follows the replay (t = ${r.t} s)`);
  return { row: r.row, t: row[0] };
}

// The canvas at the frames' size and camera against `spacearm frame` at the instant.
async function checkPicture(page, caseDir, t, other, label, controller) {
  const shot = await evaluate(page, `(() => { const d = spacearmReplay.data, f = d.frame;
    document.querySelector('#replay .replay-reset').click();
    spacearmReplay.resize(d.views.length * f.width + (d.views.length - 1) * f.gap);
    return { url: spacearmReplay.canvas.toDataURL('image/png'), band: f.band, height: f.height }; })()`);
  const canvas = png.decode(Buffer.from(shot.url.split(",")[1], "base64"));
  const frameAt = (time, name) => {
    const out = path.join(work, name);
    execFileSync(spacearm, ["frame", caseDir, "--time", String(time), "--controller", controller, "--out", out, "-q"]);
    return png.decode(fs.readFileSync(out));
  };
  const same = frameAt(t, path.basename(caseDir) + "-same.png"), away = frameAt(other, path.basename(caseDir) + "-other.png");
  const h = Math.min(canvas.height, shot.height - shot.band);
  const d = png.difference(canvas, 0, 0, same, 0, shot.band, canvas.width, h, kBig);
  const e = png.difference(canvas, 0, 0, away, 0, shot.band, canvas.width, h, kBig);
  fs.writeFileSync(path.join(work, path.basename(caseDir) + "-replay.png"), Buffer.from(shot.url.split(",")[1], "base64"));
  check(canvas.width === same.width && d.mean <= kMeanTolerance && d.over <= kOverTolerance,
        `${label}: replay at t = ${t} s vs the frame: mean ${d.mean.toFixed(2)}, ${(100 * d.over).toFixed(2)} % off by > ${kBig} (${canvas.width} x ${h} px)`);
  check(e.mean > kMeanTolerance || e.over > kOverTolerance,
        `${label}: ... and vs the frame at t = ${other} s: mean ${e.mean.toFixed(2)}, ${(100 * e.over).toFixed(2)} % (must exceed the tolerance)`);
}

// A task run's replay data: its target and desired path (at the replay's rows) as trace.csv has
// them, and the marks drawn of them (the frames' dashes and X) present.
async function checkTask(page, trace, label) {
  const t = await evaluate(page, `(() => { const d = spacearmReplay.data; return d.task ? { target: d.task.target,
    desired: Array.from(SpacearmReplay.floats(d.task.desired)), rows: d.rows, path: SpacearmReplay.floats(d.task.path).length,
    cross: SpacearmReplay.floats(d.task.cross).length } : null; })()`);
  if (!t) return check(false, `${label}: the replay holds the task`);
  const col = (n) => trace.names.indexOf(n), last = trace.rows[trace.rows.length - 1];
  let ok = t.desired.length === 3 * t.rows.length;
  t.rows.forEach((r, i) => ["ee_d_x", "ee_d_y", "ee_d_z"].forEach((c, k) => {
    ok = ok && Math.abs(t.desired[3 * i + k] - trace.rows[r][col(c)]) <= 1e-6 * (1 + Math.abs(trace.rows[r][col(c)]));
  }));
  const target = ["ee_d_x", "ee_d_y", "ee_d_z"].map((c) => last[col(c)]);
  ok = ok && t.target.every((v, k) => Math.abs(v - target[k]) <= 1e-9 * (1 + Math.abs(target[k])));
  check(ok && t.path >= 6 && t.cross === 12, `${label}: the replay's task: target (${t.target.map((v) => v.toFixed(4)).join(", ")}) and ` +
        `the desired path at ${t.rows.length} instants as trace.csv has them; ${t.path / 6} dashes, an X of 2 strokes`);
}

// A real pointer move over the first plot at time `at`: its read-out against trace.csv's row.
async function checkHover(page, trace, at, label) {
  const p = await evaluate(page, `(() => { const p = spacearmPlots[0]; p.canvas.scrollIntoView({block: 'center'});
    const r = p.canvas.getBoundingClientRect(); return { left: r.left, top: r.top, height: r.height, x: p.x(${at}), rows: JSON.parse(document.querySelector('script.plot-data').textContent).rows }; })()`);
  await page.send("Input.dispatchMouseEvent", { type: "mouseMoved", x: p.left + p.x, y: p.top + p.height / 2 });
  const text = await evaluate(page, `(() => { const r = spacearmPlots[0].read; return { text: r.textContent, index: Number(r.dataset.index) }; })()`);
  const row = Math.min(p.rows[0] + text.index * p.rows[1], p.rows[2]);
  const values = {};
  text.text.split(/\s{2,}/).forEach((part) => { const m = /^(\S+) = (\S+)/.exec(part); if (m) values[m[1]] = Number(m[2]); });
  let ok = Object.keys(values).length > 1 && Math.abs(values.t - at) < 0.1;
  Object.keys(values).forEach((name) => { ok = ok && near(values[name], trace.rows[row][trace.names.indexOf(name)]); });
  check(ok, `${label}: hover at t = ${at} s reads trace.csv row ${row}: ${text.text}`);
}

// A system view's canvas at `w` CSS px, as a decoded PNG.
async function viewShot(page, k, w) {
  const url = await evaluate(page, `(() => { const s = spacearmSystemViews[${k}]; if (${w}) s.resize(${w}); return s.canvas.toDataURL('image/png'); })()`);
  return { png: png.decode(Buffer.from(url.split(",")[1], "base64")), bytes: Buffer.from(url.split(",")[1], "base64") };
}

// A system view's labels: each dot's centre on the page (relative to the canvas) and where the
// view's camera, its matrices applied by hand, puts its body's centre of mass; and the texts.
async function labelsAt(page, k) {
  return evaluate(page, `(() => { const s = spacearmSystemViews[${k}], c = s.canvas.getBoundingClientRect(), m = s.camera;
    m.updateMatrixWorld();
    return s.labels().map((l, i) => { const r = l.dot.getBoundingClientRect(), a = s.data.labels[i][1];
      const v = new THREE.Vector4(a[0], a[1], a[2], 1).applyMatrix4(m.matrixWorldInverse).applyMatrix4(m.projectionMatrix);
      return { text: l.text.textContent, shown: !l.dot.hidden, x: r.left + r.width / 2 - c.left, y: r.top + r.height / 2 - c.top,
               px: (v.x / v.w + 1) / 2 * c.width, py: (1 - v.y / v.w) / 2 * c.height }; }); })()`);
}

// The labels name the picture's bodies (its alt text lists them), and after the camera has
// turned each shown dot is within 1.5 px of its body's projected centre of mass, and they moved.
async function checkLabels(page, k, label, before) {
  const after = await labelsAt(page, k);
  const alt = await evaluate(page, `spacearmSystemViews[${k}].figure.parentNode.querySelector('img').getAttribute('alt')`);
  const named = after.length > 1 && after.every((l) => alt.includes(l.text));
  const shown = after.filter((l) => l.shown);
  const worst = Math.max(...shown.map((l) => Math.hypot(l.x - l.px, l.y - l.py)));
  const moved = Math.max(...after.map((l, i) => Math.hypot(l.x - before[i].x, l.y - before[i].y)));
  check(named && shown.length > 1 && worst <= 1.5 && moved > 5,
        `${label}: ${after.length} labels named as the picture's (${after.map((l) => l.text).join(", ")}); turned, ${shown.length} shown, ` +
        `each dot within ${worst.toFixed(2)} px of its projected centre of mass (at most 1.5); they moved up to ${moved.toFixed(0)} px`);
}

// The index's system views: shown, each drawn at its picture's size and camera as the picture's
// view (within the replay's tolerances, the labels' leader lines over it included), non-blank,
// and farther than that once a real drag has turned it.
async function checkSystemViews(browser, out, systems) {
  const errors = [];
  const page = await open(browser, path.join(out, "index.html"), errors);
  const views = await evaluate(page, `(() => { const f = [...document.querySelectorAll('figure.system-view')];
    return { figures: f.length, shown: f.filter((x) => !x.hidden).length, views: (window.spacearmSystemViews || []).map((s) => ({
      still: s.figure.parentNode.querySelector('img').getAttribute('src'), x: s.data.still_view_x, width: s.data.frame.width,
      height: s.data.frame.height, background: s.data.background, meshes: (s.data.meshes || []).length,
      bytes: s.figure.querySelector('.system-view-data').textContent.length })) }; })()`);
  check(views.figures === systems && views.shown === systems && views.views.length === systems,
        `index: ${views.shown} of ${views.figures} system views shown (${systems} systems)`);
  for (let k = 0; k < views.views.length; ++k) {
    const v = views.views[k], label = `index: system view of ${v.still}`;
    await evaluate(page, `spacearmSystemViews[${k}].reset()`);
    const shot = await viewShot(page, k, v.width), canvas = shot.png;
    fs.writeFileSync(path.join(work, `system-view-${k}.png`), shot.bytes);
    const still = png.decode(fs.readFileSync(path.join(out, v.still)));
    const h = Math.min(canvas.height, still.height);
    const d = png.difference(canvas, 0, 0, still, v.x, 0, canvas.width, h, kBig);
    check(canvas.width === v.width && canvas.height === v.height && d.mean <= kMeanTolerance && d.over <= kOverTolerance,
          `${label} vs the picture's view: mean ${d.mean.toFixed(2)}, ${(100 * d.over).toFixed(2)} % off by > ${kBig} (${canvas.width} x ${h} px; data ${v.bytes} bytes, ${v.meshes} mesh(es))`);
    const bg = v.background.map((c) => Math.round(255 * c));
    let drawn = 0;
    for (let i = 0; i < canvas.width * canvas.height; ++i)
      if (Math.max(...[0, 1, 2].map((c) => Math.abs(canvas.rgba[4 * i + c] - bg[c]))) > kBig) ++drawn;
    check(drawn > 0.02 * canvas.width * canvas.height, `${label}: ${(100 * drawn / (canvas.width * canvas.height)).toFixed(1)} % of the canvas off the background by > ${kBig}`);
    const before = await labelsAt(page, k);
    // A real drag (pointer events from the mouse) turns the camera: the picture's view no more.
    const r = await evaluate(page, `(() => { const c = spacearmSystemViews[${k}].canvas; c.scrollIntoView({block: 'center'});
      const b = c.getBoundingClientRect(); return { x: b.left + b.width / 2, y: b.top + b.height / 2 }; })()`);
    const mouse = (type, x, buttons) => page.send("Input.dispatchMouseEvent", { type, x, y: r.y, button: "left", buttons, clickCount: 1 });
    await mouse("mousePressed", r.x, 1);
    for (let step = 1; step <= 6; ++step) await mouse("mouseMoved", r.x + 25 * step, 1);
    await mouse("mouseReleased", r.x + 150, 0);
    const turned = (await viewShot(page, k, 0)).png;
    await checkLabels(page, k, label, before);
    const e = png.difference(turned, 0, 0, still, v.x, 0, canvas.width, h, kBig);
    check(e.mean > kMeanTolerance || e.over > kOverTolerance,
          `${label}: turned by a 150 px drag: mean ${e.mean.toFixed(2)}, ${(100 * e.over).toFixed(2)} % (must exceed the tolerance)`);
  }
  check(errors.length === 0, `index: no console error or exception${errors.length ? ": " + errors.join("; ") : ""}`);
}

async function main() {
  fs.rmSync(work, { recursive: true, force: true });
  fs.mkdirSync(work, { recursive: true });
  const out = path.join(work, "report");
  const meshed = path.join(__dirname, "meshed-arm", "ur5-meshed-step.toml");
  execFileSync(spacearm, ["report", path.join(scenarios, "paper-step.toml"), path.join(scenarios, "spatial-arm-step.toml"),
                          meshed, path.join(scenarios, "arm7-reach.toml"), "--out", out, "--no-animation", "--no-model-section", "--jobs", "2", "-q"]);
  const browser = new Browser(chromium, 1400, 1000);
  try {
    for (const [name, k, other, hover, controller] of [["paper-step", 24, 0, 2.0, "fsmpid"], ["spatial-arm-step", 40, 0, 2.0, "fsmpid"],
                                                       ["ur5-meshed-step", 240, 0, 1.0, "fsmpid"], ["arm7-reach", 120, 0, 1.0, "gjm-rmrc"]]) {
      const errors = [];
      const page = await open(browser, path.join(out, name, "index.html"), errors);
      const shown = await evaluate(page, `({ replay: !document.getElementById('replay').hidden, plots: spacearmPlots.length })`);
      check(shown.replay && shown.plots >= 5, `${name}: the replay is shown and ${shown.plots} read-out plots`);
      const trace = readTrace(path.join(out, name, controller, "trace.csv"));
      const at = await checkSlider(page, trace, k, name);
      await checkPicture(page, path.join(out, name), at.t, other, name, controller);
      if (name === "arm7-reach") await checkTask(page, trace, name);
      if (name === "ur5-meshed-step") {
        // One OBJ file on two links, drawn for the arm and its desired pose's ghost: held once, four solids.
        const m = await evaluate(page, `(() => { const d = spacearmReplay.data; return { meshes: (d.meshes || []).length,
          solids: d.views.reduce((n, v) => n + v.solids.filter((s) => s[0] === 'mesh' && s[6].mesh === 0).length, 0),
          bytes: document.getElementById('replay-data').textContent.length }; })()`);
        check(m.meshes === 1 && m.solids === 4, `${name}: the replay holds ${m.meshes} mesh, drawn by ${m.solids} solids (replay data ${m.bytes} bytes)`);
      }
      await checkHover(page, trace, hover, name);
      check(errors.length === 0, `${name}: no console error or exception${errors.length ? ": " + errors.join("; ") : ""}`);
    }
    await checkSystemViews(browser, out, 3);  // the spatial arm, the meshed UR5 and the 7-joint arm: the paper's own system has no picture
  } finally {
    await browser.close();
  }
  console.log(failures ? `${failures} check(s) failed` : "all checks passed");
  process.exit(failures ? 1 : 0);
}

main().catch((e) => { console.error("replay-browser-test: " + e.stack); process.exit(2); });

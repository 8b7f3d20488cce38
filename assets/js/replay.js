// The case page's interactive replay: the arm frames' own scenes drawn with three.js r111 from
// the run's poses, with a time slider, play/pause, speed, an orbit camera and the read-out of the
// joint angles and torques at the instant; and the index's system views, one-instant replays of
// the systems' pictures (docs/replay.md). Without WebGL they stay hidden.
(function () {
  "use strict";

  function floats(b64) {
    var s = atob(b64), u = new Uint8Array(s.length);
    for (var i = 0; i < s.length; ++i) u[i] = s.charCodeAt(i);
    return new Float32Array(u.buffer);
  }

  function hasWebGL() {
    try {
      var c = document.createElement("canvas");
      return !!(window.WebGLRenderingContext && (c.getContext("webgl") || c.getContext("experimental-webgl")));
    } catch (e) {
      return false;
    }
  }

  function color(c) {
    return new THREE.Color(c[0], c[1], c[2]);
  }

  // Scene.h's unit shapes: box [-1,1]^3, cylinder of radius 1 along y in [-1,1], sphere of
  // radius 1, cone of base radius 1 at y = 0 with its apex at y = 1.
  var geometries = {};
  function unitGeometry(shape) {
    if (geometries[shape]) return geometries[shape];
    var g = null;
    if (shape === "box") g = new THREE.BoxBufferGeometry(2, 2, 2);
    if (shape === "cylinder") g = new THREE.CylinderBufferGeometry(1, 1, 2, 48);
    if (shape === "sphere") g = new THREE.SphereBufferGeometry(1, 40, 24);
    if (shape === "cone") {
      g = new THREE.ConeBufferGeometry(1, 1, 48);
      g.translate(0, 0.5, 0);
    }
    geometries[shape] = g;
    return g;
  }

  // The grid of Scene.h: lines every spacing on the plane normal to axis `normal` at `offset`,
  // every major_every-th darker, the two world axes darker still, over what the frames' camera
  // sees of the plane (GridLayout.cpp: the box of where the view's corner rays meet it, or of
  // their far ends for rays that miss it), as the frames draw it.
  function gridLines(g, c) {
    if (!(g.spacing > 0)) return null;
    var a = (g.normal + 1) % 3, b = (g.normal + 2) % 3, pos = [], col = [];
    var cam = makeCamera(c), lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    cam.updateMatrixWorld();
    var inv = new THREE.Matrix4().getInverse(new THREE.Matrix4().multiplyMatrices(cam.projectionMatrix, cam.matrixWorldInverse));
    for (var corner = 0; corner < 4; ++corner) {
      var x = corner & 1 ? 1 : -1, y = corner & 2 ? 1 : -1;
      var pn = new THREE.Vector3(x, y, -1).applyMatrix4(inv), pf = new THREE.Vector3(x, y, 1).applyMatrix4(inv);
      var n = [pn.x, pn.y, pn.z], f = [pf.x, pf.y, pf.z], dn = f[g.normal] - n[g.normal];
      var t = Math.abs(dn) > 1e-12 ? (g.offset - n[g.normal]) / dn : -1;
      var p = t >= 0 && t <= 1 ? [0, 1, 2].map(function (k) { return n[k] + t * (f[k] - n[k]); }) : f;
      for (var k = 0; k < 3; ++k) { lo[k] = Math.min(lo[k], p[k]); hi[k] = Math.max(hi[k], p[k]); }
    }
    var span = Math.max(hi[a] - lo[a], hi[b] - lo[b]), step = g.spacing;
    while (span / step > 400) step *= 2;
    function range(k) { return [Math.floor(lo[k] / step), Math.ceil(hi[k] / step)]; }
    var ra = range(a), rb = range(b);
    function line(k, i, other, r) {
      var c = i === 0 ? g.axis : (i % g.major_every === 0 ? g.major : g.minor);
      for (var e = 0; e < 2; ++e) {
        var p = [0, 0, 0];
        p[g.normal] = g.offset;
        p[k] = i * step;
        p[other] = (e === 0 ? r[0] : r[1]) * step;
        pos.push(p[0], p[1], p[2]);
        col.push(c[0], c[1], c[2]);
      }
    }
    for (var i = ra[0]; i <= ra[1]; ++i) line(a, i, b, rb);
    for (var j = rb[0]; j <= rb[1]; ++j) line(b, j, a, ra);
    var geo = new THREE.BufferGeometry();
    geo.setAttribute("position", new THREE.Float32BufferAttribute(pos, 3));
    geo.setAttribute("color", new THREE.Float32BufferAttribute(col, 3));
    var lines = new THREE.LineSegments(geo, new THREE.LineBasicMaterial({ vertexColors: THREE.VertexColors }));
    lines.renderOrder = -1;
    return lines;
  }

  function material(c, opacity, light, twoSided) {
    var s = light.specular;
    return new THREE.MeshPhongMaterial({
      color: color(c), specular: new THREE.Color(s, s, s), shininess: light.shininess,
      transparent: opacity < 1, opacity: opacity, depthWrite: opacity >= 1,
      side: twoSided ? THREE.DoubleSide : THREE.FrontSide
    });
  }

  // The URDF visuals' meshes (ArmReplay's table), each one geometry however many solids draw it.
  function meshGeometries(d) {
    return (d.meshes || []).map(function (m) {
      var g = new THREE.BufferGeometry();
      g.setAttribute("position", new THREE.BufferAttribute(floats(m.positions), 3));
      g.setAttribute("normal", new THREE.BufferAttribute(floats(m.normals), 3));
      if (m.indices) g.setIndex(new THREE.BufferAttribute(new Uint32Array(floats(m.indices)), 1));
      return g;
    });
  }

  // One view's three.js scene: its solids (their matrices set per instant), C0's lines, the
  // grid, the light, a task's desired path and target, and the end-effector's path.
  function buildView(d, view) {
    var scene = new THREE.Scene();
    scene.background = color(d.background);
    scene.add(new THREE.AmbientLight(0xffffff, d.light.ambient));
    var sun = new THREE.DirectionalLight(0xffffff, d.light.diffuse);
    sun.position.set(d.light.to_light[0], d.light.to_light[1], d.light.to_light[2]);
    scene.add(sun);
    var grid = gridLines(d.grid, d.camera);
    if (grid) scene.add(grid);
    if (!d.meshGeometries) d.meshGeometries = meshGeometries(d);
    var meshes = view.solids.map(function (s) {
      var extra = s[6] || {}, g = s[0] === "mesh" ? d.meshGeometries[extra.mesh] : unitGeometry(s[0]);
      if (!g) return null;  // a mesh over the replay's cap (the page says so)
      var m = new THREE.Mesh(g, material(s[1], s[2], d.light, extra.two_sided));
      var c = s[5];
      m.matrixAutoUpdate = false;
      m.leader = s[4];
      m.relative = new THREE.Matrix4().set(c[0], c[3], c[6], c[9], c[1], c[4], c[7], c[10],
                                           c[2], c[5], c[8], c[11], 0, 0, 0, 1);
      if (s[2] < 1) m.renderOrder = 1 + s[3];
      scene.add(m);
      return m;
    });
    var ends = floats(view.lines);
    if (ends.length) {
      var lg = new THREE.BufferGeometry();
      lg.setAttribute("position", new THREE.BufferAttribute(ends, 3));
      var marker = new THREE.LineSegments(lg, new THREE.LineBasicMaterial({ color: color(view.line_color), depthTest: false }));
      marker.renderOrder = 10;
      scene.add(marker);
    }
    if (d.task) {
      // The task's desired path (dashed) and target (an X), the frames' segments, depth-tested.
      [d.task.path, d.task.cross].forEach(function (b64) {
        var tg = new THREE.BufferGeometry();
        tg.setAttribute("position", new THREE.BufferAttribute(floats(b64), 3));
        scene.add(new THREE.LineSegments(tg, new THREE.LineBasicMaterial({ color: color(d.task.color) })));
      });
    }
    var path = null;
    if (d.eePoints.length) {
      var pg = new THREE.BufferGeometry();
      pg.setAttribute("position", new THREE.BufferAttribute(d.eePoints, 3));
      path = new THREE.Line(pg, new THREE.LineBasicMaterial({ color: 0xc0392b }));
      scene.add(path);
    }
    return { scene: scene, meshes: meshes, leaders: view.leaders, poses: floats(view.poses), path: path };
  }

  // Each leader's rigid frame at instant i (position, quaternion), then each solid's transform:
  // its leader's frame times its own constant one.
  function setInstant(v, i) {
    var frames = [], p = v.poses, one = new THREE.Vector3(1, 1, 1);
    for (var k = 0; k < v.leaders; ++k) {
      var o = (i * v.leaders + k) * 7;
      frames.push(new THREE.Matrix4().compose(new THREE.Vector3(p[o], p[o + 1], p[o + 2]),
        new THREE.Quaternion(p[o + 3], p[o + 4], p[o + 5], p[o + 6]), one));
    }
    v.meshes.forEach(function (mesh) {
      if (!mesh) return;
      mesh.matrix.multiplyMatrices(frames[mesh.leader], mesh.relative);
      mesh.matrixWorldNeedsUpdate = true;
    });
    if (v.path) v.path.geometry.setDrawRange(0, i + 1);
  }

  function vec3(a) {
    return new THREE.Vector3(a[0], a[1], a[2]);
  }

  // The frames' camera (graphics/render/Camera.h) as three.js's.
  function makeCamera(c) {
    var cam;
    if (c.projection === "orthographic") {
      var h = c.half_height, w = h * c.aspect;
      cam = new THREE.OrthographicCamera(-w, w, h, -h, c.near, c.far);
    } else {
      cam = new THREE.PerspectiveCamera(c.fov_y_deg, c.aspect, c.near, c.far);
    }
    cam.position.copy(vec3(c.eye));
    cam.up.copy(vec3(c.up));
    cam.lookAt(vec3(c.target));
    cam.updateProjectionMatrix();
    return cam;
  }

  // Drag turns the camera about its target, shift-drag pans, the wheel zooms; the same camera
  // for both views, as the frames have.
  function orbitControl(canvas, cam, target, viewHeight, redraw) {
    var last = null;
    function turn(dx, dy) {
      var offset = cam.position.clone().sub(target), up = cam.up.clone().normalize();
      offset.applyQuaternion(new THREE.Quaternion().setFromAxisAngle(up, -dx * 0.008));
      var right = new THREE.Vector3().crossVectors(offset, up).normalize();
      var q = new THREE.Quaternion().setFromAxisAngle(right, dy * 0.008);
      offset.applyQuaternion(q);
      up.applyQuaternion(q);
      cam.position.copy(target).add(offset);
      cam.up.copy(up);
      cam.lookAt(target);
    }
    function pan(dx, dy) {
      var offset = cam.position.clone().sub(target), perPixel;
      if (cam.isOrthographicCamera) perPixel = (cam.top - cam.bottom) / cam.zoom / viewHeight();
      else perPixel = 2 * offset.length() * Math.tan(cam.fov * Math.PI / 360) / viewHeight();
      var up = cam.up.clone().normalize(), right = new THREE.Vector3().crossVectors(offset, up).normalize();
      var move = right.multiplyScalar(dx * perPixel).add(up.multiplyScalar(dy * perPixel));
      cam.position.add(move);
      target.add(move);
      cam.lookAt(target);
    }
    canvas.addEventListener("pointerdown", function (e) {
      last = { x: e.clientX, y: e.clientY };
      canvas.setPointerCapture(e.pointerId);
    });
    canvas.addEventListener("pointermove", function (e) {
      if (!last) return;
      var dx = e.clientX - last.x, dy = e.clientY - last.y;
      last = { x: e.clientX, y: e.clientY };
      if (e.shiftKey) pan(dx, dy); else turn(dx, dy);
      redraw();
    });
    canvas.addEventListener("pointerup", function () { last = null; });
    canvas.addEventListener("wheel", function (e) {
      e.preventDefault();
      var f = Math.exp(-e.deltaY * 0.0015);
      if (cam.isOrthographicCamera) {
        cam.zoom *= f;
        cam.updateProjectionMatrix();
      } else {
        cam.position.copy(target).add(cam.position.clone().sub(target).multiplyScalar(1 / f));
      }
      redraw();
    }, { passive: false });
  }

  // The views side by side in the renderer's canvas, each vw x vh CSS px, `gap` apart on the
  // frames' gap colour, all through one camera (the page's replay and the index's system views).
  function drawViews(renderer, views, camera, vw, vh, gap) {
    var size = renderer.getSize(new THREE.Vector2());
    renderer.setScissorTest(false);
    renderer.setViewport(0, 0, size.x, size.y);
    renderer.setClearColor(0xd6d9de, 1);  // the frames' gap between the views
    renderer.clear();
    renderer.setScissorTest(true);
    views.forEach(function (v, k) {
      var x = Math.round(k * (vw + gap));
      renderer.setViewport(x, 0, Math.round(vw), vh);
      renderer.setScissor(x, 0, Math.round(vw), vh);
      renderer.render(v.scene, camera);
    });
  }

  // Baselines for labels wanted at `want` (ascending), at least `step` apart, within [lo, hi]
  // where they fit (SystemPicture.cpp's spreadOut).
  function spreadOut(want, step, lo, hi) {
    var y = want.slice();
    for (var i = 0; i < y.length; ++i) y[i] = Math.max(y[i], i ? y[i - 1] + step : lo);
    for (var j = y.length - 1; j >= 0; --j) y[j] = Math.min(y[j], j + 1 < y.length ? y[j + 1] - step : hi);
    for (var k = 0; k < y.length; ++k) y[k] = Math.max(y[k], k ? y[k - 1] + step : lo);
    return y;
  }

  // The bodies' names over a system view, as HTML (sharp at any zoom), as the picture names them:
  // a dot on each body's centre of mass, projected with the view's camera at every draw so that
  // it follows a turn or a zoom; the bodies left of the view's middle named in a column left of
  // their leftmost dot, the others right of their rightmost, each column in the order of the
  // dots' heights, a line and a bit apart, with a leader line from the name to its dot.
  function bodyLabels(canvas, labels) {
    var stage = document.createElement("div"), layer = document.createElement("div");
    var svg = document.createElementNS("http://www.w3.org/2000/svg", "svg");
    stage.className = "system-view-stage";
    stage.style.cssText = "position: relative; width: max-content; max-width: 100%;";
    canvas.parentNode.insertBefore(stage, canvas);
    stage.appendChild(canvas);
    layer.className = "system-view-labels";
    layer.style.cssText = "position: absolute; left: 0; top: 0; right: 0; bottom: 0; overflow: hidden; pointer-events: none;";
    svg.style.cssText = "position: absolute; left: 0; top: 0; width: 100%; height: 100%;";
    layer.appendChild(svg);
    stage.appendChild(layer);
    var items = labels.map(function (l) {
      var dot = document.createElement("span"), text = document.createElement("span");
      var line = document.createElementNS("http://www.w3.org/2000/svg", "line");
      line.setAttribute("stroke", "#6b6e76");
      line.setAttribute("stroke-width", "1");
      svg.appendChild(line);
      dot.className = "system-view-dot";
      dot.style.cssText = "position: absolute; width: 5px; height: 5px; margin: -2.5px 0 0 -2.5px; border-radius: 50%; background: #34363c;";
      text.className = "system-view-label";
      text.textContent = l[0];
      text.style.cssText = "position: absolute; font-size: 11px; line-height: 14px; padding: 0 3px; white-space: nowrap; color: #34363c; background: rgba(251, 251, 250, 0.8); border-radius: 2px;";
      layer.appendChild(dot);
      layer.appendChild(text);
      return { dot: dot, text: text, line: line, at: vec3(l[1]), x: 0, y: 0 };
    });
    return function place(camera, w, h) {
      var sides = [[], []];
      items.forEach(function (it) {
        var p = it.at.clone().project(camera);
        it.x = (p.x + 1) / 2 * w;
        it.y = (1 - p.y) / 2 * h;
        var shown = p.z > -1 && p.z < 1 && it.x >= 0 && it.x <= w && it.y >= 0 && it.y <= h;
        it.dot.hidden = it.text.hidden = !shown;
        it.line.style.display = shown ? "" : "none";
        it.dot.style.left = it.x + "px";
        it.dot.style.top = it.y + "px";
        if (shown) sides[it.x < w / 2 ? 0 : 1].push(it);
      });
      sides.forEach(function (side, right) {
        if (!side.length) return;
        side.sort(function (a, b) { return a.y - b.y; });
        var edge = right ? Math.max.apply(null, side.map(function (it) { return it.x; })) + 14
                         : Math.min.apply(null, side.map(function (it) { return it.x; })) - 14;
        var y = spreadOut(side.map(function (it) { return it.y; }), 16, 8, h - 8);
        side.forEach(function (it, i) {
          it.text.style.top = (y[i] - 7) + "px";
          it.text.style.left = right ? edge + "px" : "";
          it.text.style.right = right ? "" : (w - edge) + "px";
          it.line.setAttribute("x1", it.x);
          it.line.setAttribute("y1", it.y);
          it.line.setAttribute("x2", edge);
          it.line.setAttribute("y2", y[i]);
        });
      });
      return items;
    };
  }

  function fmt(v) {
    if (!isFinite(v)) return "\u2014";
    if (v !== 0 && Math.abs(v) < 1e-3) return v.toExponential(3);
    return v.toPrecision(5);
  }

  // The read-out's table: a row per joint, its angle and torque at the instant.
  function readout(table, d) {
    var n = Math.round(d.qs.length / d.t.length), cells = [];  // joint names may be absent
    var head = table.createTHead().insertRow();
    ["Joint", "q (rad)", (d.torque_symbol || "\u03c4") + " (N\u00b7m)"].forEach(function (h) {
      var th = document.createElement("th");
      th.scope = "col";
      th.textContent = h;
      head.appendChild(th);
    });
    var body = table.createTBody();
    for (var k = 0; k < n; ++k) {
      var row = body.insertRow(), th = document.createElement("th");
      th.scope = "row";
      th.textContent = (k + 2) + (d.joints[k] ? " " + d.joints[k] : "");
      row.appendChild(th);
      cells.push([row.insertCell(), row.insertCell()]);
    }
    return function (i) {
      for (var k = 0; k < n; ++k) {
        cells[k][0].textContent = fmt(d.qs[i * n + k]);
        cells[k][1].textContent = d.taus.length ? fmt(d.taus[i * n + k]) : "\u2014";
      }
    };
  }

  window.SpacearmReplay = {
    floats: floats, hasWebGL: hasWebGL, buildView: buildView, setInstant: setInstant,
    makeCamera: makeCamera, vec3: vec3, orbitControl: orbitControl, readout: readout, fmt: fmt,
    drawViews: drawViews, bodyLabels: bodyLabels
  };
})();

// The page's replay: its data read, drawn at the first instant (or the instant of #t=...),
// then driven by the slider, play/pause and speed; each instant told to the plots.
(function () {
  "use strict";
  var R = window.SpacearmReplay, root = document.getElementById("replay");
  var dataNode = document.getElementById("replay-data");
  if (!root || !dataNode || !window.THREE || !R.hasWebGL()) return;
  var d = JSON.parse(dataNode.textContent);
  d.qs = R.floats(d.q);
  d.taus = R.floats(d.torque);
  d.eePoints = R.floats(d.ee);
  var canvas = root.querySelector(".replay-canvas"), slider = root.querySelector(".replay-time");
  var clock = root.querySelector(".replay-clock"), play = root.querySelector(".replay-play");
  var speed = root.querySelector(".replay-speed"), reset = root.querySelector(".replay-reset");
  root.hidden = false;
  root.querySelector(".replay-titles").textContent = d.views.map(function (v) { return v.title; }).join(" \u00b7 ") +
    (d.mesh_note ? " \u2014 " + d.mesh_note : "");
  var renderer = new THREE.WebGLRenderer({ canvas: canvas, antialias: true, preserveDrawingBuffer: true });
  var views = d.views.map(function (v) { return R.buildView(d, v); });
  var camera = R.makeCamera(d.camera), target = R.vec3(d.camera.target);
  var gap = d.frame.gap, aspect = d.camera.aspect, instant = 0, width = 0;
  var show = R.readout(root.querySelector(".replay-readout"), d);

  // The canvas `w` CSS pixels wide (the stage's width by default), its views at the frame's aspect.
  function resize(w) {
    width = w || canvas.parentNode.clientWidth;
    var vw = (width - gap * (views.length - 1)) / views.length;
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setSize(width, Math.round(vw / aspect));
    draw();
  }
  function viewWidth() { return (width - gap * (views.length - 1)) / views.length; }
  function draw() {
    var vw = viewWidth();
    R.drawViews(renderer, views, camera, vw, Math.round(vw / aspect), gap);
  }
  function setInstant(i) {
    instant = Math.max(0, Math.min(d.t.length - 1, i));
    views.forEach(function (v) { R.setInstant(v, instant); });
    slider.value = String(instant);
    clock.value = "t = " + d.t[instant].toFixed(3) + " s";
    root.setAttribute("data-instant", String(instant));
    root.setAttribute("data-row", String(d.rows[instant]));
    show(instant);
    draw();
    document.dispatchEvent(new CustomEvent("spacearm:time", { detail: { t: d.t[instant] } }));
  }
  function nearest(t) {
    var best = 0;
    for (var i = 1; i < d.t.length; ++i) if (Math.abs(d.t[i] - t) < Math.abs(d.t[best] - t)) best = i;
    return best;
  }

  var playing = false, startWall = 0, startT = 0;
  function tick(now) {
    if (!playing) return;
    var t = startT + (now - startWall) / 1000 * Number(speed.value);
    if (t >= d.t[d.t.length - 1]) { setInstant(d.t.length - 1); toggle(); return; }
    setInstant(nearest(t));
    requestAnimationFrame(tick);
  }
  function toggle() {
    playing = !playing;
    play.textContent = playing ? "Pause" : "Play";
    if (!playing) return;
    if (instant === d.t.length - 1) setInstant(0);
    startWall = performance.now();
    startT = d.t[instant];
    requestAnimationFrame(tick);
  }

  slider.max = String(d.t.length - 1);
  slider.addEventListener("input", function () { setInstant(Number(slider.value)); });
  play.addEventListener("click", toggle);
  speed.addEventListener("change", function () { if (playing) { startWall = performance.now(); startT = d.t[instant]; } });
  reset.addEventListener("click", function () {
    var c = R.makeCamera(d.camera);
    camera.position.copy(c.position);
    camera.up.copy(c.up);
    camera.zoom = 1;
    target.copy(R.vec3(d.camera.target));
    camera.lookAt(target);
    camera.updateProjectionMatrix();
    draw();
  });
  R.orbitControl(canvas, camera, target, function () { return viewWidth() / aspect; }, draw);
  window.addEventListener("resize", function () { resize(); });
  document.addEventListener("spacearm:seek", function (e) { setInstant(nearest(e.detail.t)); });
  window.spacearmReplay = { time: function () { return d.t[instant]; }, resize: resize, setInstant: setInstant, nearest: nearest, data: d, canvas: canvas };
  resize();
  var m = /(?:^#|&)t=([0-9.eE+-]+)/.exec(location.hash);
  setInstant(m ? nearest(Number(m[1])) : 0);
})();

// The index's system views: each study system's picture as a one-instant replay (its scenes and
// the picture's camera), turned and zoomed as the replay is. One WebGL renderer draws them all,
// each into its own canvas, so that a study of many systems takes one WebGL context.
(function () {
  "use strict";
  var R = window.SpacearmReplay, figures = document.querySelectorAll(".system-view");
  if (!figures.length || !window.THREE || !R.hasWebGL()) return;
  var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  var shown = [];

  function systemView(figure) {
    var d = JSON.parse(figure.querySelector(".system-view-data").textContent);
    d.eePoints = R.floats(d.ee);  // a pose has no path: none drawn
    var canvas = figure.querySelector("canvas"), context = canvas.getContext("2d");
    var views = d.views.map(function (v) { var b = R.buildView(d, v); R.setInstant(b, 0); return b; });
    var camera = R.makeCamera(d.camera), target = R.vec3(d.camera.target);
    var place = R.bodyLabels(canvas, d.labels || []), labels = [];
    var gap = d.frame.gap, aspect = d.camera.aspect, width = 0;
    function viewWidth() { return (width - gap * (views.length - 1)) / views.length; }
    function draw() {
      var vw = viewWidth(), vh = Math.round(vw / aspect);
      renderer.setPixelRatio(window.devicePixelRatio || 1);
      renderer.setSize(width, vh, false);
      var size = renderer.getDrawingBufferSize(new THREE.Vector2()), k = size.x / width;
      R.drawViews(renderer, views, camera, vw, vh, gap);
      canvas.width = size.x;
      canvas.height = Math.round(vh * k);
      context.drawImage(renderer.domElement, 0, 0);
      labels = place(camera, vw, vh);
    }
    // The canvas `w` CSS pixels wide (by default the picture's view, or the column's width).
    function resize(w) {
      var whole = d.frame.width * views.length + gap * (views.length - 1);
      width = Math.round(w || Math.min(whole, figure.parentNode.clientWidth - 18));
      canvas.style.width = width + "px";
      canvas.style.height = Math.round(viewWidth() / aspect) + "px";
      draw();
    }
    function reset() {
      var c = R.makeCamera(d.camera);
      camera.position.copy(c.position);
      camera.up.copy(c.up);
      camera.zoom = 1;
      target.copy(R.vec3(d.camera.target));
      camera.lookAt(target);
      camera.updateProjectionMatrix();
      draw();
    }
    figure.querySelector(".system-view-reset").addEventListener("click", reset);
    R.orbitControl(canvas, camera, target, function () { return viewWidth() / aspect; }, draw);
    figure.hidden = false;
    resize();
    return { figure: figure, data: d, canvas: canvas, resize: resize, reset: reset, camera: camera,
             labels: function () { return labels; } };
  }

  Array.prototype.forEach.call(figures, function (f) { shown.push(systemView(f)); });
  window.addEventListener("resize", function () { shown.forEach(function (s) { s.resize(); }); });
  window.spacearmSystemViews = shown;
})();

// The case page's read-out plots: each run's error, torque, sliding-surface, Lyapunov and
// base-attitude columns drawn on a canvas; hover reads time and every curve's value, a drag
// zooms on a time window (double-click: the whole run), a click moves the replay there, and a
// dashed line follows the replay's time (docs/replay.md).
(function () {
  "use strict";
  var palette = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"];
  var pad = { left: 64, right: 12, top: 10, bottom: 30 };

  function floats(b64) {
    var s = atob(b64), u = new Uint8Array(s.length);
    for (var i = 0; i < s.length; ++i) u[i] = s.charCodeAt(i);
    return new Float32Array(u.buffer);
  }

  function fmt(v) {
    if (!isFinite(v)) return "\u2014";
    if (v !== 0 && Math.abs(v) < 1e-3) return v.toExponential(3);
    return v.toPrecision(5);
  }

  // About n round steps (1, 2, 5 times a power of ten) over [lo, hi].
  function ticks(lo, hi, n) {
    var raw = (hi - lo) / n, p = Math.pow(10, Math.floor(Math.log10(raw))), step = p;
    [1, 2, 5, 10].some(function (m) { step = m * p; return m * p >= raw; });
    var out = [];
    for (var v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    return out;
  }

  // The first index i with t[i] >= x (t ascending).
  function lowerBound(t, x) {
    var lo = 0, hi = t.length;
    while (lo < hi) { var mid = (lo + hi) >> 1; if (t[mid] < x) lo = mid + 1; else hi = mid; }
    return lo;
  }

  function nearestIndex(t, x) {
    var i = Math.min(lowerBound(t, x), t.length - 1);
    return i > 0 && Math.abs(t[i - 1] - x) <= Math.abs(t[i] - x) ? i - 1 : i;
  }

  // One plot: its canvas, legend and read-out line, redrawn on hover, zoom and the replay's time.
  function Plot(parent, t, spec) {
    var box = document.createElement("figure");
    box.className = "plot";
    var title = document.createElement("figcaption");
    title.textContent = spec.title + (spec.unit ? " (" + spec.unit + ")" : "");
    var canvas = document.createElement("canvas");
    var read = document.createElement("p");
    read.className = "plot-readout";
    box.appendChild(title);
    box.appendChild(canvas);
    box.appendChild(read);
    parent.appendChild(box);
    this.t = t;
    this.box = box;
    this.canvas = canvas;
    this.read = read;
    this.series = spec.series.map(function (s, k) { return { name: s.name, v: floats(s.values), color: palette[k % palette.length] }; });
    var legend = document.createElement("p");
    legend.className = "plot-legend";
    this.series.forEach(function (s) {
      var key = document.createElement("span");
      key.style.color = s.color;
      key.textContent = "\u2014 " + s.name + " ";
      legend.appendChild(key);
    });
    box.insertBefore(legend, canvas);
    this.window = [t[0], t[t.length - 1]];
    this.hover = null;
    this.cursor = null;
    this.drag = null;
    this.listen();
  }

  Plot.prototype.size = function () {
    var ratio = window.devicePixelRatio || 1, w = this.box.clientWidth || 600, h = 200;
    this.canvas.style.width = w + "px";
    this.canvas.style.height = h + "px";
    this.canvas.width = Math.round(w * ratio);
    this.canvas.height = Math.round(h * ratio);
    this.w = w;
    this.h = h;
    this.draw();
  };

  Plot.prototype.x = function (t) {
    return pad.left + (t - this.window[0]) / (this.window[1] - this.window[0]) * (this.w - pad.left - pad.right);
  };
  Plot.prototype.timeAt = function (px) {
    return this.window[0] + (px - pad.left) / (this.w - pad.left - pad.right) * (this.window[1] - this.window[0]);
  };

  // The values' range over the time window, a little wider.
  Plot.prototype.range = function (i0, i1) {
    var lo = Infinity, hi = -Infinity;
    this.series.forEach(function (s) {
      for (var i = i0; i <= i1; ++i) if (isFinite(s.v[i])) { lo = Math.min(lo, s.v[i]); hi = Math.max(hi, s.v[i]); }
    });
    if (!isFinite(lo)) { lo = -1; hi = 1; }
    if (hi - lo < 1e-12 * Math.max(1, Math.abs(hi))) { lo -= 0.5 * Math.max(1e-9, Math.abs(lo)); hi += 0.5 * Math.max(1e-9, Math.abs(hi)); }
    var m = 0.05 * (hi - lo);
    return [lo - m, hi + m];
  };

  Plot.prototype.draw = function () {
    var c = this.canvas.getContext("2d"), ratio = this.canvas.width / this.w, self = this, t = this.t;
    c.setTransform(ratio, 0, 0, ratio, 0, 0);
    c.clearRect(0, 0, this.w, this.h);
    var i0 = Math.max(0, lowerBound(t, this.window[0]) - 1), i1 = Math.min(t.length - 1, lowerBound(t, this.window[1]));
    var r = this.range(i0, i1), top = pad.top, bottom = this.h - pad.bottom;
    function y(v) { return bottom - (v - r[0]) / (r[1] - r[0]) * (bottom - top); }
    c.font = "11px sans-serif";
    c.strokeStyle = "#e3e6ea";
    c.fillStyle = "#55585f";
    c.lineWidth = 1;
    c.textAlign = "right";
    c.textBaseline = "middle";
    ticks(r[0], r[1], 4).forEach(function (v) {
      c.beginPath(); c.moveTo(pad.left, y(v)); c.lineTo(self.w - pad.right, y(v)); c.stroke();
      c.fillText(fmt(Number(v.toPrecision(6))).replace(/\.?0+$/, "").replace(/\.?0+e/, "e"), pad.left - 6, y(v));
    });
    c.textAlign = "center";
    c.textBaseline = "top";
    ticks(this.window[0], this.window[1], 6).forEach(function (v) {
      c.beginPath(); c.moveTo(self.x(v), top); c.lineTo(self.x(v), bottom); c.stroke();
      c.fillText(String(Number(v.toPrecision(6))), self.x(v), bottom + 6);
    });
    c.fillText("t (s)", this.w - pad.right - 14, bottom + 17);
    c.save();
    c.beginPath(); c.rect(pad.left, top, this.w - pad.left - pad.right, bottom - top); c.clip();
    this.series.forEach(function (s) {
      c.strokeStyle = s.color;
      c.lineWidth = 1.5;
      c.beginPath();
      for (var i = i0; i <= i1; ++i) { if (i === i0) c.moveTo(self.x(t[i]), y(s.v[i])); else c.lineTo(self.x(t[i]), y(s.v[i])); }
      c.stroke();
    });
    this.marks(c, y, top, bottom);
    c.restore();
    c.strokeStyle = "#9aa0a8";
    c.strokeRect(pad.left, top, this.w - pad.left - pad.right, bottom - top);
  };

  // The replay's dashed time line, the hovered instant's line and points, a drag's window.
  Plot.prototype.marks = function (c, y, top, bottom) {
    var self = this;
    if (this.cursor !== null) {
      c.setLineDash([4, 3]); c.strokeStyle = "#34363c"; c.lineWidth = 1;
      c.beginPath(); c.moveTo(this.x(this.cursor), top); c.lineTo(this.x(this.cursor), bottom); c.stroke();
      c.setLineDash([]);
    }
    if (this.hover !== null) {
      var tx = this.x(this.t[this.hover]);
      c.strokeStyle = "#7a7f88"; c.lineWidth = 1;
      c.beginPath(); c.moveTo(tx, top); c.lineTo(tx, bottom); c.stroke();
      this.series.forEach(function (s) {
        c.fillStyle = s.color;
        c.beginPath(); c.arc(tx, y(s.v[self.hover]), 3, 0, 2 * Math.PI); c.fill();
      });
    }
    if (this.drag && this.drag.to !== null) {
      c.fillStyle = "rgba(31, 119, 180, 0.12)";
      c.fillRect(Math.min(this.drag.from, this.drag.to), top, Math.abs(this.drag.to - this.drag.from), bottom - top);
    }
  };

  // The read-out line: the instant and each curve's value there.
  Plot.prototype.tell = function (i) {
    var parts = ["t = " + fmt(this.t[i]) + " s"];
    this.series.forEach(function (s) { parts.push(s.name + " = " + fmt(s.v[i])); });
    this.read.textContent = parts.join("   ");
    this.read.setAttribute("data-index", String(i));
  };

  Plot.prototype.listen = function () {
    var self = this, canvas = this.canvas;
    function px(e) { return e.clientX - canvas.getBoundingClientRect().left; }
    canvas.addEventListener("mousemove", function (e) {
      var x = Math.max(pad.left, Math.min(self.w - pad.right, px(e)));
      self.hover = nearestIndex(self.t, self.timeAt(x));
      if (self.drag) self.drag.to = x;
      self.tell(self.hover);
      self.draw();
    });
    canvas.addEventListener("mouseleave", function () { self.hover = null; self.drag = null; self.draw(); });
    canvas.addEventListener("mousedown", function (e) { self.drag = { from: px(e), to: null }; });
    canvas.addEventListener("mouseup", function (e) {
      var d = self.drag;
      self.drag = null;
      if (d && d.to !== null && Math.abs(d.to - d.from) > 4) {
        var a = self.timeAt(Math.min(d.from, d.to)), b = self.timeAt(Math.max(d.from, d.to));
        self.window = [Math.max(self.t[0], a), Math.min(self.t[self.t.length - 1], b)];
      } else {
        document.dispatchEvent(new CustomEvent("spacearm:seek", { detail: { t: self.timeAt(px(e)) } }));
      }
      self.draw();
    });
    canvas.addEventListener("dblclick", function () { self.window = [self.t[0], self.t[self.t.length - 1]]; self.draw(); });
  };

  var plots = [];
  Array.prototype.forEach.call(document.querySelectorAll("script.plot-data"), function (node) {
    var holder = node.previousElementSibling;
    if (!holder || !holder.classList.contains("run-plots")) return;
    var d = JSON.parse(node.textContent), t = floats(d.t);
    holder.hidden = false;
    var area = holder.querySelector(".plots");
    d.plots.forEach(function (p) { plots.push(new Plot(area, t, p)); });
  });
  var now = window.spacearmReplay ? window.spacearmReplay.time() : null;
  plots.forEach(function (p) { p.cursor = now; p.size(); });
  window.addEventListener("resize", function () { plots.forEach(function (p) { p.size(); }); });
  document.addEventListener("spacearm:time", function (e) {
    plots.forEach(function (p) { p.cursor = e.detail.t; p.draw(); });
  });
  window.spacearmPlots = plots;
})();

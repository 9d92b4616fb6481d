/* The live explorers of the static pages: integrated in the reader's browser, offline.
 *
 * Every <div class="osc-live" data-spec="{...}"> that oscillators.teaching.live writes
 * (the static twin of an ipywidgets explorer) becomes a figure drawn on a <canvas>:
 * the phase plane and the time series, the overlay the chapter compares with, a slider
 * for every parameter, a click (or the keyboard) on the phase plane to start a new
 * trajectory, and a readout announced to screen readers (aria-live). A classic script
 * (no ES modules, which browsers refuse over file://), run with OscDopri (dopri.js) and,
 * for the stiff models, OscRosenbrock (rosenbrock.js).
 *
 * Models (spec.model.kind):
 *   "smooth"   x'' = accel(x, v; p); the body of accel is SymPy's JavaScript printing of
 *              the model's one symbolic definition (oscillators.models.symbolic).
 *              With spec.model.choice, accel is one body per option of that parameter.
 *   "coulomb"  x'' + x = -c0 sgn(x') with true sticking: each slip (a half circle about
 *              -/+c0) ends where v = 0, then the mass sticks if |x| <= c0 (up to the
 *              relative 1e-9 of oscillators' within_edge), else slips back.
 *   "belt"     the stick-slip oscillator x'' + 2 delta x' + x = r(x' - v0) on a belt
 *              (textbook friction law, r0 = 1): slips below and above the belt speed end
 *              where v = v0; it sticks while |x + 2 delta v0| <= r0 and leaves the belt
 *              at x_C = r0 - 2 delta v0, exactly.
 *   "lienard"  a stiff oscillator x'' + x + mu phi(x) x' = 0 in Lienard's coordinates (x, w),
 *              w = x'/mu + Phi(x): f and its Jacobian are SymPy's JavaScript printing of
 *              the derivation from phi (oscillators.teaching.live.relaxation_live),
 *              integrated by OscRosenbrock (rosenbrock.js); the phase plane is (x, w).
 *   The friction modes are the logic of oscillators.models.friction (coulomb.py, belt.py)
 *   written a second time; tests/book/live_explorers.py holds the two together.
 *
 * window.OscLive.explorers[id] exposes run(params, start, tEnd) and the drawing's state
 * for the tests.
 */
(function (global) {
  "use strict";
  var TAB = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"];
  var FONT = '"DejaVu Sans", "Bitstream Vera Sans", Verdana, sans-serif';
  var EDGE_RTOL = 1e-9;
  var TOL = {rtol: 1e-10, atol: 1e-12};  // within 1e-6 of a trajectory over its span (the tests)
  var KEEP = 6;  // clicked trajectories kept (the earlier ones faint)

  // -- models ---------------------------------------------------------------------------
  function smoothModel(spec) {
    var tol = {rtol: spec.rtol || TOL.rtol, atol: spec.atol || TOL.atol};
    var bodies = typeof spec.accel === "string" ? {"": spec.accel} : spec.accel, laws = {};
    Object.keys(bodies).forEach(function (k) { laws[k] = new Function("x", "v", "p", bodies[k]); });
    return function (p, start, tEnd) {
      var accel = laws[spec.choice ? p[spec.choice] : ""];
      var r = OscDopri.oscillator(function (x, v) { return accel(x, v, p); }, 0, start, tEnd, tol);
      var t1 = r.t[r.t.length - 1];
      return {segments: [{mode: "motion", t0: 0, t1: t1, sol: r.sol}], status: r.status,
        tEnd: t1};
    };
  }

  function coulombModel() {
    return function (p, start, tEnd) {
      var c0 = p.c0, x = start[0], v = start[1], t = 0, segments = [], status = "done";
      var initial = function (x, v) {
        if (v > 0) return "slip+";
        if (v < 0) return "slip-";
        if (Math.abs(x) <= c0) return "stick";
        return x > 0 ? "slip-" : "slip+";
      };
      var mode = initial(x, v);
      while (t < tEnd) {
        if (mode === "stick") {
          segments.push({mode: "stick", t0: t, t1: tEnd, sol: onBelt(x, t, 0)});
          status = "rest";
          break;
        }
        var centre = mode === "slip+" ? -c0 : c0;
        var r = OscDopri.oscillator(function (x) { return centre - x; }, t, [x, v],
          tEnd, {rtol: TOL.rtol, atol: TOL.atol,
            events: [{g: function (tt, y) { return y[1]; }, direction: mode === "slip+" ? -1 : 1}]});
        segments.push({mode: mode, t0: t, t1: r.t[r.t.length - 1], sol: r.sol});
        if (r.status !== "event") { status = r.status; break; }
        t = r.event.t; x = r.event.y[0]; v = 0;
        mode = Math.abs(x) <= c0 * (1 + EDGE_RTOL) ? "stick" : initial(x, 0);
      }
      return {segments: segments, status: status, tEnd: tEnd};
    };
  }

  function onBelt(x0, t0, speed) {  // a stick: moving with the belt (or at rest), exactly
    return function (t) { return [x0 + speed * (t - t0), speed]; };
  }

  function beltModel() {
    var rMinus = function (u) { return 0.5 + 0.5 * (u + 1) * (u + 1); };
    var rPlus = function (u) { return -0.5 - 0.5 * (u - 1) * (u - 1); };
    return function (p, start, tEnd) {
      var v0 = p.v0, d2 = 2 * p.delta, r0 = 1, x = start[0], v = start[1], t = 0;
      var segments = [], status = "done";
      var next = function (x) {  // where a slip meeting the belt goes on (or the start)
        var h = x + d2 * v0;
        if (-r0 <= h && h <= r0) return "stick";
        return h > r0 ? "slip-" : "slip+";
      };
      var mode = v < v0 ? "slip-" : v > v0 ? "slip+" : next(x);
      while (t < tEnd) {
        if (mode === "stick") {
          var xe = Math.max(x, r0 - d2 * v0), dur = (xe - x) / v0;
          if (dur > 0) {
            segments.push({mode: "stick", t0: t, t1: Math.min(tEnd, t + dur),
              sol: onBelt(x, t, v0)});
            if (t + dur >= tEnd) break;
          }
          t += dur; x = xe; v = v0; mode = "slip-";
          continue;
        }
        var r = mode === "slip-" ? rMinus : rPlus;
        var run = OscDopri.oscillator(function (x, v) {
          return r(v - v0) - d2 * v - x;
        }, t, [x, v], tEnd, {rtol: TOL.rtol, atol: TOL.atol,
          events: [{g: function (tt, y) { return y[1] - v0; }, direction: mode === "slip-" ? 1 : -1}]});
        segments.push({mode: mode, t0: t, t1: run.t[run.t.length - 1], sol: run.sol});
        if (run.status !== "event") { status = run.status; break; }
        t = run.event.t; x = run.event.y[0]; v = v0;
        mode = next(x);
      }
      return {segments: segments, status: status, tEnd: tEnd};
    };
  }

  function lienardModel(spec) {
    var tol = {rtol: spec.rtol || TOL.rtol, atol: spec.atol || TOL.atol};
    var f = new Function("x", "w", "out", "p", spec.f), jac = new Function("x", "w", "out", "p", spec.jac);
    return function (p, start, tEnd) {
      var r = OscRosenbrock.plane(function (x, w, out) { f(x, w, out, p); },
        function (x, w, out) { jac(x, w, out, p); }, 0, start, tEnd, tol);
      var t1 = r.t[r.t.length - 1];
      return {segments: [{mode: "motion", t0: 0, t1: t1, sol: r.sol}], status: r.status,
        tEnd: t1};
    };
  }

  var MODELS = {smooth: smoothModel, coulomb: coulombModel, belt: beltModel, lienard: lienardModel};

  function sample(run, ts) {
    var xs = [], vs = [], k = 0, segs = run.segments;
    for (var i = 0; i < ts.length; i++) {
      while (k < segs.length - 1 && ts[i] > segs[k].t1) k++;
      var y = ts[i] <= segs[k].t1 ? segs[k].sol(ts[i]) : [NaN, NaN];
      xs.push(y[0]); vs.push(y[1]);
    }
    return {t: ts, x: xs, v: vs};
  }

  function linspace(a, b, n) {
    var out = [];
    for (var i = 0; i < n; i++) out.push(a + (b - a) * i / (n - 1));
    return out;
  }

  // -- overlays: what the chapter compares the simulation with ---------------------
  function lindstedt(spec) {
    var orders = spec.orders.map(function (o) {
      return {omega: new Function("a", "epsilon", o.omega),
        x: new Function("tau", "a", "epsilon", o.x)};
    });
    return function (p, ts) {
      var o = orders[Math.round(p[spec.order])], a = p[spec.amplitude], e = p[spec.eps];
      var w = o.omega(a, e);
      return ts.map(function (t) { return o.x(w * t, a, e); });
    };
  }

  function envelope(spec) {
    // the averaged amplitude a(eta), eta = eps t: da/deta = a_eta(a), integrated here;
    // an amplitude that reaches zero stays there (as oscillators' AveragingResult.envelope)
    var law = new Function("a", spec.a_eta);
    return function (p, ts) {
      var eps = p[spec.eps], a0 = p[spec.a0], etaEnd = eps * ts[ts.length - 1];
      var r = OscDopri.solve(function (eta, y) { return [law(y[0]), 0]; }, 0, [a0, 0], etaEnd,
        {rtol: 1e-10, atol: 1e-12, events: [{g: function (eta, y) { return y[0]; }, direction: -1}]});
      var end = r.t[r.t.length - 1];
      return ts.map(function (t) { return eps * t <= end ? r.sol(eps * t)[0] : 0; });
    };
  }

  function relaxationPeriods(spec) {
    // the slow-fast limit's period c mu, and with the Airy term, c mu + d mu^(-1/3)
    return function (mu) { return [spec.c * mu, spec.c * mu + spec.d * Math.pow(mu, -1 / 3)]; };
  }

  // -- axes in the look of matplotlib's defaults --------------------------------------
  function niceTicks(lo, hi, n) {
    var span = hi - lo, raw = span / n, mag = Math.pow(10, Math.floor(Math.log10(raw)));
    var step = [1, 2, 2.5, 5, 10].map(function (m) { return m * mag; })
      .filter(function (s) { return s >= raw; })[0];
    var out = [];
    for (var v = Math.ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * span; v += step) {
      out.push(Math.abs(v) < 1e-12 * span ? 0 : v);
    }
    return out;
  }

  function fmt(v) {
    var s = Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(1)
      : String(Math.round(v * 1e6) / 1e6);
    return s.replace("-", "\u2212");
  }

  function Axes(ctx, box, xlim, ylim, xlabel, ylabel) {
    this.ctx = ctx; this.box = box; this.xlim = xlim; this.ylim = ylim;
    this.xlabel = xlabel; this.ylabel = ylabel;
  }
  Axes.prototype.px = function (x, y) {
    var b = this.box;
    return [b.x + (x - this.xlim[0]) / (this.xlim[1] - this.xlim[0]) * b.w,
      b.y + b.h - (y - this.ylim[0]) / (this.ylim[1] - this.ylim[0]) * b.h];
  };
  Axes.prototype.data = function (px, py) {
    var b = this.box;
    return [this.xlim[0] + (px - b.x) / b.w * (this.xlim[1] - this.xlim[0]),
      this.ylim[0] + (b.y + b.h - py) / b.h * (this.ylim[1] - this.ylim[0])];
  };
  Axes.prototype.contains = function (px, py) {
    var b = this.box;
    return px >= b.x && px <= b.x + b.w && py >= b.y && py <= b.y + b.h;
  };
  Axes.prototype.frame = function () {
    var c = this.ctx, b = this.box, self = this;
    c.save();
    c.strokeStyle = "#000"; c.lineWidth = 0.8; c.fillStyle = "#000";
    c.font = "10px " + FONT;
    c.textAlign = "center"; c.textBaseline = "top";
    niceTicks(this.xlim[0], this.xlim[1], 5).forEach(function (v) {
      var p = self.px(v, self.ylim[0]);
      c.beginPath(); c.moveTo(p[0], b.y + b.h); c.lineTo(p[0], b.y + b.h + 3.5); c.stroke();
      c.fillText(fmt(v), p[0], b.y + b.h + 5);
    });
    c.textAlign = "right"; c.textBaseline = "middle";
    niceTicks(this.ylim[0], this.ylim[1], 4).forEach(function (v) {
      var p = self.px(self.xlim[0], v);
      c.beginPath(); c.moveTo(b.x, p[1]); c.lineTo(b.x - 3.5, p[1]); c.stroke();
      c.fillText(fmt(v), b.x - 5, p[1]);
    });
    c.strokeRect(b.x, b.y, b.w, b.h);
    c.font = "italic 12px " + FONT;
    c.textAlign = "center"; c.textBaseline = "top";
    if (this.xlabel) c.fillText(this.xlabel, b.x + b.w / 2, b.y + b.h + 18);
    if (this.ylabel) {
      c.translate(b.x - 34, b.y + b.h / 2); c.rotate(-Math.PI / 2);
      c.textBaseline = "bottom"; c.fillText(this.ylabel, 0, 0);
    }
    c.restore();
  };
  Axes.prototype.line = function (xs, ys, style) {
    var c = this.ctx, b = this.box, started = false;
    c.save();
    c.beginPath(); c.rect(b.x, b.y, b.w, b.h); c.clip();
    c.strokeStyle = style.color || "#000"; c.lineWidth = style.width || 1.5;
    c.globalAlpha = style.alpha === undefined ? 1 : style.alpha;
    c.setLineDash(style.dash || []);
    c.beginPath();
    for (var i = 0; i < xs.length; i++) {
      if (!isFinite(xs[i]) || !isFinite(ys[i])) { started = false; continue; }
      var p = this.px(xs[i], ys[i]);
      if (started) c.lineTo(p[0], p[1]); else c.moveTo(p[0], p[1]);
      started = true;
    }
    c.stroke();
    c.restore();
  };
  Axes.prototype.span = function (x0, x1, color) {
    var c = this.ctx, a = this.px(Math.max(x0, this.xlim[0]), this.ylim[1]);
    var e = this.px(Math.min(x1, this.xlim[1]), this.ylim[0]);
    c.save(); c.fillStyle = color; c.fillRect(a[0], a[1], e[0] - a[0], e[1] - a[1]); c.restore();
  };
  Axes.prototype.text = function (s, x, y, opts) {
    var c = this.ctx, p = this.px(x, y);
    c.save(); c.fillStyle = opts.color || "#000"; c.font = (opts.size || 10) + "px " + FONT;
    c.textAlign = opts.align || "left"; c.textBaseline = opts.baseline || "alphabetic";
    c.fillText(s, p[0] + (opts.dx || 0), p[1] + (opts.dy || 0)); c.restore();
  };
  Axes.prototype.legend = function (items) {
    var c = this.ctx, b = this.box, y = b.y + 12;
    c.save(); c.font = "9px " + FONT; c.textBaseline = "middle"; c.textAlign = "left";
    var w = Math.max.apply(null, items.map(function (it) { return c.measureText(it.label).width; }));
    var x = b.x + b.w - w - 34;
    c.fillStyle = "rgba(255,255,255,0.8)"; c.fillRect(x - 4, b.y + 4, w + 34, 14 * items.length + 2);
    items.forEach(function (it, i) {
      c.strokeStyle = it.color; c.lineWidth = it.width || 1.5; c.setLineDash(it.dash || []);
      c.beginPath(); c.moveTo(x, y + 14 * i); c.lineTo(x + 20, y + 14 * i); c.stroke();
      c.fillStyle = "#000"; c.fillText(it.label, x + 26, y + 14 * i);
    });
    c.restore();
  };

  // -- readouts -------------------------------------------------------------------------
  function crossings(s, level, sign) {
    // times where v - level changes sign (sign -1: from + to -), interpolated
    var out = [];
    for (var i = 1; i < s.t.length; i++) {
      var a = sign * (s.v[i - 1] - level), b = sign * (s.v[i] - level);
      if (a < 0 && b >= 0) {
        var f = a / (a - b);
        out.push({t: s.t[i - 1] + f * (s.t[i] - s.t[i - 1]), i: i,
          x: s.x[i - 1] + f * (s.x[i] - s.x[i - 1])});
      }
    }
    return out;
  }

  function periodReadout(s) {
    var m = crossings(s, 0, -1);  // maxima of x: v from + to -
    if (m.length < 2) return "no full turn before t = " + fmt(s.t[s.t.length - 1]);
    var a = m[m.length - 2], b = m[m.length - 1], hi = -Infinity, lo = Infinity;
    for (var i = a.i; i <= b.i; i++) { hi = Math.max(hi, s.x[i]); lo = Math.min(lo, s.x[i]); }
    return "period " + (b.t - a.t).toFixed(4) + " (between the last two maxima of x), " +
      "amplitude " + ((hi - lo) / 2).toFixed(4) + " (half the swing of the last turn)";
  }

  function velocities(s, rel, mu) {  // a Lienard run's samples with x' = mu (w - Phi(x))
    return {t: s.t, x: s.x, v: s.x.map(function (x, i) { return mu * (s.v[i] - rel.Phi(x)); })};
  }

  function relaxationReadout(s, rel, mu) {
    // the period of the last turn, against the relaxation limit
    var xv = velocities(s, rel, mu), m = crossings(xv, 0, -1), lim = rel.periods(mu);
    var pct = function (q) {
      if (m.length < 2) return "";
      var T = m[m.length - 1].t - m[m.length - 2].t;
      return " (" + (q > T ? "+" : "\u2212") + (100 * Math.abs(q - T) / T).toFixed(1) + " %)";
    };
    return periodReadout(xv) + "; slow\u2013fast limit c\u03bc = " + lim[0].toFixed(4) +
      pct(lim[0]) + ", with the \u03bc^(\u22121/3) term " + lim[1].toFixed(4) + pct(lim[1]);
  }

  function relaxationWave(rel, mu, tMax, t0, t1) {
    // the slow-fast limit x(t), its maximum (a landing) at tMax, over [t0, t1]: slow motion
    // along S(x) = t/mu + const from each landing to the next fold, then a jump
    var o = rel.spec, S = rel.S, T = o.c * mu, ts = [], xs = [];
    var k0 = Math.floor((t0 - tMax) / T) - 1, k1 = Math.ceil((t1 - tMax) / T);
    for (var k = k0; k <= k1; k++) {
      var start = tMax + k * T;
      for (var b = 0; b < 2; b++) {  // landings[0] -> folds[1], then landings[1] -> folds[0]
        var land = o.landings[b], fold = o.folds[1 - b], branch = linspace(land, fold, 120);
        branch.forEach(function (x) {
          ts.push(start + mu * (S(x) - S(land))); xs.push(x);
        });
        start += mu * (S(fold) - S(land));
      }
    }
    return {t: ts, x: xs};
  }

  function turningReadout(s) {
    var tp = crossings(s, 0, -1).concat(crossings(s, 0, 1))
      .sort(function (a, b) { return a.t - b.t; }).slice(0, 8);
    if (!tp.length) return "no turning point before t = " + fmt(s.t[s.t.length - 1]);
    return "turning points x = " + tp.map(function (q) { return q.x.toFixed(3); }).join(", ");
  }

  function phasesReadout(run) {
    var segs = run.segments, sticks = [];
    segs.forEach(function (g, k) { if (g.mode === "stick") sticks.push(k); });
    var n = sticks.length, last = segs[segs.length - 1];
    if (n >= 3) {  // a stick-slip cycle: the last complete one
      var a = segs[sticks[n - 3]], b = segs[sticks[n - 2]];
      var period = b.t0 - a.t0, stick = b.t1 - b.t0;
      return "stick-slip cycle of period " + period.toFixed(3) + ": stick " + stick.toFixed(3) +
        ", slip " + (period - stick).toFixed(3) + " (the last complete cycle)";
    }
    var parts = segs.slice(0, 8).map(function (g) {
      return g.mode === "stick" && g === last && run.status === "rest"
        ? "sticks from t = " + g.t0.toFixed(3) + " at x = " + g.sol(g.t0)[0].toFixed(3)
        : (g.mode === "stick" ? "stick " : "slip ") + g.t0.toFixed(3) + "\u2013" + g.t1.toFixed(3);
    });
    return parts.join("; ") + (segs.length > 8 ? "; \u2026" : "");
  }

  // -- one explorer ---------------------------------------------------------------------
  function expression(body) { return new Function("p", "return (" + body + ");"); }

  function Explorer(root) {
    var spec = JSON.parse(root.getAttribute("data-spec"));
    var self = this;
    this.spec = spec; this.root = root;
    this.title = titleFunction(spec.title || "");
    this.run = MODELS[spec.model.kind](spec.model);
    this.startAt = spec.start.map(expression);
    this.tEnd = expression(String(spec.t_end));
    this.overlays = (spec.overlays || []).map(function (o) {
      if (o.kind === "lindstedt") return {spec: o, curve: lindstedt(o)};
      if (o.kind === "envelope") return {spec: o, curve: envelope(o)};
      if (o.kind === "potential") return {spec: o, U: new Function("x", "p", o.U)};
      if (o.kind === "relaxation") {
        return {spec: o, Phi: new Function("x", o.Phi), S: new Function("x", o.S),
          periods: relaxationPeriods(o)};
      }
      return {spec: o};
    });
    this.values = {};
    this.clicked = [];
    this.redraws = 0;
    spec.params.forEach(function (p) { self.values[p.name] = p.value; });
    this.build();
    this.draw();
  }

  Explorer.prototype.overlay = function (kind) {
    return this.overlays.filter(function (o) { return o.spec.kind === kind; })[0] || null;
  };

  Explorer.prototype.start = function () {
    var p = this.values;
    return this.startAt.map(function (f) { return f(p); });
  };

  Explorer.prototype.build = function () {
    var self = this, spec = this.spec, root = this.root, id = root.id;
    root.innerHTML = "";
    var controls = document.createElement("div");
    controls.className = "osc-live-controls";
    spec.params.forEach(function (p) {
      var label = document.createElement("label"), item = document.createElement("span");
      var input, out = null, show;
      item.className = "osc-live-param";
      if (p.options) {
        input = document.createElement("select");
        p.options.forEach(function (o) {
          var opt = document.createElement("option");
          opt.value = o; opt.textContent = o; opt.selected = o === p.value;
          input.appendChild(opt);
        });
        show = function () { self.values[p.name] = input.value; };
        input.addEventListener("change", function () { show(); self.draw(); });
      } else {
        input = document.createElement("input");
        out = document.createElement("output");
        input.type = "range";
        var toSlider = function (v) { return p.log ? Math.log10(v) : v; };
        input.min = toSlider(p.min); input.max = toSlider(p.max);
        input.step = p.step; input.value = toSlider(p.value);
        show = function () {
          var v = p.log ? Math.pow(10, +input.value) : +input.value;
          if (p.integer) v = Math.round(v);
          self.values[p.name] = v;
          out.textContent = fmt(Math.round(v * 1e4) / 1e4);
          input.setAttribute("aria-valuetext", p.label + " = " + out.textContent);
        };
        input.addEventListener("input", function () { show(); self.draw(); });
      }
      input.id = id + "-" + p.name;
      show();
      label.htmlFor = input.id;
      label.textContent = p.label + " ";
      item.appendChild(label); item.appendChild(input);
      if (out) { out.htmlFor = input.id; item.appendChild(out); }
      controls.appendChild(item);
    });
    var canvas = document.createElement("canvas");
    canvas.className = "osc-live-canvas";
    canvas.tabIndex = 0;
    canvas.setAttribute("role", "application");
    canvas.setAttribute("aria-label", spec.alt + ". Click the phase plane, or move the cross " +
      "with the arrow keys and press Enter, to start a trajectory there.");
    var readout = document.createElement("p");
    readout.className = "osc-live-readout";
    readout.setAttribute("aria-live", "polite");
    var clear = document.createElement("button");
    clear.type = "button"; clear.textContent = "Clear the trajectories started by clicking";
    clear.addEventListener("click", function () { self.clicked = []; self.cursor = null; self.draw(); });
    controls.appendChild(clear);
    root.appendChild(controls); root.appendChild(canvas); root.appendChild(readout);
    if (spec.note) {
      var note = document.createElement("p");
      note.className = "osc-live-note"; note.textContent = spec.note;
      root.appendChild(note);
    }
    this.canvas = canvas; this.readout = readout;
    this.cursor = null;
    canvas.addEventListener("click", function (ev) {
      var r = canvas.getBoundingClientRect();
      self.clickAt(ev.clientX - r.left, ev.clientY - r.top);
    });
    canvas.addEventListener("keydown", function (ev) {
      var ph = self.phase, k = ev.key;
      if (!ph) return;
      if (!self.cursor) self.cursor = self.start();
      var dx = (ph.xlim[1] - ph.xlim[0]) / 50, dy = (ph.ylim[1] - ph.ylim[0]) / 50;
      if (k === "ArrowLeft") self.cursor[0] -= dx;
      else if (k === "ArrowRight") self.cursor[0] += dx;
      else if (k === "ArrowUp") self.cursor[1] += dy;
      else if (k === "ArrowDown") self.cursor[1] -= dy;
      else if (k === "Enter" || k === " ") { self.addStart(self.cursor.slice()); ev.preventDefault(); return; }
      else return;
      ev.preventDefault();
      self.draw();
      self.readout.textContent = "cross at " + spec.phase.xlabel + " = " + self.cursor[0].toFixed(3) +
        ", " + spec.phase.ylabel + " = " + self.cursor[1].toFixed(3) + "; Enter starts a trajectory";
    });
    var width = 0;
    if (global.ResizeObserver) {
      new ResizeObserver(function () {  // e.g. a solution opened: draw at the new width
        if (root.clientWidth !== width) { width = root.clientWidth; self.draw(); }
      }).observe(root);
    }
  };

  Explorer.prototype.clickAt = function (px, py) {
    if (!this.phase || !this.phase.contains(px, py)) return;
    this.addStart(this.phase.data(px, py));
  };

  Explorer.prototype.addStart = function (start) {
    this.clicked.push(start);
    if (this.clicked.length > KEEP) this.clicked.shift();
    this.lastStart = start;
    this.draw();
  };

  Explorer.prototype.layout = function (w, h) {
    var left = 52, gap = 62, bottom = 36, top = 22, pw = Math.round((w - left - gap - 12) * 0.45);
    var out = {phase: {x: left, y: top, w: pw, h: h - top - bottom}};
    var tx = left + pw + gap, tw = w - tx - 12, names = this.spec.panels || ["time"];
    var weights = names.map(function (n) { return n === "time" ? 2 : 1; });
    var total = weights.reduce(function (a, b) { return a + b; }, 0);
    var avail = h - top - bottom - 40 * (names.length - 1), y = top;
    names.forEach(function (n, k) {
      var ph = Math.round(avail * weights[k] / total);
      out[n] = {x: tx, y: y, w: tw, h: ph};
      y += ph + 40;
    });
    return out;
  };

  function finiteRange(values, pad) {
    var lo = Infinity, hi = -Infinity;
    values.forEach(function (v) { if (isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); } });
    if (!(hi > lo)) return [lo - 1 || -1, hi + 1 || 1];
    var m = (hi - lo) * pad;
    return [lo - m, hi + m];
  }

  Explorer.prototype.draw = function () {
    var t0 = global.performance ? performance.now() : 0;
    var spec = this.spec, canvas = this.canvas, p = this.values, self = this;
    var w = Math.max(320, Math.min(860, this.root.clientWidth || 760)), h = Math.round(w * 0.46);
    var dpr = Math.max(2, global.devicePixelRatio || 1);
    if (canvas.width !== w * dpr) { canvas.width = w * dpr; canvas.height = h * dpr; }
    canvas.style.width = w + "px"; canvas.style.height = h + "px";
    var ctx = canvas.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, w, h);
    var L = this.layout(w, h), tEnd = this.tEnd(p), ts = linspace(0, tEnd, spec.n || 2000);
    var names = spec.panels || ["time"], lastPanel = names[names.length - 1];
    var ph = new Axes(ctx, L.phase, spec.phase.xlim, spec.phase.ylim, spec.phase.xlabel,
      spec.phase.ylabel);
    this.phase = ph;
    var main = this.run(p, this.start(), tEnd), ms = sample(main, ts);
    var tvar = spec.time.y || "x", tlabel = tvar === "x" ? spec.phase.xlabel : spec.phase.ylabel;
    var tm = new Axes(ctx, L.time, [0, tEnd], spec.time.ylim || finiteRange(ms[tvar], 0.1),
      lastPanel === "time" ? "t" : "", tlabel);
    this.time = tm;
    ph.frame(); tm.frame();
    // the phase plane's own overlays, under the trajectories
    if (spec.phase.field) this.field(ph, p);
    var stuck = this.overlay("sticky"), belt = this.overlay("belt");
    if (stuck || belt) {
      main.segments.forEach(function (g) { if (g.mode === "stick") tm.span(g.t0, g.t1, "#d9d9d9"); });
    }
    if (stuck) {
      var c0 = p.c0, a = ph.px(-c0, 0), b = ph.px(c0, 0);
      thick(ctx, a, b);
      ph.text("\u2212c\u2080", -c0, 0, {align: "center", dy: -8});
      ph.text("+c\u2080", c0, 0, {align: "center", dy: 16});
    }
    if (belt) {
      var v0 = p.v0, xa = -1 - 2 * p.delta * v0, xc = 1 - 2 * p.delta * v0;
      ph.line(spec.phase.xlim, [v0, v0], {color: "#808080", width: 0.8, dash: [4, 3]});
      thick(ctx, ph.px(xa, v0), ph.px(xc, v0));
      ph.text("C", xc, v0, {dx: 4, dy: -6});
    }
    ph.line(spec.phase.xlim, [0, 0], {color: "#808080", width: 0.6});
    var rel = this.overlay("relaxation");
    if (rel) this.relaxationCycle(ph, rel);
    (spec.phase.starts || []).forEach(function (s0) {
      var s = sample(self.run(p, s0, tEnd), ts);
      ph.line(s.x, s.v, {color: TAB[0], width: 0.9, alpha: 0.7});
    });
    // clicked trajectories: the latest in colour, the earlier ones faint
    var runs = [];
    this.clicked.forEach(function (s0, k) {
      var run = self.run(p, s0, tEnd), s = sample(run, ts);
      var latest = k === self.clicked.length - 1;
      ph.line(s.x, s.v, {color: latest ? TAB[1] : "#7f7f7f", alpha: latest ? 1 : 0.4, width: 1.3});
      if (latest) tm.line(s.t, s[tvar], {color: TAB[1], width: 1.0});
      runs.push({run: run, s: s});
    });
    ph.line(ms.x, ms.v, {color: "#000", width: 1.5});
    tm.line(ms.t, ms[tvar], {color: "#000", width: 1.5});
    var items = [{label: spec.time.label || "simulation", color: "#000"}];
    if (rel) {  // the slow-fast limit, its maximum at the last maximum of the simulation
      var mu = p[rel.spec.mu], peaks0 = crossings(velocities(ms, rel, mu), 0, -1);
      if (peaks0.length) {
        var wave = relaxationWave(rel, mu, peaks0[peaks0.length - 1].t, 0, tEnd);
        tm.line(wave.t, wave.x, {color: TAB[3], width: 1.4, dash: [5, 3]});
        items.push({label: rel.spec.label, color: TAB[3], dash: [5, 3]});
      }
    }
    var lp = this.overlay("lindstedt"), env = this.overlay("envelope"), pot = this.overlay("potential");
    if (lp) {
      var approx = lp.curve(p, ts), err = [], runmax = [], mx = 0;
      tm.line(ts, approx, {color: TAB[3], width: 1.4, dash: [5, 3]});
      items.push({label: lp.spec.label + " " + Math.round(p[lp.spec.order]), color: TAB[3], dash: [5, 3]});
      for (var i = 0; i < ts.length; i++) {
        err.push(Math.abs(approx[i] - ms.x[i])); mx = Math.max(mx, err[i]); runmax.push(mx);
      }
      var er = new Axes(ctx, L.error, [0, tEnd], [0, Math.max(mx * 1.1, 1e-12)], "t", "error");
      er.frame();
      er.line(ts, err, {color: "#999", width: 0.8});
      er.line(ts, runmax, {color: TAB[0], width: 1.5});
      this.error = er;
    }
    if (env) {
      var amp = env.curve(p, ts), peaks = crossings(ms, 0, -1), dt = [], dev = [];
      tm.line(ts, amp, {color: TAB[3], width: 1.4, dash: [5, 3]});
      tm.line(ts, amp.map(function (q) { return -q; }), {color: TAB[3], width: 1.4, dash: [5, 3]});
      items.push({label: env.spec.label, color: TAB[3], dash: [5, 3]});
      var envAt = env.curve(p, peaks.map(function (q) { return q.t; }).concat([tEnd]));
      peaks.forEach(function (q, k) {
        var s0 = sample(main, [q.t]);
        dt.push(q.t); dev.push(s0.x[0] - envAt[k]);
      });
      var dv = new Axes(ctx, L.deviation, [0, tEnd], finiteRange(dev.concat([0]), 0.15), "t",
        "max x \u2212 a");
      dv.frame();
      dv.line([0, tEnd], [0, 0], {color: "#808080", width: 0.6});
      dv.line(dt, dev, {color: TAB[0], width: 1.2});
      this.deviation = dv;
    }
    if (pot) {
      var xs = linspace(spec.phase.xlim[0], spec.phase.xlim[1], 400);
      var us = xs.map(function (x) { return pot.U(x, p); });
      var pa = new Axes(ctx, L.potential, spec.phase.xlim, finiteRange(us, 0.12),
        lastPanel === "potential" ? spec.phase.xlabel : "", pot.spec.label);
      pa.frame();
      pa.line(xs, us, {color: "#000", width: 1.5});
      var s1 = runs.length ? this.clicked[this.clicked.length - 1] : this.start();
      var e1 = 0.5 * s1[1] * s1[1] + pot.U(s1[0], p);
      pa.line(spec.phase.xlim, [e1, e1], {color: runs.length ? TAB[1] : "#000", width: 0.9, dash: [4, 3]});
      this.potential = pa;
    }
    if (this.clicked.length) items.push({label: "from your click", color: TAB[1], width: 1.0});
    tm.legend(items);
    if (this.cursor) {
      var c = ph.px(this.cursor[0], this.cursor[1]);
      ctx.save(); ctx.strokeStyle = TAB[3]; ctx.lineWidth = 1.5; ctx.beginPath();
      ctx.moveTo(c[0] - 6, c[1]); ctx.lineTo(c[0] + 6, c[1]);
      ctx.moveTo(c[0], c[1] - 6); ctx.lineTo(c[0], c[1] + 6); ctx.stroke(); ctx.restore();
    }
    ctx.save(); ctx.fillStyle = "#000"; ctx.font = "11px " + FONT; ctx.textAlign = "center";
    ctx.fillText(this.title(p), w / 2, 13);
    ctx.restore();
    var latest = runs.length ? runs[runs.length - 1] : {run: main, s: ms};
    var what = runs.length ? "Your trajectory: " : "From the sliders' start: ";
    var text = spec.readout === "phases" ? phasesReadout(latest.run)
      : spec.readout === "relaxation" ? relaxationReadout(latest.s, rel, p[rel.spec.mu])
      : spec.readout === "turning" ? turningReadout(latest.s) : periodReadout(latest.s);
    if (latest.run.status === "escaped") text = "the trajectory escapes to infinity";
    this.readout.textContent = what + text + ".";
    this.redraws++;
    this.lastRedrawMs = global.performance ? performance.now() - t0 : 0;
  };

  Explorer.prototype.relaxationCycle = function (ph, rel) {
    // the curve w = Phi(x) and the slow-fast cycle: slow branches from each landing to the
    // next fold along it, horizontal jumps from a fold to its landing
    var o = rel.spec, Phi = rel.Phi, xs = linspace(ph.xlim[0], ph.xlim[1], 400);
    var red = {color: TAB[3], width: 1.4, dash: [5, 3]};
    ph.line(xs, xs.map(Phi), {color: "#bfbfbf", width: 3});
    for (var k = 0; k < 2; k++) {
      var fold = o.folds[k], land = o.landings[k], next = o.folds[1 - k];
      var branch = linspace(land, next, 200);
      ph.line(branch, branch.map(Phi), red);
      ph.line([fold, land], [Phi(fold), Phi(fold)], red);
    }
    ph.legend([{label: "w = \u03a6(x)", color: "#bfbfbf", width: 3},
      {label: o.label, color: TAB[3], dash: [5, 3]}]);
  };

  Explorer.prototype.field = function (ph, p) {
    // short arrows of the vector field (x', v') on a grid, as matplotlib's quiver would
    var ctx = ph.ctx, nx = 21, ny = 13;
    var sx = ph.box.w / (ph.xlim[1] - ph.xlim[0]), sy = ph.box.h / (ph.ylim[1] - ph.ylim[0]);
    var law = new Function("x", "v", "p", typeof this.spec.model.accel === "string"
      ? this.spec.model.accel : this.spec.model.accel[p[this.spec.model.choice]]);
    ctx.save(); ctx.strokeStyle = "#b0b0b0"; ctx.lineWidth = 0.8;
    for (var i = 0; i < nx; i++) {
      for (var j = 0; j < ny; j++) {
        var x = ph.xlim[0] + (i + 0.5) * (ph.xlim[1] - ph.xlim[0]) / nx;
        var v = ph.ylim[0] + (j + 0.5) * (ph.ylim[1] - ph.ylim[0]) / ny;
        var dx = v * sx, dy = -law(x, v, p) * sy, n = Math.sqrt(dx * dx + dy * dy);
        if (!(n > 0)) continue;
        var q = ph.px(x, v), len = 7, ux = dx / n * len, uy = dy / n * len;
        ctx.beginPath();
        ctx.moveTo(q[0] - ux, q[1] - uy); ctx.lineTo(q[0] + ux, q[1] + uy);
        ctx.lineTo(q[0] + ux - 0.4 * ux + 0.3 * uy, q[1] + uy - 0.4 * uy - 0.3 * ux);
        ctx.stroke();
      }
    }
    ctx.restore();
  };

  function thick(ctx, a, b) {
    ctx.save(); ctx.strokeStyle = "#000"; ctx.lineWidth = 5; ctx.beginPath();
    ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.stroke(); ctx.restore();
  }

  function titleFunction(template) {
    // "ε = {eps}, a = {a}" -> p => "ε = 0.5, a = 1"
    return function (p) {
      return template.replace(/\{(\w+)\}/g, function (_, n) {
        return typeof p[n] === "string" ? p[n] : fmt(Math.round(p[n] * 1e4) / 1e4);
      });
    };
  }

  function init() {
    var all = document.querySelectorAll("div.osc-live[data-spec]");
    for (var i = 0; i < all.length; i++) {
      if (all[i].oscExplorer) continue;
      try {
        var ex = new Explorer(all[i]);
        all[i].oscExplorer = ex;
        global.OscLive.explorers[all[i].id] = ex;
      } catch (err) {
        all[i].textContent = "This explorer could not start: " + err.message;
        throw err;
      }
    }
  }

  global.OscLive = {explorers: {}, init: init, models: MODELS, sample: sample};
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", init);
  else init();
})(this);

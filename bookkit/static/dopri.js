/* Dormand-Prince 5(4) with error control, dense output and events, for the live explorers.
 *
 * The browser has no scipy: this is the one integrator the static pages run (a classic
 * script, so that it works from file:// too). It is the method of scipy's RK45 (the same
 * tableau, error estimate and step-size rule) with Hairer's fourth-order dense output
 * (DOPRI5's "contd5"), and the tests in tests/book/live_explorers.py hold it to
 * scipy's solve_ivp.
 *
 *   OscDopri.solve(f, t0, y0, t1, {rtol, atol, events, maxSteps})
 *     f(t, y) -> array dy/dt;  events: [{g(t, y) -> number, direction: -1 | 0 | 1}]
 *     -> {t: [...], y: [[...], ...], sol(t) -> y, event: null | {index, t, y},
 *         status: "done" | "event" | "escaped" | "failed", nfev}
 *   The first event found ends the integration (every event is terminal), located on the
 *   dense output to 1e-14.
 *
 *   OscDopri.oscillator(accel, t0, [x0, v0], t1, opts): the same method, steps and result
 *     for x' = v, v' = accel(x, v), written out for the two components (no arrays per
 *     stage: about three times faster, which the explorers' redraw time needs).
 */
(function (global) {
  "use strict";
  var C = [0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1];
  var A = [[], [1 / 5], [3 / 40, 9 / 40], [44 / 45, -56 / 15, 32 / 9],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656]];
  var B = [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84];
  var E = [-71 / 57600, 0, 71 / 16695, -71 / 1920, 17253 / 339200, -22 / 525, 1 / 40];
  var D = [-12715105075 / 11282082432, 0, 87487479700 / 32700410799,
    -10690763975 / 1880347072, 701980252875 / 199316789632, -1453857185 / 822651844,
    69997945 / 29380423];
  var ESCAPE = 1e6;  // |state| beyond this: the trajectory left for infinity

  function rmsNorm(v, scale) {
    var s = 0;
    for (var i = 0; i < v.length; i++) s += (v[i] / scale[i]) * (v[i] / scale[i]);
    return Math.sqrt(s / v.length);
  }

  /* scipy's select_initial_step (Hairer, Norsett and Wanner, II.4) */
  function initialStep(f, t0, y0, f0, direction, rtol, atol) {
    var n = y0.length, scale = [], i;
    for (i = 0; i < n; i++) scale.push(atol + Math.abs(y0[i]) * rtol);
    var d0 = rmsNorm(y0, scale), d1 = rmsNorm(f0, scale);
    var h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    var y1 = y0.map(function (y, k) { return y + h0 * direction * f0[k]; });
    var f1 = f(t0 + h0 * direction, y1);
    var diff = f1.map(function (v, k) { return v - f0[k]; });
    var d2 = rmsNorm(diff, scale) / h0;
    var h1 = (d1 <= 1e-15 && d2 <= 1e-15) ? Math.max(1e-6, h0 * 1e-3)
      : Math.pow(0.01 / Math.max(d1, d2), 1 / 5);
    return Math.min(100 * h0, h1);
  }

  /* The dense output of the accepted steps, flat: step j covers [t0[j], t0[j] + h[j]]
   * with Hairer's five coefficient vectors of length n at r[5 n j ...]. */
  function Dense(n) { this.n = n; this.t0 = []; this.h = []; this.r = []; }
  Dense.prototype.push = function (t0, h, y0, y1, k) {
    var n = this.n, r = this.r;
    for (var i = 0; i < n; i++) {
      var dy = y1[i] - y0[i], b = h * k[0][i] - dy, d = 0;
      for (var j = 0; j < 7; j++) d += D[j] * k[j][i];
      r.push(y0[i], dy, b, dy - h * k[6][i] - b, h * d);
    }
    this.t0.push(t0); this.h.push(h);
  };
  Dense.prototype.at = function (t, j) {
    var n = this.n, th = (t - this.t0[j]) / this.h[j], th1 = 1 - th, out = [], r = this.r;
    for (var i = 0, o = 5 * n * j; i < n; i++, o += 5) {
      out.push(r[o] + th * (r[o + 1] + th1 * (r[o + 2] + th * (r[o + 3] + th1 * r[o + 4]))));
    }
    return out;
  };
  Dense.prototype.find = function (t) {  // the last step starting at or before t
    var lo = 0, hi = this.t0.length - 1;
    while (lo < hi) {
      var mid = (lo + hi + 1) >> 1;
      if (this.t0[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  };

  function locate(ev, dense, j, ta, tb, ga) {
    // Illinois false position on the dense output of step j, bracket [ta, tb]
    var seg = {at: function (t) { return dense.at(t, j); }};
    var gb = ev.g(tb, seg.at(tb)), side = 0;
    for (var it = 0; it < 200 && Math.abs(tb - ta) > 1e-14 * (1 + Math.abs(tb)); it++) {
      var tc = (ta * gb - tb * ga) / (gb - ga);
      if (!(tc > Math.min(ta, tb) && tc < Math.max(ta, tb))) tc = 0.5 * (ta + tb);
      var gc = ev.g(tc, seg.at(tc));
      if (gc === 0) return tc;
      if ((gc > 0) === (gb > 0)) { tb = tc; gb = gc; if (side === -1) ga /= 2; side = -1; }
      else { ta = tc; ga = gc; if (side === 1) gb /= 2; side = 1; }
    }
    return tb;
  }

  function crossed(ev, ga, gb) {
    var up = ga < 0 && gb >= 0, down = ga > 0 && gb <= 0;
    return (ev.direction >= 0 && up) || (ev.direction <= 0 && down);
  }

  function solve(f, t0, y0, t1, opts) {
    opts = opts || {};
    var rtol = opts.rtol || 1e-10, atol = opts.atol || 1e-12;
    var events = opts.events || [], maxSteps = opts.maxSteps || 200000;
    var n = y0.length, ts = [t0], ys = [y0.slice()], dense = new Dense(n), nfev = 0;
    var fe = function (t, y) { nfev++; return f(t, y); };
    var t = t0, y = y0.slice(), k1 = fe(t, y), yt = new Array(n), err = new Array(n);
    var scale = new Array(n), i, s, j;
    var gs = events.map(function (ev) { return ev.g(t, y); });
    var h = Math.min(initialStep(fe, t0, y0, k1, 1, rtol, atol), t1 - t0);
    var result = {t: ts, y: ys, event: null, status: "done"};
    var rejected = false;
    for (var step = 0; t < t1; step++) {
      if (step > maxSteps || h < 1e-14 * (1 + Math.abs(t))) { result.status = "failed"; break; }
      if (t + h >= t1) h = t1 - t;
      var k = [k1];
      for (s = 1; s < 6; s++) {
        for (i = 0; i < n; i++) {
          var acc = y[i];
          for (j = 0; j < s; j++) acc += h * A[s][j] * k[j][i];
          yt[i] = acc;
        }
        k.push(fe(t + C[s] * h, yt.slice()));
      }
      var yn = new Array(n);
      for (i = 0; i < n; i++) {
        yn[i] = y[i] + h * (B[0] * k[0][i] + B[2] * k[2][i] + B[3] * k[3][i] + B[4] * k[4][i] +
          B[5] * k[5][i]);
      }
      var k7 = fe(t + h, yn);
      k.push(k7);
      for (i = 0; i < n; i++) {
        var e = 0;
        for (j = 0; j < 7; j++) e += E[j] * k[j][i];
        err[i] = h * e;
        scale[i] = atol + rtol * Math.max(Math.abs(y[i]), Math.abs(yn[i]));
      }
      var en = rmsNorm(err, scale);
      if (!(en <= 1)) {  // rejected (or not finite): a smaller step
        h *= isFinite(en) ? Math.max(0.2, 0.9 * Math.pow(en, -1 / 5)) : 0.1;
        rejected = true;
        continue;
      }
      dense.push(t, h, y, yn, k);
      var tn = t + h, hit = null;
      for (var q = 0; q < events.length; q++) {
        var g = events[q].g(tn, yn);
        if (crossed(events[q], gs[q], g)) {
          var te = locate(events[q], dense, dense.t0.length - 1, t, tn, gs[q]);
          if (hit === null || te < hit.t) hit = {index: q, t: te};
        }
        gs[q] = g;
      }
      if (hit !== null) {
        hit.y = dense.at(hit.t, dense.t0.length - 1);
        ts.push(hit.t); ys.push(hit.y);
        result.event = hit; result.status = "event";
        break;
      }
      ts.push(tn); ys.push(yn);
      t = tn; y = yn; k1 = k7;
      if (Math.abs(y[0]) > ESCAPE || Math.abs(y[1]) > ESCAPE) { result.status = "escaped"; break; }
      var factor = en === 0 ? 10 : Math.min(10, 0.9 * Math.pow(en, -1 / 5));
      h *= rejected ? Math.min(1, factor) : factor;  // as scipy: no growth after a rejection
      rejected = false;
    }
    result.nfev = nfev;
    result.sol = function (tq) {
      if (dense.t0.length === 0 || tq <= t0) return ys[0].slice();
      return dense.at(tq, dense.find(tq));
    };
    return result;
  }

  function oscillator(accel, t0, y0, t1, opts) {
    opts = opts || {};
    var rtol = opts.rtol || 1e-10, atol = opts.atol || 1e-12;
    var events = opts.events || [], maxSteps = opts.maxSteps || 200000;
    var a21 = A[1][0], a31 = A[2][0], a32 = A[2][1], a41 = A[3][0], a42 = A[3][1], a43 = A[3][2];
    var a51 = A[4][0], a52 = A[4][1], a53 = A[4][2], a54 = A[4][3];
    var a61 = A[5][0], a62 = A[5][1], a63 = A[5][2], a64 = A[5][3], a65 = A[5][4];
    var b1 = B[0], b3 = B[2], b4 = B[3], b5 = B[4], b6 = B[5];
    var e1 = E[0], e3 = E[2], e4 = E[3], e5 = E[4], e6 = E[5], e7 = E[6];
    var d1 = D[0], d3 = D[2], d4 = D[3], d5 = D[4], d6 = D[5], d7 = D[6];
    var ts = [t0], ys = [[y0[0], y0[1]]], T0 = [], H = [], R = [], nfev = 1;
    var t = t0, x = y0[0], v = y0[1], kx1 = v, kv1 = accel(x, v);
    var gs = events.map(function (ev) { return ev.g(t, [x, v]); });
    var h = Math.min(initialStep(function (tt, y) { nfev++; return [y[1], accel(y[0], y[1])]; },
      t0, [x, v], [kx1, kv1], 1, rtol, atol), t1 - t0);
    var result = {t: ts, y: ys, event: null, status: "done"}, rejected = false;
    var at = function (tq, j) {
      var th = (tq - T0[j]) / H[j], th1 = 1 - th, o = 10 * j;
      return [R[o] + th * (R[o + 1] + th1 * (R[o + 2] + th * (R[o + 3] + th1 * R[o + 4]))),
        R[o + 5] + th * (R[o + 6] + th1 * (R[o + 7] + th * (R[o + 8] + th1 * R[o + 9])))];
    };
    for (var step = 0; t < t1; step++) {
      if (step > maxSteps || h < 1e-14 * (1 + Math.abs(t))) { result.status = "failed"; break; }
      if (t + h >= t1) h = t1 - t;
      var x2 = x + h * a21 * kx1, v2 = v + h * a21 * kv1;
      var kx2 = v2, kv2 = accel(x2, v2);
      var x3 = x + h * (a31 * kx1 + a32 * kx2), v3 = v + h * (a31 * kv1 + a32 * kv2);
      var kx3 = v3, kv3 = accel(x3, v3);
      var x4 = x + h * (a41 * kx1 + a42 * kx2 + a43 * kx3);
      var v4 = v + h * (a41 * kv1 + a42 * kv2 + a43 * kv3);
      var kx4 = v4, kv4 = accel(x4, v4);
      var x5 = x + h * (a51 * kx1 + a52 * kx2 + a53 * kx3 + a54 * kx4);
      var v5 = v + h * (a51 * kv1 + a52 * kv2 + a53 * kv3 + a54 * kv4);
      var kx5 = v5, kv5 = accel(x5, v5);
      var x6 = x + h * (a61 * kx1 + a62 * kx2 + a63 * kx3 + a64 * kx4 + a65 * kx5);
      var v6 = v + h * (a61 * kv1 + a62 * kv2 + a63 * kv3 + a64 * kv4 + a65 * kv5);
      var kx6 = v6, kv6 = accel(x6, v6);
      var xn = x + h * (b1 * kx1 + b3 * kx3 + b4 * kx4 + b5 * kx5 + b6 * kx6);
      var vn = v + h * (b1 * kv1 + b3 * kv3 + b4 * kv4 + b5 * kv5 + b6 * kv6);
      var kx7 = vn, kv7 = accel(xn, vn);
      nfev += 6;
      var ex = h * (e1 * kx1 + e3 * kx3 + e4 * kx4 + e5 * kx5 + e6 * kx6 + e7 * kx7);
      var ev = h * (e1 * kv1 + e3 * kv3 + e4 * kv4 + e5 * kv5 + e6 * kv6 + e7 * kv7);
      var sx = atol + rtol * Math.max(Math.abs(x), Math.abs(xn));
      var sv = atol + rtol * Math.max(Math.abs(v), Math.abs(vn));
      var en = Math.sqrt(((ex / sx) * (ex / sx) + (ev / sv) * (ev / sv)) / 2);
      if (!(en <= 1)) {
        h *= isFinite(en) ? Math.max(0.2, 0.9 * Math.pow(en, -1 / 5)) : 0.1;
        rejected = true;
        continue;
      }
      var dx = xn - x, dv = vn - v, bx = h * kx1 - dx, bv = h * kv1 - dv;
      R.push(x, dx, bx, dx - h * kx7 - bx,
        h * (d1 * kx1 + d3 * kx3 + d4 * kx4 + d5 * kx5 + d6 * kx6 + d7 * kx7),
        v, dv, bv, dv - h * kv7 - bv,
        h * (d1 * kv1 + d3 * kv3 + d4 * kv4 + d5 * kv5 + d6 * kv6 + d7 * kv7));
      T0.push(t); H.push(h);
      var tn = t + h, hit = null, j = T0.length - 1;
      if (events.length) {
        var yn = [xn, vn], dense = {at: at};
        for (var q = 0; q < events.length; q++) {
          var g = events[q].g(tn, yn);
          if (crossed(events[q], gs[q], g)) {
            var te = locate(events[q], dense, j, t, tn, gs[q]);
            if (hit === null || te < hit.t) hit = {index: q, t: te};
          }
          gs[q] = g;
        }
      }
      if (hit !== null) {
        hit.y = at(hit.t, j);
        ts.push(hit.t); ys.push(hit.y);
        result.event = hit; result.status = "event";
        break;
      }
      ts.push(tn); ys.push([xn, vn]);
      t = tn; x = xn; v = vn; kx1 = kx7; kv1 = kv7;
      if (Math.abs(x) > ESCAPE || Math.abs(v) > ESCAPE) { result.status = "escaped"; break; }
      var factor = en === 0 ? 10 : Math.min(10, 0.9 * Math.pow(en, -1 / 5));
      h *= rejected ? Math.min(1, factor) : factor;
      rejected = false;
    }
    result.nfev = nfev;
    result.sol = function (tq) {
      if (T0.length === 0 || tq <= t0) return ys[0].slice();
      var lo = 0, hi = T0.length - 1;
      while (lo < hi) {
        var mid = (lo + hi + 1) >> 1;
        if (T0[mid] <= tq) lo = mid; else hi = mid - 1;
      }
      return at(tq, lo);
    };
    return result;
  }

  global.OscDopri = {solve: solve, oscillator: oscillator};
})(this);

// gutree replay page (docs/render.md). Plain JavaScript, no library, no build step, no
// network: the data is the base64 text of a gzipped container (gutree/render/pack.py),
// decoded with the browser's DecompressionStream.
//
// Parts, in order: decoding; the trials' frames; the scene (map, agents, layers); the
// timeline (event strip and chart); the decisions explained; controls, keys and the
// address; the frame loop; the benchmark (window.gutree.bench).
"use strict";

(function () {
  // ------------------------------------------------------------------ constants
  const TICKS_PER_SECOND = 30; // at 1x
  const SPEEDS = [1, 2, 4, 8, 16, 32, 64];
  const Q = 65535;
  const PATROL = 0, ATTACK = 1, DEFEND = 2, CIRCLE = 3; // formation codes (codes.py)
  const ADVANCE = 0, RETREAT = 1, HOLD = 2; // move codes
  const STATES = ["advance", "attack", "defend", "retreat", "hold", "dead", "circle"];
  const COLOURS = {
    sand: "rgb(240,234,214)",
    zone: "rgba(200,40,40,0.06)",
    zoneEdge: "rgba(200,40,40,0.35)",
    mountain: "rgb(139,110,80)",
    mountainEdge: "rgb(90,70,50)",
    gold: "rgb(225,170,20)",
    grey: "rgb(150,150,150)",
    groups: ["rgb(30,80,200)", "rgb(0,150,190)", "rgb(110,60,200)"],
    groupLines: ["rgba(120,150,230,0.8)", "rgba(110,200,220,0.8)", "rgba(170,140,230,0.8)"],
    alien: "rgb(200,40,40)",
    alienIdle: "rgb(235,120,120)",
    alienLine: "rgba(235,150,150,0.8)",
    hitExplorer: "rgb(255,140,0)",
    hitAlien: "rgb(170,0,0)",
    hpGood: "rgb(30,180,40)",
    hpLost: "rgb(200,30,30)",
    energy: "rgb(40,110,230)",
    energyLost: "rgb(190,190,190)",
    sensingE: "rgba(30,80,200,0.25)",
    sensingA: "rgba(200,40,40,0.2)",
    comm: "rgba(0,140,60,0.25)",
    graph: "rgba(0,140,60,0.55)",
    unit: "rgba(40,40,40,0.35)",
  };

  // ------------------------------------------------------------------ decoding
  function base64Bytes(text) {
    const bin = atob(text);
    const out = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out;
  }

  async function gunzip(bytes) {
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("gzip"));
    return new Uint8Array(await new Response(stream).arrayBuffer());
  }

  const TYPED = {
    uint8: Uint8Array, int8: Int8Array, uint16: Uint16Array, int16: Int16Array,
    int32: Int32Array, uint32: Uint32Array, float32: Float32Array, float64: Float64Array,
  };

  // The container: "GUTR", uint32 version, uint32 header length, the JSON header, then
  // the arrays, each at a multiple of 8 from the first (pack.py).
  function unpack(bytes) {
    const magic = String.fromCharCode(bytes[0], bytes[1], bytes[2], bytes[3]);
    if (magic !== "GUTR") throw new Error("not a gutree replay container");
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    const length = view.getUint32(8, true);
    const header = JSON.parse(new TextDecoder().decode(bytes.subarray(12, 12 + length)));
    let base = 12 + length;
    base += (8 - (base % 8)) % 8;
    const arrays = {};
    for (const [name, [dtype, shape, offset, nbytes]] of Object.entries(header.arrays)) {
      const Type = TYPED[dtype];
      const data = new Type(bytes.buffer, bytes.byteOffset + base + offset,
        nbytes / Type.BYTES_PER_ELEMENT);
      arrays[name] = { data, shape };
    }
    return { header, arrays };
  }

  // Quantised channels: running sums of int16 differences, in uint16 arithmetic.
  function undelta(arr) {
    const rows = arr.shape[0];
    const width = rows ? arr.data.length / rows : 0;
    const d = new Uint16Array(arr.data.buffer, arr.data.byteOffset, arr.data.length);
    const out = new Uint16Array(d.length);
    for (let j = 0; j < width; j++) out[j] = d[j];
    for (let f = 1; f < rows; f++) {
      const o = f * width, p = o - width;
      for (let j = 0; j < width; j++) out[o + j] = out[p + j] + d[o + j];
    }
    return out;
  }

  // ------------------------------------------------------------------ trials
  class Trial {
    constructor(h, arrays, index) {
      const p = h.prefix;
      const a = (name) => arrays[p + name];
      this.h = h;
      this.index = index;
      this.ne = h.n_explorers;
      this.na = h.n_aliens;
      this.n = this.ne + this.na;
      this.scene = h.scene;
      this.ticks = a("ticks").data;
      this.F = this.ticks.length;
      this.lastTick = this.ticks[this.F - 1];
      this.pos = undelta(a("pos"));
      this.hp = undelta(a("hp"));
      this.energy = undelta(a("energy"));
      this.kPos = h.tops.pos / Q;
      this.kHp = h.tops.hp / Q;
      this.kEnergy = h.tops.energy / Q;
      for (const name of ["alive", "formation", "target", "group", "move", "unit", "need",
        "hits", "series"]) {
        this[name] = a(name).data;
      }
      this.decisions = h.decisions;
      this.docs = h.docs;
      this.xs = new Float32Array(this.n);
      this.ys = new Float32Array(this.n);
      this.label = index === 0 ? "A" : "B";
    }

    // Index of the last frame at or before `tick` (0 before the first).
    frameAt(tick) {
      const t = this.ticks;
      let lo = 0, hi = this.F - 1;
      if (tick >= t[hi]) return hi;
      while (lo < hi) {
        const mid = (lo + hi + 1) >> 1;
        if (t[mid] <= tick) lo = mid; else hi = mid - 1;
      }
      return lo;
    }

    // Positions at a (fractional) tick into this.xs / this.ys: linear between frames.
    positionsAt(tick) {
      const k = this.frameAt(tick);
      const n = this.n, kp = this.kPos, pos = this.pos;
      let f = 0;
      if (k + 1 < this.F && tick > this.ticks[k]) {
        f = Math.min(1, (tick - this.ticks[k]) / (this.ticks[k + 1] - this.ticks[k]));
      }
      const o = k * n * 2, o2 = (k + 1) * n * 2;
      for (let i = 0; i < n; i++) {
        let x = pos[o + 2 * i], y = pos[o + 2 * i + 1];
        if (f > 0 && this.alive[k * n + i]) {
          x += (pos[o2 + 2 * i] - x) * f;
          y += (pos[o2 + 2 * i + 1] - y) * f;
        }
        this.xs[i] = x * kp;
        this.ys[i] = y * kp;
      }
      return k;
    }

    state(k, i) {
      const j = k * this.n + i;
      if (!this.alive[j]) return 5;
      if (i >= this.ne) return this.target[j] >= 0 ? 1 : 0;
      const move = this.move[k * this.ne + i];
      if (move === RETREAT) return 3;
      if (move === HOLD) return 4;
      const form = this.formation[j];
      if (form === ATTACK) return 1;
      if (form === DEFEND) return 2;
      if (form === CIRCLE) return 6;
      return 0;
    }

    counts(k) {
      const s = this.series, o = k * 5, sc = this.scene;
      return {
        aliveE: s[o], aliveA: s[o + 1],
        hpE: s[o + 2], hpA: s[o + 3], energyE: s[o + 4],
        hpEPct: 100 * s[o + 2] / (this.ne * sc.initial_hp),
        hpAPct: 100 * s[o + 3] / Math.max(1, this.na * sc.initial_hp),
        energyEPct: 100 * s[o + 4] / (this.ne * sc.initial_energy),
      };
    }

    // The decision in force at `tick`: the last one at or before it (-1: none yet).
    decisionAt(tick) {
      let d = -1;
      for (let i = 0; i < this.decisions.length; i++) {
        if (this.decisions[i].tick <= tick) d = i; else break;
      }
      return d;
    }
  }

  // ------------------------------------------------------------------ page state
  const S = {
    trials: [],
    tick: 0,
    lastTick: 0,
    playing: false,
    speed: 8,
    zoom: 1,
    cx: 0,
    cy: 0,
    show: { units: true, targets: true, hits: true, bars: true, sensing: false, comm: false,
      graph: false },
    selected: null, // {trial, decision, summary}
    dirty: true,
    hashTime: 0,
    scenes: [],
    timelines: [],
    bench: null,
  };

  const $ = (id) => document.getElementById(id);
  function el(tag, attrs, ...children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (k === "class") e.className = v;
      else if (k === "text") e.textContent = v;
      else e.setAttribute(k, v);
    }
    for (const c of children) e.append(c);
    return e;
  }

  function fmt(v, digits = 4) {
    if (v === null || v === undefined) return "n/a";
    if (typeof v !== "number") return String(v);
    if (Number.isInteger(v)) return String(v);
    return String(Number(v.toPrecision(digits)));
  }

  function num(v, digits) {
    const s = el("span", { class: "num", text: fmt(v, digits) });
    s.dataset.v = String(v);
    return s;
  }

  // ------------------------------------------------------------------ the scene
  class Scene {
    constructor(trial) {
      this.trial = trial;
      this.root = el("div", { class: "scene" });
      this.title = el("h2", { text: `${S.trials.length > 1 ? trial.label + ": " : ""}${trial.h.title}` });
      this.canvas = el("canvas", { id: `scene-${trial.index}` });
      this.readout = el("div", { class: "readout", id: `readout-${trial.index}` });
      this.root.append(this.title, this.canvas, this.readout);
      this.ctx = this.canvas.getContext("2d");
      this.layer = document.createElement("canvas");
      this.w = 0;
      this.h = 0;
      this.k = 1;
      this.fields = {};
      for (const [key, label] of [["tick", "tick"], ["alive-e", "explorers"],
        ["alive-a", "aliens"], ["hp-e", "explorers' HP %"], ["hp-a", "aliens' HP %"],
        ["energy-e", "explorers' energy %"], ["decision", "decision in force"]]) {
        const v = el("b", { "data-k": key });
        this.fields[key] = v;
        this.readout.append(el("span", { text: ` ${label} ` }), v);
      }
    }

    resize() {
      const dpr = window.devicePixelRatio || 1;
      const w = Math.max(50, this.canvas.clientWidth), h = Math.max(50, this.canvas.clientHeight);
      this.canvas.width = Math.round(w * dpr);
      this.canvas.height = Math.round(h * dpr);
      this.layer.width = this.canvas.width;
      this.layer.height = this.canvas.height;
      this.w = w;
      this.h = h;
      this.dpr = dpr;
      this.drawStatic();
    }

    // World to screen (CSS pixels): the map fitted, zoomed about (S.cx, S.cy), y upwards.
    transform() {
      const m = this.trial.scene.map;
      const fit = 0.98 * Math.min(this.w / m[0], this.h / m[1]);
      this.k = fit * S.zoom;
      this.ox = this.w / 2 - S.cx * this.k;
      this.oy = this.h / 2 + S.cy * this.k;
    }

    sx(x) { return this.ox + x * this.k; }
    sy(y) { return this.oy - y * this.k; }
    wx(px) { return (px - this.ox) / this.k; }
    wy(py) { return (this.oy - py) / this.k; }

    drawStatic() {
      this.transform();
      const c = this.layer.getContext("2d");
      const sc = this.trial.scene;
      c.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
      c.fillStyle = "#fff";
      c.fillRect(0, 0, this.w, this.h);
      c.fillStyle = COLOURS.sand;
      c.fillRect(this.sx(0), this.sy(sc.map[1]), sc.map[0] * this.k, sc.map[1] * this.k);
      const [zx0, zx1, margin] = sc.alien_zone;
      c.fillStyle = COLOURS.zone;
      c.strokeStyle = COLOURS.zoneEdge;
      c.setLineDash([6, 4]);
      const zy1 = sc.map[1] - margin;
      c.fillRect(this.sx(zx0), this.sy(zy1), (zx1 - zx0) * this.k, (zy1 - margin) * this.k);
      c.strokeRect(this.sx(zx0), this.sy(zy1), (zx1 - zx0) * this.k, (zy1 - margin) * this.k);
      c.setLineDash([]);
      c.fillStyle = COLOURS.mountain;
      c.strokeStyle = COLOURS.mountainEdge;
      for (const poly of sc.mountains) {
        c.beginPath();
        poly.forEach(([x, y], i) => (i ? c.lineTo(this.sx(x), this.sy(y)) : c.moveTo(this.sx(x), this.sy(y))));
        c.closePath();
        c.fill();
        c.stroke();
      }
      const [sx, sy] = sc.start;
      c.strokeStyle = COLOURS.grey;
      c.lineWidth = 2;
      c.strokeRect(this.sx(sx) - 5, this.sy(sy) - 5, 10, 10);
      const [tx, ty] = sc.treasure;
      c.strokeStyle = COLOURS.gold;
      c.lineWidth = 1.5;
      c.beginPath();
      c.arc(this.sx(tx), this.sy(ty), sc.circling_radius * this.k, 0, 2 * Math.PI);
      c.stroke();
      c.fillStyle = COLOURS.gold;
      c.beginPath();
      c.arc(this.sx(tx), this.sy(ty), Math.max(4, 2 * this.k), 0, 2 * Math.PI);
      c.fill();
      c.lineWidth = 1;
    }

    draw(tick) {
      const t = this.trial, c = this.ctx;
      const k = t.positionsAt(tick);
      c.setTransform(1, 0, 0, 1, 0, 0);
      c.drawImage(this.layer, 0, 0);
      c.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
      const xs = t.xs, ys = t.ys, n = t.n, ne = t.ne, base = k * n;
      const px = new Float32Array(n), py = new Float32Array(n);
      for (let i = 0; i < n; i++) {
        px[i] = this.ox + xs[i] * this.k;
        py[i] = this.oy - ys[i] * this.k;
      }
      const alive = t.alive;
      if (S.show.sensing) {
        this.rings(c, px, py, base, 0, ne, t.scene.explorer_sensing_range, COLOURS.sensingE);
        this.rings(c, px, py, base, ne, n, t.scene.alien_sensing_range, COLOURS.sensingA);
      }
      if (S.show.comm) this.rings(c, px, py, base, 0, ne, t.scene.communication_range, COLOURS.comm);
      if (S.show.graph) this.graph(c, px, py, base);
      if (S.show.units) this.units(c, px, py, k);
      if (S.show.targets) this.targets(c, px, py, base);
      if (S.show.hits) this.hits(c, px, py, base);
      this.agents(c, px, py, k);
      const rE = t.scene.explorer_radius * this.k;
      if (S.show.bars && rE >= 3) this.bars(c, px, py, k);
      if (S.selected && S.selected.trial === t.index && S.selected.agent !== undefined) {
        const i = S.selected.agent;
        c.strokeStyle = "#000";
        c.lineWidth = 2;
        c.beginPath();
        c.arc(px[i], py[i], Math.max(6, 2 * rE), 0, 2 * Math.PI);
        c.stroke();
        c.lineWidth = 1;
      }
      this.updateReadout(k, tick);
      return k;
    }

    rings(c, px, py, base, lo, hi, range, colour) {
      const r = range * this.k, alive = this.trial.alive;
      c.strokeStyle = colour;
      c.beginPath();
      for (let i = lo; i < hi; i++) {
        if (!alive[base + i]) continue;
        c.moveTo(px[i] + r, py[i]);
        c.arc(px[i], py[i], r, 0, 2 * Math.PI);
      }
      c.stroke();
    }

    // Living explorers within communication range of each other (a grid of cells of
    // that size: only neighbouring cells are compared).
    graph(c, px, py, base) {
      const t = this.trial, ne = t.ne, alive = t.alive, range = t.scene.communication_range;
      const cells = new Map();
      for (let i = 0; i < ne; i++) {
        if (!alive[base + i]) continue;
        const key = Math.floor(t.xs[i] / range) * 100003 + Math.floor(t.ys[i] / range);
        if (!cells.has(key)) cells.set(key, []);
        cells.get(key).push(i);
      }
      const r2 = range * range;
      c.strokeStyle = COLOURS.graph;
      c.beginPath();
      for (let i = 0; i < ne; i++) {
        if (!alive[base + i]) continue;
        const gx = Math.floor(t.xs[i] / range), gy = Math.floor(t.ys[i] / range);
        for (let dx = -1; dx <= 1; dx++) {
          for (let dy = -1; dy <= 1; dy++) {
            const list = cells.get((gx + dx) * 100003 + gy + dy);
            if (!list) continue;
            for (const j of list) {
              if (j <= i) continue;
              const ddx = t.xs[i] - t.xs[j], ddy = t.ys[i] - t.ys[j];
              if (ddx * ddx + ddy * ddy <= r2) {
                c.moveTo(px[i], py[i]);
                c.lineTo(px[j], py[j]);
              }
            }
          }
        }
      }
      c.stroke();
    }

    // Each formation unit: a dashed circle around its members.
    units(c, px, py, k) {
      const t = this.trial, ne = t.ne, base = k * t.n;
      const acc = new Map();
      for (let i = 0; i < ne; i++) {
        const u = t.unit[k * ne + i];
        if (u < 0 || !t.alive[base + i]) continue;
        let a = acc.get(u);
        if (!a) { a = [0, 0, 0, []]; acc.set(u, a); }
        a[0] += px[i]; a[1] += py[i]; a[2] += 1; a[3].push(i);
      }
      c.strokeStyle = COLOURS.unit;
      c.setLineDash([3, 3]);
      c.beginPath();
      const pad = t.scene.explorer_radius * this.k + 3;
      for (const [, a] of acc) {
        if (a[2] < 2) continue;
        const cx = a[0] / a[2], cy = a[1] / a[2];
        let r = 0;
        for (const i of a[3]) r = Math.max(r, Math.hypot(px[i] - cx, py[i] - cy));
        c.moveTo(cx + r + pad, cy);
        c.arc(cx, cy, r + pad, 0, 2 * Math.PI);
      }
      c.stroke();
      c.setLineDash([]);
    }

    targets(c, px, py, base) {
      const t = this.trial, ne = t.ne, n = t.n, alive = t.alive;
      const paths = [new Path2D(), new Path2D(), new Path2D(), new Path2D()];
      for (let i = 0; i < n; i++) {
        const g = t.target[base + i];
        if (g < 0 || !alive[base + i]) continue;
        const j = i < ne ? ne + g : g;
        if (j >= n || !alive[base + j]) continue;
        const p = i < ne ? paths[t.group[base + i] % 3] : paths[3];
        p.moveTo(px[i], py[i]);
        p.lineTo(px[j], py[j]);
      }
      for (let g = 0; g < 3; g++) {
        c.strokeStyle = COLOURS.groupLines[g];
        c.stroke(paths[g]);
      }
      c.strokeStyle = COLOURS.alienLine;
      c.stroke(paths[3]);
    }

    // The hits since the frame before: attacker to its target of this frame.
    hits(c, px, py, base) {
      const t = this.trial, ne = t.ne, n = t.n;
      const pe = new Path2D(), pa = new Path2D();
      for (let i = 0; i < n; i++) {
        if (!t.hits[base + i]) continue;
        const g = t.target[base + i];
        if (g < 0) continue;
        const j = i < ne ? ne + g : g;
        if (j >= n) continue;
        const p = i < ne ? pe : pa;
        p.moveTo(px[i], py[i]);
        p.lineTo(px[j], py[j]);
      }
      c.lineWidth = 2.5;
      c.strokeStyle = COLOURS.hitExplorer;
      c.stroke(pe);
      c.strokeStyle = COLOURS.hitAlien;
      c.stroke(pa);
      c.lineWidth = 1;
    }

    agents(c, px, py, k) {
      const t = this.trial, ne = t.ne, n = t.n, base = k * n;
      const rE = Math.max(2, 0.8 * t.scene.explorer_radius * this.k);
      const rA = Math.max(2.5, 0.8 * t.scene.alien_radius * this.k);
      const fill = {}; // colour -> Path2D
      const ring = {};
      const dead = new Path2D();
      const rim = new Path2D();
      const add = (table, colour) => (table[colour] || (table[colour] = new Path2D()));
      for (let i = 0; i < n; i++) {
        const x = px[i], y = py[i];
        const st = t.state(k, i);
        const r = i < ne ? rE : rA;
        if (st === 5) {
          const h = 0.6 * r;
          dead.moveTo(x - h, y - h); dead.lineTo(x + h, y + h);
          dead.moveTo(x - h, y + h); dead.lineTo(x + h, y - h);
          continue;
        }
        if (i >= ne) {
          const p = add(fill, st === 1 ? COLOURS.alien : COLOURS.alienIdle);
          p.moveTo(x + r, y);
          p.arc(x, y, r, 0, 2 * Math.PI);
          continue;
        }
        const colour = COLOURS.groups[t.group[base + i] % 3];
        if (st === 3) { // retreat: an open ring
          const p = add(ring, colour);
          p.moveTo(x + r, y);
          p.arc(x, y, r, 0, 2 * Math.PI);
          continue;
        }
        const p = add(fill, colour);
        if (st === 1) { // attack: triangle
          p.moveTo(x, y - r); p.lineTo(x - r, y + 0.8 * r); p.lineTo(x + r, y + 0.8 * r); p.closePath();
        } else if (st === 2) { // defend: diamond
          p.moveTo(x, y - r); p.lineTo(x + r, y); p.lineTo(x, y + r); p.lineTo(x - r, y); p.closePath();
        } else if (st === 4) { // hold: square
          p.rect(x - 0.8 * r, y - 0.8 * r, 1.6 * r, 1.6 * r);
        } else { // advance (and circling, with a gold rim)
          p.moveTo(x + r, y);
          p.arc(x, y, r, 0, 2 * Math.PI);
          if (st === 6) { rim.moveTo(x + r, y); rim.arc(x, y, r, 0, 2 * Math.PI); }
        }
      }
      for (const [colour, p] of Object.entries(fill)) { c.fillStyle = colour; c.fill(p); }
      c.lineWidth = 2;
      for (const [colour, p] of Object.entries(ring)) { c.strokeStyle = colour; c.stroke(p); }
      c.strokeStyle = COLOURS.gold;
      c.stroke(rim);
      c.strokeStyle = COLOURS.grey;
      c.stroke(dead);
      c.lineWidth = 1;
    }

    bars(c, px, py, k) {
      const t = this.trial, n = t.n, ne = t.ne, base = k * n, sc = t.scene;
      const good = new Path2D(), lost = new Path2D(), en = new Path2D(), enLost = new Path2D();
      const rE = t.scene.explorer_radius * this.k, rA = t.scene.alien_radius * this.k;
      const hb = Math.max(2, 0.3 * rE);
      for (let i = 0; i < n; i++) {
        if (!t.alive[base + i]) continue;
        const r = i < ne ? rE : rA;
        const x0 = px[i] - r, w = 2 * r, y0 = py[i] - r - 2 * hb - 2;
        const fh = Math.min(1, t.hp[base + i] * t.kHp / sc.initial_hp);
        const fe = Math.min(1, t.energy[base + i] * t.kEnergy / sc.initial_energy);
        good.rect(x0, y0, w * fh, hb);
        lost.rect(x0 + w * fh, y0, w * (1 - fh), hb);
        en.rect(x0, y0 + hb, w * fe, hb);
        enLost.rect(x0 + w * fe, y0 + hb, w * (1 - fe), hb);
      }
      c.fillStyle = COLOURS.hpGood; c.fill(good);
      c.fillStyle = COLOURS.hpLost; c.fill(lost);
      c.fillStyle = COLOURS.energy; c.fill(en);
      c.fillStyle = COLOURS.energyLost; c.fill(enLost);
    }

    updateReadout(k, tick) {
      const t = this.trial, q = t.counts(k), f = this.fields;
      const shown = Math.min(Math.floor(tick), t.lastTick);
      set(f.tick, shown);
      set(f["alive-e"], `${q.aliveE}/${t.ne}`);
      set(f["alive-a"], `${q.aliveA}/${t.na}`);
      set(f["hp-e"], q.hpEPct.toFixed(1));
      set(f["hp-a"], q.hpAPct.toFixed(1));
      set(f["energy-e"], q.energyEPct.toFixed(1));
      const d = t.decisionAt(tick);
      set(f.decision, d < 0 ? "none yet: patrol towards the treasure"
        : `#${d + 1} @${t.decisions[d].tick}: ${t.decisions[d].orders}`);
      this.readout.dataset.frame = k;
      this.readout.dataset.tick = t.ticks[k];
    }

    // The living explorer nearest to a click (CSS pixels), within 12 px, or -1.
    pick(mx, my) {
      const t = this.trial, k = t.frameAt(S.tick), base = k * t.n;
      let best = -1, bestD = 144;
      for (let i = 0; i < t.ne; i++) {
        if (!t.alive[base + i]) continue;
        const dx = this.sx(t.xs[i]) - mx, dy = this.sy(t.ys[i]) - my;
        const d = dx * dx + dy * dy;
        if (d < bestD) { bestD = d; best = i; }
      }
      return best;
    }
  }

  function set(node, text) {
    const s = String(text);
    if (node.textContent !== s) node.textContent = s;
  }

  // ------------------------------------------------------------------ the timeline
  class Timeline {
    constructor(trial) {
      this.trial = trial;
      this.root = el("div", { class: "timeline" });
      const label = S.trials.length > 1 ? `${trial.label}: ` : "";
      this.root.append(el("div", { class: "label", text: `${label}events and the team over time` }));
      this.track = el("div", { class: "track" });
      this.strip = el("canvas", { class: "strip", id: `strip-${trial.index}` });
      this.chart = el("canvas", { class: "chart", id: `chart-${trial.index}` });
      this.cursor = el("div", { class: "cursor" });
      this.track.append(this.strip, this.chart, this.cursor);
      this.root.append(this.track, this.keys());
      this.strip.addEventListener("click", (e) => this.click(e, true));
      this.chart.addEventListener("click", (e) => this.click(e, false));
    }

    keys() {
      const k = el("div", { class: "keys" });
      const items = [["rgb(30,80,200)", "decision"], ["rgb(200,40,40)", "alien killed"],
        ["rgb(20,20,60)", "explorer died"], ["rgb(255,140,0)", "needs event"],
        ["rgb(150,0,150)", "disengagement"], ["rgb(30,80,200)", "explorers alive"],
        ["rgb(200,40,40)", "aliens alive"], ["rgba(30,80,200,0.5)", "explorers' HP (dashed)"],
        ["rgba(200,40,40,0.5)", "aliens' HP (dashed)"], ["rgb(0,150,60)", "explorers' energy"]];
      for (const [colour, text] of items) {
        const sw = el("span", { class: "swatch" });
        sw.style.background = colour;
        k.append(el("span", {}, sw, text));
      }
      return k;
    }

    x(tick) { return (tick / Math.max(1, S.lastTick)) * this.w; }

    resize() {
      const dpr = window.devicePixelRatio || 1;
      this.w = Math.max(50, this.strip.clientWidth);
      for (const cv of [this.strip, this.chart]) {
        cv.width = Math.round(cv.clientWidth * dpr);
        cv.height = Math.round(cv.clientHeight * dpr);
      }
      this.dpr = dpr;
      this.drawStrip();
      this.drawChart();
    }

    drawStrip() {
      const t = this.trial, c = this.strip.getContext("2d"), h = this.strip.clientHeight;
      c.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
      c.fillStyle = "#fff";
      c.fillRect(0, 0, this.w, h);
      const mark = (tick, y0, y1, colour) => {
        c.strokeStyle = colour;
        c.beginPath();
        c.moveTo(Math.round(this.x(tick)) + 0.5, y0);
        c.lineTo(Math.round(this.x(tick)) + 0.5, y1);
        c.stroke();
      };
      t.decisions.forEach((d) => mark(d.tick, 1, 11, d.explained === "explained" ? "rgb(30,80,200)" : "rgb(150,170,220)"));
      for (const [tick] of t.h.events.kills) mark(tick, 12, 22, "rgb(200,40,40)");
      for (const [tick] of t.h.events.deaths) mark(tick, 17, 27, "rgb(20,20,60)");
      for (const [tick] of t.h.events.needs) mark(tick, 27, 33, "rgb(255,140,0)");
      if (t.h.events.disengaged >= 0) {
        c.lineWidth = 2;
        mark(t.h.events.disengaged, 0, h, "rgb(150,0,150)");
        c.lineWidth = 1;
      }
    }

    drawChart() {
      const t = this.trial, c = this.chart.getContext("2d"), h = this.chart.clientHeight;
      c.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
      c.fillStyle = "#fff";
      c.fillRect(0, 0, this.w, h);
      c.strokeStyle = "#eee";
      for (const f of [0.25, 0.5, 0.75]) {
        c.beginPath(); c.moveTo(0, h * f); c.lineTo(this.w, h * f); c.stroke();
      }
      const sc = t.scene, s = t.series;
      const lines = [
        [0, t.ne, "rgb(30,80,200)", []], [1, Math.max(1, t.na), "rgb(200,40,40)", []],
        [2, t.ne * sc.initial_hp, "rgba(30,80,200,0.6)", [4, 3]],
        [3, Math.max(1, t.na) * sc.initial_hp, "rgba(200,40,40,0.6)", [4, 3]],
        [4, t.ne * sc.initial_energy, "rgb(0,150,60)", []],
      ];
      const step = Math.max(1, Math.floor(t.F / (2 * this.w)));
      for (const [col, top, colour, dash] of lines) {
        c.strokeStyle = colour;
        c.setLineDash(dash);
        c.beginPath();
        for (let k = 0; k < t.F; k += step) {
          const x = this.x(t.ticks[k]), y = h - 2 - (h - 4) * s[k * 5 + col] / top;
          if (k === 0) c.moveTo(x, y); else c.lineTo(x, y);
        }
        const last = t.F - 1;
        c.lineTo(this.x(t.ticks[last]), h - 2 - (h - 4) * s[last * 5 + col] / top);
        c.stroke();
      }
      c.setLineDash([]);
    }

    moveCursor(tick) {
      const left = Math.round(this.x(Math.min(tick, S.lastTick)));
      if (this.cursorLeft !== left) {
        this.cursor.style.transform = `translateX(${left}px)`;
        this.cursorLeft = left;
      }
    }

    click(e, strip) {
      const r = this.strip.getBoundingClientRect();
      const tick = Math.round(((e.clientX - r.left) / this.w) * S.lastTick);
      if (strip) {
        let best = -1, bestD = 6;
        this.trial.decisions.forEach((d, i) => {
          const dist = Math.abs(this.x(d.tick) - (e.clientX - r.left));
          if (dist < bestD) { bestD = dist; best = i; }
        });
        if (best >= 0) { selectDecision(this.trial.index, best, 0, true); return; }
      }
      seek(tick);
    }
  }

  // ------------------------------------------------------------------ decisions explained
  function buildDecisionList() {
    const box = $("decision-list");
    box.textContent = "";
    const rows = [];
    for (const t of S.trials) {
      t.decisions.forEach((d, i) => rows.push([d.tick, t.index, i]));
    }
    rows.sort((a, b) => a[0] - b[0] || a[1] - b[1]);
    for (const [tick, ti, i] of rows) {
      const t = S.trials[ti], d = t.decisions[i];
      const prefix = S.trials.length > 1 ? `${t.label} ` : "";
      const row = el("div", { text: `${prefix}#${i + 1} @${tick}: ${d.orders}` });
      row.id = `decision-${ti}-${i}`;
      if (d.explained !== "explained") row.classList.add("none");
      row.addEventListener("click", () => selectDecision(ti, i, 0, true));
      box.append(row);
    }
    if (!rows.length) box.append(el("div", { class: "none", text: "no decision in this trial" }));
  }

  function selectDecision(ti, d, summary, move, agent) {
    S.selected = { trial: ti, decision: d, summary: summary || 0, agent };
    document.querySelectorAll("#decision-list div.selected").forEach((n) => n.classList.remove("selected"));
    const row = $(`decision-${ti}-${d}`);
    if (row) { row.classList.add("selected"); row.scrollIntoView({ block: "nearest" }); }
    if (move) seek(S.trials[ti].decisions[d].tick);
    renderDecision();
    S.dirty = true;
  }

  function agentTable(rows, trueEnergy) {
    const head = ["id", "x", "y", "HP", "energy", "attack cost"];
    if (trueEnergy) head.push("energy (truth)");
    const table = el("table", { class: "agents" });
    table.append(el("tr", {}, ...head.map((h) => el("th", { text: h }))));
    for (const a of rows) {
      const tr = el("tr", {});
      for (const key of ["id", "x", "y", "hp", "energy", "attack_cost"]) tr.append(el("td", {}, num(a[key], 5)));
      if (trueEnergy) tr.append(el("td", {}, num(trueEnergy(a.id), 5)));
      table.append(tr);
    }
    return table;
  }

  function matrixTable(step) {
    const table = el("table", { class: "matrix" });
    const corner = el("th", { text: "explorers \\ aliens" });
    table.append(el("tr", {}, corner, ...step.col_labels.map((l) => el("th", { text: l }))));
    step.payoff.forEach((row, g) => {
      const tr = el("tr", {}, el("th", { text: step.row_labels[g] }));
      row.forEach((v, k) => {
        const td = el("td", {}, num(v, 5));
        if (g === step.row && k === step.col) td.classList.add("chosen");
        td.dataset.row = g;
        td.dataset.col = k;
        tr.append(td);
      });
      table.append(tr);
    });
    return table;
  }

  function vector(values) {
    const s = el("span", { class: "vector", text: "(" });
    values.forEach((v, i) => { if (i) s.append(", "); s.append(num(v, 4)); });
    s.append(")");
    return s;
  }

  const blobs = []; // the object URLs of the links shown (revoked when replaced)

  function download(id, name, text, label) {
    const url = URL.createObjectURL(new Blob([text], { type: "application/json" }));
    blobs.push(url);
    return el("a", { id, download: name, text: label, href: url });
  }

  const INFO_TEXT = {
    complete: "complete: the aliens' energy and attack cost are the truth",
    linear: "linear: the aliens' energy and attack cost are the paper's linear regression on HP_uc and HP_asc",
    poly: "poly: the paper's polynomial regression on HP_uc and HP_asc",
    learned: "learned: a predictor fitted on the trial's own hits",
  };

  function renderDecision() {
    const box = $("decision-detail");
    box.textContent = "";
    while (blobs.length) URL.revokeObjectURL(blobs.pop());
    if (!S.selected) return;
    const { trial: ti, decision: d } = S.selected;
    const t = S.trials[ti], ev = t.decisions[d];
    const who = S.trials.length > 1 ? `${t.label}: ` : "";
    box.append(el("h3", { id: "decision-title", text: `${who}decision #${d + 1} at tick ${ev.tick}` }));
    box.append(el("p", { text: `orders: ${ev.orders}` }));
    const doc = t.docs[d];
    const ex = t.h.explainer;
    if (!doc) {
      const why = !ex ? "this policy decides on no knowledge summary (no GUT): nothing to explain"
        : ev.explained === "left out" ? "left out of this page (its size budget for explanations: docs/render.md)"
          : ex.rule === "sample" ? "the sample rule's draws are not recorded"
            : "nobody decided on a knowledge summary (no alien known: Patrol)";
      box.append(el("p", { id: "decision-none", text: why }));
      return;
    }
    const j = Math.min(S.selected.summary, doc.summaries.length - 1);
    const summary = doc.summaries[j], dec = doc.decide.decisions[j];
    box.append(el("p", {
      text: `policy ${t.h.facts.policy || "?"}; decision model ${ex.decision_model}; rule ${ex.rule}; ` +
        `${doc.summaries.length} decider(s) decided on their own knowledge summaries`,
    }));
    if (doc.summaries.length > 1) {
      const sel = el("select", { id: "decider" });
      doc.summaries.forEach((s, i) => {
        const own = s.self_id === undefined ? "a team" : `explorer ${s.self_id}`;
        const o = el("option", { value: String(i), text: `${i + 1}: ${own} (n = ${s.explorers.length}, m = ${s.aliens.length})` });
        if (i === j) o.selected = true;
        sel.append(o);
      });
      sel.addEventListener("change", () => { S.selected.summary = Number(sel.value); renderDecision(); });
      box.append(el("label", {}, "decider ", sel));
    }
    const knew = el("div", { id: "knew" });
    knew.append(el("h3", { text: "What it knew" }));
    const line = el("p", {});
    line.append("n = ", num(summary.explorers.length), " explorers, m = ", num(summary.aliens.length),
      ` aliens; information model ${INFO_TEXT[ex.info] || ex.info}` +
      (summary.self_id === undefined ? "" : `; the deciding explorer: ${summary.self_id}`));
    knew.append(line);
    const k = t.frameAt(ev.tick);
    const truth = (id) => t.energy[k * t.n + t.ne + id] * t.kEnergy;
    knew.append(el("div", { text: "perceived aliens (energy and attack cost as estimated):" }));
    knew.append(agentTable(summary.aliens, truth));
    const det = el("details", {}, el("summary", { text: `explorers known (${summary.explorers.length})` }));
    det.append(agentTable(summary.explorers, null));
    knew.append(det);
    box.append(knew);
    if (!dec.tree) {
      box.append(el("p", { text: "no alien known: Patrol, one group, no game played" }));
    } else {
      dec.tree.steps.forEach((step, i) => {
        const lv = el("div", { class: "level", id: `level-${i}` });
        lv.append(el("h3", { text: `Level ${i + 1}: ${step.level} (unit ${step.unit})` }));
        lv.append(matrixTable(step));
        const eq = el("p", {});
        eq.append("equilibrium: x = ", vector(step.row_strategy), ", y = ", vector(step.col_strategy),
          "; value v = ", num(step.value, 5), step.is_pure ? " (pure)" : " (mixed)");
        lv.append(eq);
        const ch = el("p", {});
        ch.append(`chosen: ${step.row_labels[step.row]} / ${step.col_labels[step.col]}, probability `,
          num(step.situation_probs[step.row][step.col], 4));
        lv.append(ch);
        box.append(lv);
      });
      const jp = el("p", { id: "joint" });
      jp.append("joint probability ", num(dec.tree.joint_probability, 6));
      if (dec.tree.map_probability !== null) jp.append("; MAP probability ", num(dec.tree.map_probability, 6));
      box.append(jp);
      const path = dec.tree.steps.map((s) => `${s.row_labels[s.row]} / ${s.col_labels[s.col]}`).join(" \u2192 ");
      box.append(el("p", { class: "path", id: "map-path", text: `${dec.tree.rule.toUpperCase()} path: ${path}` }));
    }
    const choice = dec.formation === "patrol" ? "patrol, 1 group (no alien known)"
      : `${dec.formation}, target ${dec.target_rule}, ${dec.groups} group(s), targets ${JSON.stringify(dec.target_ids)}; ` +
        `aliens predicted: ${dec.alien_formation}, ${dec.alien_target_rule}, ${dec.alien_coordination}`;
    box.append(el("p", { id: "choice", text: `decision: ${choice}` }));
    const gated = dec.member_ids.map((id, i) => [id, dec.member_needs[i], dec.member_formations[i]])
      .filter((g) => g[1] !== "met").map((g) => `explorer ${g[0]}: ${g[1]} -> ${g[2]}`);
    if (gated.length) box.append(el("p", { text: `needs gating: ${gated.join("; ")}` }));
    const dl = el("p", { class: "downloads" });
    const stem = `${t.label}-decision-${d + 1}`;
    const payload = doc.summaries.length === 1 ? doc.summaries[0] : doc.summaries;
    dl.append(download("download-summary", `${stem}-summary.json`, JSON.stringify(payload, null, 2) + "\n", "knowledge summary (JSON)"));
    dl.append(download("download-decide", `${stem}-decide.json`, JSON.stringify(doc.decide, null, 2) + "\n", "gutree decide --json"));
    if (!ex.needs_default) dl.append(download("download-needs", `${stem}-needs.json`, JSON.stringify(ex.needs, null, 2) + "\n", "needs config (--config)"));
    box.append(dl);
    const cmd = `gutree decide ${stem}-summary.json --json` + (ex.needs_default ? "" : ` --config ${stem}-needs.json`);
    box.append(el("p", { class: "hint", text: `The same numbers: ${cmd}` + (ex.decision_model === "paper" ? "" : " (gutree decide decides with the paper's model)") }));
  }

  // ------------------------------------------------------------------ controls
  function seek(tick) {
    S.tick = Math.max(0, Math.min(S.lastTick, tick));
    S.dirty = true;
    writeHash(true);
  }

  function play(on) {
    S.playing = on === undefined ? !S.playing : on;
    if (S.playing && S.tick >= S.lastTick) S.tick = 0;
    $("btn-play").textContent = S.playing ? "\u275A\u275A pause" : "\u25B6 play";
    S.last = undefined;
    if (!S.playing) writeHash(true);
  }

  function setSpeed(v) {
    S.speed = v;
    $("speed").value = String(v);
  }

  function decisionTicks() {
    const all = new Set();
    for (const t of S.trials) for (const d of t.decisions) all.add(d.tick);
    return [...all].sort((a, b) => a - b);
  }

  function stepDecision(dir) {
    const ticks = decisionTicks(), now = Math.floor(S.tick);
    const next = dir > 0 ? ticks.find((x) => x > now) : [...ticks].reverse().find((x) => x < now);
    if (next === undefined) return;
    play(false);
    for (const t of S.trials) {
      const i = t.decisions.findIndex((d) => d.tick === next);
      if (i >= 0) { selectDecision(t.index, i, 0, true); return; }
    }
  }

  // Layers on or off, e.g. {sensing: true} (the benchmark draws them all).
  function setLayers(layers) {
    for (const [name, on] of Object.entries(layers)) {
      if (!(name in S.show)) throw new Error(`unknown layer ${name}`);
      S.show[name] = !!on;
      $(`show-${name}`).checked = S.show[name];
    }
    S.dirty = true;
  }

  function toggle(name) {
    S.show[name] = !S.show[name];
    $(`show-${name}`).checked = S.show[name];
    S.dirty = true;
  }

  function writeHash(now) {
    const stamp = performance.now();
    if (!now && stamp - S.hashTime < 500) return;
    S.hashTime = stamp;
    const h = `#tick=${Math.floor(S.tick)}`;
    if (location.hash !== h) history.replaceState(null, "", h);
  }

  function readHash() {
    const m = /tick=(\d+)/.exec(location.hash);
    if (m) { S.tick = Math.min(S.lastTick, Number(m[1])); S.dirty = true; }
    const b = /bench=(\d+(?:\.\d+)?)/.exec(location.hash);
    return b ? Number(b[1]) : 0;
  }

  function bindControls() {
    $("btn-play").addEventListener("click", () => play());
    $("btn-tick-back").addEventListener("click", () => { play(false); seek(Math.floor(S.tick) - 1); });
    $("btn-tick-fwd").addEventListener("click", () => { play(false); seek(Math.floor(S.tick) + 1); });
    $("btn-dec-back").addEventListener("click", () => stepDecision(-1));
    $("btn-dec-fwd").addEventListener("click", () => stepDecision(1));
    $("speed").addEventListener("change", (e) => setSpeed(Number(e.target.value)));
    const scrub = $("scrub");
    scrub.max = String(S.lastTick);
    scrub.addEventListener("input", () => { play(false); seek(Number(scrub.value)); });
    for (const name of Object.keys(S.show)) {
      const box = $(`show-${name}`);
      box.checked = S.show[name];
      box.addEventListener("change", () => { S.show[name] = box.checked; S.dirty = true; });
    }
    $("btn-zoom-reset").addEventListener("click", resetView);
    window.addEventListener("hashchange", () => readHash());
    document.addEventListener("keydown", (e) => {
      if (e.target.tagName === "SELECT" || e.target.tagName === "INPUT" && e.target.type !== "checkbox" && e.target.type !== "range") return;
      const big = e.shiftKey ? 100 : 1;
      const keys = {
        " ": () => play(),
        ArrowLeft: () => { play(false); seek(Math.floor(S.tick) - big); },
        ArrowRight: () => { play(false); seek(Math.floor(S.tick) + big); },
        "[": () => stepDecision(-1),
        "]": () => stepDecision(1),
        "-": () => setSpeed(SPEEDS[Math.max(0, SPEEDS.indexOf(S.speed) - 1)]),
        "+": () => setSpeed(SPEEDS[Math.min(SPEEDS.length - 1, SPEEDS.indexOf(S.speed) + 1)]),
        "=": () => setSpeed(SPEEDS[Math.min(SPEEDS.length - 1, SPEEDS.indexOf(S.speed) + 1)]),
        Home: () => { play(false); seek(0); },
        End: () => { play(false); seek(S.lastTick); },
        u: () => toggle("units"), t: () => toggle("targets"), h: () => toggle("hits"),
        b: () => toggle("bars"), s: () => toggle("sensing"), c: () => toggle("comm"),
        g: () => toggle("graph"), 0: resetView,
      };
      const fn = keys[e.key];
      if (fn) { e.preventDefault(); fn(); }
    });
  }

  function resetView() {
    const m = S.trials[0].scene.map;
    S.zoom = 1;
    S.cx = m[0] / 2;
    S.cy = m[1] / 2;
    for (const s of S.scenes) s.drawStatic();
    S.dirty = true;
  }

  function bindScene(scene) {
    const cv = scene.canvas;
    let drag = null;
    cv.addEventListener("wheel", (e) => {
      e.preventDefault();
      const r = cv.getBoundingClientRect(), mx = e.clientX - r.left, my = e.clientY - r.top;
      const wx = scene.wx(mx), wy = scene.wy(my);
      S.zoom = Math.max(0.5, Math.min(200, S.zoom * Math.exp(-e.deltaY * 0.0015)));
      scene.transform();
      S.cx += wx - scene.wx(mx);
      S.cy += wy - scene.wy(my);
      for (const s of S.scenes) s.drawStatic();
      S.dirty = true;
    }, { passive: false });
    cv.addEventListener("pointerdown", (e) => {
      drag = { x: e.clientX, y: e.clientY, cx: S.cx, cy: S.cy, moved: false };
      cv.setPointerCapture(e.pointerId);
    });
    cv.addEventListener("pointermove", (e) => {
      if (!drag) return;
      const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
      if (Math.abs(dx) + Math.abs(dy) > 3) drag.moved = true;
      if (!drag.moved) return;
      S.cx = drag.cx - dx / scene.k;
      S.cy = drag.cy + dy / scene.k;
      for (const s of S.scenes) s.drawStatic();
      S.dirty = true;
    });
    cv.addEventListener("pointerup", (e) => {
      const was = drag;
      drag = null;
      if (!was || was.moved) return;
      const r = cv.getBoundingClientRect();
      const i = scene.pick(e.clientX - r.left, e.clientY - r.top);
      if (i >= 0) selectExplorer(scene.trial, i);
    });
  }

  // An explorer clicked: the decision in force for it and the summary it was part of.
  function selectExplorer(t, i) {
    let d = t.decisionAt(S.tick);
    while (d >= 0 && !t.docs[d]) d -= 1;
    if (d < 0) { S.selected = { trial: t.index, decision: Math.max(0, t.decisionAt(S.tick)), summary: 0, agent: i }; renderDecision(); S.dirty = true; return; }
    const doc = t.docs[d];
    let j = doc.summaries.findIndex((s) => s.self_id === i);
    if (j < 0) j = doc.summaries.findIndex((s) => s.explorers.some((a) => a.id === i));
    selectDecision(t.index, d, Math.max(0, j), false, i);
  }

  // ------------------------------------------------------------------ the legend
  function buildLegend() {
    const box = $("legend");
    box.append(el("h2", { text: "How to read the map" }));
    const items = [
      ["disc", COLOURS.groups[0], "explorer advancing (Patrol towards the treasure, or to its target); colour: its group (blue, cyan, violet)"],
      ["triangle", COLOURS.groups[0], "explorer in Attack formation"],
      ["diamond", COLOURS.groups[0], "explorer in Defend formation"],
      ["ring", COLOURS.groups[0], "explorer retreating (safety need unmet)"],
      ["square", COLOURS.groups[0], "explorer holding (energy spent)"],
      ["disc", COLOURS.alien, "alien with a target (an attacker)"],
      ["disc", COLOURS.alienIdle, "alien without a target"],
      ["cross", COLOURS.grey, "dead, where it fell"],
      ["line", COLOURS.hitExplorer, "an explorer's hit since the last frame (thick); thin lines: targets"],
      ["line", COLOURS.hitAlien, "an alien's hit since the last frame"],
      ["dash", COLOURS.unit, "a formation unit (explorers moving as one formation)"],
      ["bars", COLOURS.hpGood, "HP (green) and energy (blue) over each agent, when zoomed in enough"],
      ["ring", COLOURS.gold, "the treasure and its circling radius (an explorer inside wins)"],
      ["zone", COLOURS.zoneEdge, "the alien zone (where the aliens start); grey square: the explorers' start; brown: mountains"],
    ];
    for (const [shape, colour, text] of items) {
      const cv = el("canvas", { width: "22", height: "16" });
      const c = cv.getContext("2d");
      c.fillStyle = colour;
      c.strokeStyle = colour;
      c.lineWidth = 2;
      c.beginPath();
      if (shape === "disc") { c.arc(11, 8, 5, 0, 7); c.fill(); }
      if (shape === "ring") { c.arc(11, 8, 5, 0, 7); c.stroke(); }
      if (shape === "triangle") { c.moveTo(11, 2); c.lineTo(5, 13); c.lineTo(17, 13); c.fill(); }
      if (shape === "diamond") { c.moveTo(11, 2); c.lineTo(17, 8); c.lineTo(11, 14); c.lineTo(5, 8); c.fill(); }
      if (shape === "square") { c.rect(6, 3, 10, 10); c.fill(); }
      if (shape === "cross") { c.moveTo(6, 3); c.lineTo(16, 13); c.moveTo(6, 13); c.lineTo(16, 3); c.stroke(); }
      if (shape === "line") { c.moveTo(2, 8); c.lineTo(20, 8); c.stroke(); }
      if (shape === "dash") { c.setLineDash([3, 3]); c.lineWidth = 1; c.arc(11, 8, 6, 0, 7); c.stroke(); }
      if (shape === "bars") { c.fillRect(2, 4, 12, 3); c.fillStyle = COLOURS.energy; c.fillRect(2, 8, 16, 3); }
      if (shape === "zone") { c.setLineDash([4, 3]); c.lineWidth = 1; c.strokeRect(2, 2, 18, 12); }
      box.append(el("div", {}, cv, " " + text));
    }
  }

  // ------------------------------------------------------------------ the frame loop
  function drawAll() {
    for (const s of S.scenes) s.draw(S.tick);
    for (const tl of S.timelines) tl.moveCursor(S.tick);
    const shown = Math.floor(S.tick);
    set($("clock"), `tick ${shown} / ${S.lastTick}   (${S.speed}x)`);
    const scrub = $("scrub");
    if (Number(scrub.value) !== shown) scrub.value = String(shown);
  }

  function loop(now) {
    if (S.playing) {
      if (S.last !== undefined) {
        const step = ((now - S.last) / 1000) * TICKS_PER_SECOND * S.speed;
        S.tick += step;
        if (S.bench) S.bench.ticks += step;
        if (S.tick >= S.lastTick) {
          if (S.bench) S.tick = S.bench.start; // the benchmark plays on: from its start again
          else { S.tick = S.lastTick; play(false); }
        }
      }
      S.last = now;
      S.dirty = true;
      writeHash(false);
    }
    if (S.bench) S.bench.frame(now);
    if (S.dirty) { drawAll(); S.dirty = false; }
    requestAnimationFrame(loop);
  }

  // ------------------------------------------------------------------ the benchmark
  // Plays from tick `start` at `speed` for `seconds` and reports the frame times
  // measured from requestAnimationFrame (benchmarks/bench_render.py reads the result).
  function bench(seconds = 5, speed = 8, start = 0) {
    return new Promise((resolve) => {
      const times = [];
      play(false);
      seek(start);
      setSpeed(speed);
      play(true);
      const began = performance.now();
      const run = { start, ticks: 0 };
      run.frame = (now) => {
        times.push(now);
        S.dirty = true; // every frame is drawn
        if (now - began < seconds * 1000) return;
        S.bench = null;
        play(false);
        const gaps = times.slice(1).map((t, i) => t - times[i]).sort((x, y) => x - y);
        const pct = (q) => gaps[Math.min(gaps.length - 1, Math.floor(q * gaps.length))];
        const elapsed = (times[times.length - 1] - times[0]) / 1000;
        const result = {
          frames: gaps.length, seconds: elapsed, fps: gaps.length / elapsed,
          median_ms: pct(0.5), p95_ms: pct(0.95), max_ms: gaps[gaps.length - 1],
          start, ticks_played: Math.floor(run.ticks), speed,
          agents: S.trials.map((t) => t.n), layers: { ...S.show },
        };
        $("bench-result").textContent = JSON.stringify(result);
        resolve(result);
      };
      S.bench = run;
      S.dirty = true;
    });
  }

  // What the scene shows of trial `ti` now (for tests): one entry an agent.
  function agentsAt(ti) {
    const t = S.trials[ti], k = t.positionsAt(S.tick), scene = S.scenes[ti];
    scene.transform();
    const out = [];
    for (let i = 0; i < t.n; i++) {
      const j = k * t.n + i;
      out.push({
        side: i < t.ne ? "explorer" : "alien", index: i < t.ne ? i : i - t.ne,
        x: t.xs[i], y: t.ys[i], sx: scene.sx(t.xs[i]), sy: scene.sy(t.ys[i]),
        hp: t.hp[j] * t.kHp, energy: t.energy[j] * t.kEnergy,
        alive: !!t.alive[j], state: STATES[t.state(k, i)], group: t.group[j],
        unit: i < t.ne ? t.unit[k * t.ne + i] : -1, target: t.target[j],
      });
    }
    return { tick: t.ticks[k], frame: k, agents: out };
  }

  // ------------------------------------------------------------------ start
  async function start() {
    const { header, arrays } = unpack(await gunzip(base64Bytes($("gutree-data").textContent.trim())));
    if (header.format !== "gutree-replay/1") throw new Error(`unknown data format ${header.format}`);
    S.trials = header.trials.map((h, i) => new Trial(h, arrays, i));
    S.lastTick = Math.max(...S.trials.map((t) => t.lastTick));
    $("title").textContent = S.trials.length > 1 ? "gutree replay: two trials on one clock" : `gutree replay: ${S.trials[0].h.title}`;
    const subs = $("subtitles");
    for (const t of S.trials) {
      const f = t.h.facts;
      const bits = Object.entries(f).filter(([k]) => ["won", "steps", "explorers_alive", "aliens_alive",
        "explorers_lost", "aliens_killed", "decisions", "world"].includes(k)).map(([k, v]) => `${k} ${v}`);
      subs.append(el("div", { text: `${S.trials.length > 1 ? t.label + ": " : ""}${t.h.title}` +
        `${bits.length ? " — " + bits.join(", ") : ""}; ${t.n} agents, a frame every ${t.h.every} tick(s)` }));
    }
    S.scenes = S.trials.map((t) => new Scene(t));
    S.timelines = S.trials.map((t) => new Timeline(t));
    for (const s of S.scenes) { $("scenes").append(s.root); bindScene(s); }
    for (const tl of S.timelines) $("timelines").append(tl.root);
    const m = S.trials[0].scene.map;
    S.cx = m[0] / 2;
    S.cy = m[1] / 2;
    buildLegend();
    buildDecisionList();
    bindControls();
    setSpeed(S.speed);
    const resize = () => {
      for (const s of S.scenes) s.resize();
      for (const tl of S.timelines) tl.resize();
      S.dirty = true;
    };
    new ResizeObserver(resize).observe($("scenes"));
    resize();
    const benchSeconds = readHash();
    window.gutree = {
      ready: true, bench, seek, play, agentsAt, selectDecision, setLayers, selectExplorer: (ti, i) => selectExplorer(S.trials[ti], i),
      get tick() { return S.tick; }, get lastTick() { return S.lastTick; },
      get playing() { return S.playing; }, get speed() { return S.speed; },
      trials: S.trials.map((t) => ({ title: t.h.title, decisions: t.decisions.length, frames: t.F, lastTick: t.lastTick })),
    };
    drawAll();
    requestAnimationFrame(loop);
    if (benchSeconds > 0) bench(benchSeconds);
  }

  start().catch((err) => {
    document.body.prepend(el("p", { class: "error", text: `the replay could not start: ${err.message}` }));
    throw err;
  });
})();

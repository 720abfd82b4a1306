/*
 * hdcad report viewer (classic script, embedded in report.html by hdcad.report.html).
 *
 * Decodes the embedded three.js (gzip + base64) into blob: modules, the geometry buffer and the
 * manifest, builds the scene (one group per moving set: flexspline, circular_spline,
 * wave_generator), and wires the controls: part toggles, views, exploded view, an axial section
 * through the WG major axis and a transverse one (clipping planes; cut faces are the parts' back
 * faces, drawn hatched), the WG angle slider and the play button (FS frames interpolated
 * linearly, the WG group turned by -phi about Z), and the SVG charts with a cursor at phi.
 *
 * window.hdcadViewer exposes the state for tests and scripts (ready, setAngle, positions, ...).
 * Units: mm, degrees at the controls.
 */
(function () {
  'use strict';

  const $ = (id) => document.getElementById(id);
  const DEG = Math.PI / 180;
  const api = {};
  let resolveReady, rejectReady;
  api.ready = new Promise((res, rej) => { resolveReady = res; rejectReady = rej; });
  api.ready.catch(() => {});
  window.hdcadViewer = api;

  // ---------- decoding ----------

  function base64Bytes(text) {
    const bin = atob(text.trim());
    const out = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out;
  }

  async function gunzip(bytes) {
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('gzip'));
    return new Response(stream).arrayBuffer();
  }

  async function blockBytes(id) {
    const el = $(id);
    if (!el) throw new Error(`report.html is missing the block #${id}`);
    return gunzip(base64Bytes(el.textContent));
  }

  async function blockText(id) {
    return new TextDecoder().decode(await blockBytes(id));
  }

  function moduleURL(text) {
    return URL.createObjectURL(new Blob([text], { type: 'text/javascript' }));
  }

  function rewire(text, specifier, url, file) {
    const quoted = specifier.replace(/[.*+?^${}()|[\]\\/]/g, '\\$&');
    const pattern = new RegExp(`from\\s*(['"])${quoted}\\1`, 'g');
    let n = 0;
    const out = text.replace(pattern, () => { n += 1; return `from ${JSON.stringify(url)}`; });
    if (n === 0) throw new Error(`${file}: found no import of '${specifier}'`);
    return out;
  }

  async function loadThree() {
    const [core, mod, orbit] = await Promise.all(
      [blockText('three-core'), blockText('three-module'), blockText('three-orbit')]);
    const coreURL = moduleURL(core);
    const modURL = moduleURL(rewire(mod, './three.core.js', coreURL, 'three.module.js'));
    const orbitURL = moduleURL(rewire(orbit, 'three', modURL, 'OrbitControls.js'));
    const THREE = await import(modURL);
    const { OrbitControls } = await import(orbitURL);
    return { THREE, OrbitControls };
  }

  // An array of the geometry buffer: its bytes are stored as planes (all first bytes, then all
  // second bytes, ...; little-endian); frames are differences from the frame before (delta_of =
  // values per frame), summed up again here in the array's own (wrapping) integer type.
  function decodeArray(buffer, desc) {
    const T = { f32: Float32Array, u16: Uint16Array, u32: Uint32Array, i16: Int16Array }[desc.type];
    const size = T.BYTES_PER_ELEMENT, n = desc.length;
    let out;
    if (desc.planes) {
      const src = new Uint8Array(buffer, desc.offset, n * size);
      const bytes = new Uint8Array(n * size);
      for (let b = 0; b < size; b++) {
        const base = b * n;
        for (let i = 0; i < n; i++) bytes[i * size + b] = src[base + i];
      }
      out = new T(bytes.buffer);
    } else {
      out = new T(buffer.slice(desc.offset, desc.offset + n * size));
    }
    if (desc.delta_of) {
      const m = desc.delta_of;
      for (let j = m; j < n; j++) out[j] += out[j - m];
    }
    return out;
  }

  // ---------- number formatting ----------

  function fmt(v, digits = 4) {
    if (v === null || v === undefined || !Number.isFinite(v)) return '—';
    if (v === 0) return '0';
    const a = Math.abs(v);
    if (a >= 1e5 || a < 1e-3) return v.toExponential(digits - 1).replace('e+', 'e');
    return String(Number(v.toPrecision(digits)));
  }

  function niceTicks(lo, hi, count) {
    if (!(hi > lo)) { const d = Math.abs(lo) > 0 ? Math.abs(lo) * 0.1 : 1; lo -= d; hi += d; }
    const raw = (hi - lo) / Math.max(count, 1);
    const mag = Math.pow(10, Math.floor(Math.log10(raw)));
    const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((s) => s >= raw) || 10 * mag;
    const start = Math.floor(lo / step) * step;
    const end = Math.ceil(hi / step) * step;
    const ticks = [];
    for (let t = start; t <= end + step * 1e-9; t += step) ticks.push(Math.abs(t) < step * 1e-9 ? 0 : t);
    return { ticks, lo: start, hi: end };
  }

  // ---------- charts (SVG) ----------

  const SVGNS = 'http://www.w3.org/2000/svg';
  const PALETTE = ['#1f5fa8', '#d0641e', '#2a9d55', '#b8324b', '#7b52ab', '#8c6d1f', '#2b8a99'];

  function svgEl(name, attrs, parent) {
    const el = document.createElementNS(SVGNS, name);
    for (const [k, v] of Object.entries(attrs || {})) el.setAttribute(k, v);
    if (parent) parent.appendChild(el);
    return el;
  }

  function drawChart(card, chart, state) {
    const host = card.querySelector('.plot');
    host.textContent = '';
    const W = Math.max(host.clientWidth, 280);
    const H = 230;
    const m = { l: 64, r: 14, t: 10, b: 44 };
    const xs = [], ys = [];
    for (const s of chart.series) {
      s.x.forEach((x, i) => { if (x !== null && s.y[i] !== null) { xs.push(x); ys.push(s.y[i]); } });
    }
    const svg = svgEl('svg', { width: W, height: H, viewBox: `0 0 ${W} ${H}`, class: 'chart-svg', role: 'img',
      'aria-label': chart.title }, host);
    if (!xs.length) {
      svgEl('text', { x: W / 2, y: H / 2, 'text-anchor': 'middle', class: 'empty' }, svg).textContent = 'no data';
      return null;
    }
    const gx = niceTicks(Math.min(...xs), Math.max(...xs), 6);
    const gy = niceTicks(Math.min(...ys), Math.max(...ys), 5);
    const yMax = Math.max(Math.abs(gy.lo), Math.abs(gy.hi));
    const yExp = yMax > 0 && (yMax < 1e-2 || yMax >= 1e5) ? Math.floor(Math.log10(yMax)) : 0;
    const yScale = Math.pow(10, -yExp);
    const X = (x) => m.l + (x - gx.lo) / (gx.hi - gx.lo) * (W - m.l - m.r);
    const Y = (y) => H - m.b - (y - gy.lo) / (gy.hi - gy.lo) * (H - m.t - m.b);
    const grid = svgEl('g', { class: 'grid' }, svg);
    for (const t of gx.ticks) {
      svgEl('line', { x1: X(t), x2: X(t), y1: m.t, y2: H - m.b }, grid);
      svgEl('text', { x: X(t), y: H - m.b + 15, 'text-anchor': 'middle', class: 'tick' }, svg).textContent = fmt(t);
    }
    for (const t of gy.ticks) {
      svgEl('line', { x1: m.l, x2: W - m.r, y1: Y(t), y2: Y(t) }, grid);
      svgEl('text', { x: m.l - 6, y: Y(t) + 4, 'text-anchor': 'end', class: 'tick' }, svg).textContent =
        fmt(yExp ? Number((t * yScale).toPrecision(6)) : t);
    }
    svgEl('rect', { x: m.l, y: m.t, width: W - m.l - m.r, height: H - m.t - m.b, class: 'frame' }, svg);
    svgEl('text', { x: (m.l + W - m.r) / 2, y: H - 8, 'text-anchor': 'middle', class: 'axis-label' }, svg)
      .textContent = chart.x_label;
    svgEl('text', { x: 14, y: (m.t + H - m.b) / 2, 'text-anchor': 'middle', class: 'axis-label',
      transform: `rotate(-90 14 ${(m.t + H - m.b) / 2})` }, svg).textContent =
      yExp ? `${chart.y_label} × 1e${yExp}` : chart.y_label;
    chart.series.forEach((s, j) => {
      const colour = PALETTE[j % PALETTE.length];
      let d = '';
      let pen = false;
      s.x.forEach((x, i) => {
        const y = s.y[i];
        if (x === null || y === null) { pen = false; return; }
        d += `${pen ? 'L' : 'M'}${X(x).toFixed(1)},${Y(y).toFixed(1)}`;
        pen = true;
      });
      svgEl('path', { d, stroke: colour, class: 'series' }, svg);
      if (s.x.length <= 40) {
        s.x.forEach((x, i) => {
          if (x !== null && s.y[i] !== null) svgEl('circle', { cx: X(x), cy: Y(s.y[i]), r: 2.4, fill: colour }, svg);
        });
      }
    });
    const cursor = svgEl('line', { class: 'wg-cursor', y1: m.t, y2: H - m.b, x1: -10, x2: -10 }, svg);
    const hover = svgEl('line', { class: 'hover', y1: m.t, y2: H - m.b, x1: -10, x2: -10 }, svg);
    const tip = card.querySelector('.tip');
    svg.addEventListener('mousemove', (ev) => {
      const box = svg.getBoundingClientRect();
      const px = ev.clientX - box.left;
      const xv = gx.lo + (px - m.l) / (W - m.l - m.r) * (gx.hi - gx.lo);
      const lines = [];
      chart.series.forEach((s) => {
        let best = -1, dist = Infinity;
        s.x.forEach((x, i) => { if (x !== null && Math.abs(x - xv) < dist) { dist = Math.abs(x - xv); best = i; } });
        if (best >= 0) lines.push(`${s.name}: ${fmt(s.y[best], 5)} at ${fmt(s.x[best], 5)}`);
      });
      hover.setAttribute('x1', px); hover.setAttribute('x2', px);
      tip.textContent = lines.join(' · ');
    });
    svg.addEventListener('mouseleave', () => { hover.setAttribute('x1', -10); hover.setAttribute('x2', -10); tip.textContent = ''; });
    const update = (phi) => {
      const x = ((phi % 360) + 360) % 360;
      const inside = x >= gx.lo && x <= gx.hi;
      cursor.setAttribute('x1', inside ? X(x) : -10);
      cursor.setAttribute('x2', inside ? X(x) : -10);
    };
    if (chart.wg_cursor) { update(state.phi); return update; }
    return null;
  }

  function buildCharts(manifest, state) {
    const host = $('charts');
    const cursors = [];
    const cards = manifest.charts.map((chart) => {
      const card = document.createElement('div');
      card.className = 'card chart-card';
      const h = document.createElement('h3');
      h.textContent = chart.title;
      card.appendChild(h);
      const legend = document.createElement('div');
      legend.className = 'legend';
      chart.series.forEach((s, j) => {
        const item = document.createElement('span');
        const sw = document.createElement('i');
        sw.style.background = PALETTE[j % PALETTE.length];
        item.appendChild(sw);
        item.appendChild(document.createTextNode(s.name));
        legend.appendChild(item);
      });
      card.appendChild(legend);
      const plot = document.createElement('div');
      plot.className = 'plot';
      card.appendChild(plot);
      const tip = document.createElement('div');
      tip.className = 'tip';
      card.appendChild(tip);
      host.appendChild(card);
      return card;
    });
    const visible = new Set();
    const drawAll = () => {
      cursors.length = 0;
      cards.forEach((card, i) => {
        const u = drawChart(card, manifest.charts[i], state);
        if (u) cursors.push([card, u]);
      });
    };
    if ('IntersectionObserver' in window) {
      const seen = new IntersectionObserver((entries) => {
        for (const e of entries) {
          if (e.isIntersecting) {
            visible.add(e.target);
            const c = cursors.find(([card]) => card === e.target);
            if (c) c[1](state.phi);
          } else visible.delete(e.target);
        }
      });
      cards.forEach((card) => seen.observe(card));
    } else cards.forEach((card) => visible.add(card));
    drawAll();
    let timer = null;
    window.addEventListener('resize', () => { clearTimeout(timer); timer = setTimeout(drawAll, 150); });
    return (phi, all = false) => cursors.forEach(([card, u]) => { if (all || visible.has(card)) u(phi); });
  }

  // ---------- the 3D scene ----------

  function featureEdges(index, pos, angleDeg) {
    const n = pos.length / 3;
    const cosMax = Math.cos(angleDeg * DEG);
    const normals = new Float32Array(index.length);
    for (let f = 0; f < index.length; f += 3) {
      const a = index[f] * 3, b = index[f + 1] * 3, c = index[f + 2] * 3;
      const ux = pos[b] - pos[a], uy = pos[b + 1] - pos[a + 1], uz = pos[b + 2] - pos[a + 2];
      const vx = pos[c] - pos[a], vy = pos[c + 1] - pos[a + 1], vz = pos[c + 2] - pos[a + 2];
      let nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
      const l = Math.hypot(nx, ny, nz) || 1;
      normals[f] = nx / l; normals[f + 1] = ny / l; normals[f + 2] = nz / l;
    }
    const seen = new Map();
    const out = [];
    for (let f = 0; f < index.length; f += 3) {
      for (let e = 0; e < 3; e++) {
        const i = index[f + e], j = index[f + (e + 1) % 3];
        const key = i < j ? i * n + j : j * n + i;
        const g = seen.get(key);
        if (g === undefined) { seen.set(key, f); continue; }
        seen.delete(key);
        const dot = normals[f] * normals[g] + normals[f + 1] * normals[g + 1] + normals[f + 2] * normals[g + 2];
        if (dot < cosMax) out.push(i, j);
      }
    }
    for (const key of seen.keys()) out.push(Math.floor(key / n), key % n); // open edges
    return n <= 65536 ? new Uint16Array(out) : new Uint32Array(out);
  }

  async function main() {
    const manifest = JSON.parse($('hdcad-manifest').textContent);
    const report = JSON.parse($('hdcad-report').textContent);
    api.manifest = manifest;
    api.report = report;
    const state = { phi: 0, playing: false, explode: 0, explodeTarget: 0 };
    const updateChartCursors = buildCharts(manifest, state);
    setupRawReport(report);

    const [{ THREE, OrbitControls }, buffer] = await Promise.all([loadThree(), blockBytes('hdcad-geometry')]);
    const viewport = $('viewport');
    let renderer;
    try {
      renderer = new THREE.WebGLRenderer({ antialias: false, alpha: false });
    } catch (err) {
      $('overlay').textContent = 'This browser cannot show WebGL; the charts and tables below are complete.';
      throw err;
    }
    renderer.localClippingEnabled = true;
    renderer.setClearColor(0xf4f6f9, 1);
    viewport.insertBefore(renderer.domElement, viewport.firstChild);
    renderer.domElement.id = 'view3d';

    const scene = new THREE.Scene();
    const camera = new THREE.PerspectiveCamera(35, 1, 0.1, 5000);
    camera.up.set(0, 0, 1);
    scene.add(camera);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x3a4352, 1.6));
    const head = new THREE.DirectionalLight(0xffffff, 1.9);
    head.position.set(0.35, 0.55, 1);
    camera.add(head);
    camera.add(head.target);
    head.target.position.set(0, 0, -1);
    const controls = new OrbitControls(camera, renderer.domElement);
    controls.enableDamping = false;
    controls.zoomToCursor = true;

    const axialPlane = new THREE.Plane(new THREE.Vector3(-1, 0, 0), 0);
    const transversePlane = new THREE.Plane(new THREE.Vector3(0, 0, -1), 0);
    const clipping = [];

    const hatchPitch = { value: 1 }; // cut-face hatching pitch in device pixels per CSS pixel
    const groups = {};
    for (const g of manifest.groups) { groups[g] = new THREE.Group(); groups[g].name = g; scene.add(groups[g]); }
    const parts = {};
    const box = new THREE.Box3();
    let edgeCount = 0;
    for (const p of manifest.parts) {
      const rest = decodeArray(buffer, p.vertices);
      const index = decodeArray(buffer, p.faces);
      const geometry = new THREE.BufferGeometry();
      const position = new THREE.BufferAttribute(new Float32Array(rest), 3);
      geometry.setAttribute('position', position);
      geometry.setIndex(new THREE.BufferAttribute(index, 1));
      geometry.computeBoundingBox();
      geometry.computeBoundingSphere();
      const srgb = new THREE.Color().setRGB(p.colour[0], p.colour[1], p.colour[2], THREE.SRGBColorSpace);
      const material = new THREE.MeshPhongMaterial({ color: srgb, flatShading: true, shininess: 38,
        specular: 0x2a2a2a, clippingPlanes: clipping, side: THREE.FrontSide });
      const cut = new THREE.Vector3(p.colour[0] * 0.62, p.colour[1] * 0.62, p.colour[2] * 0.62);
      material.onBeforeCompile = (shader) => {
        shader.uniforms.cutColour = { value: cut };
        shader.uniforms.hatchPitch = hatchPitch;
        shader.fragmentShader = 'uniform vec3 cutColour;\nuniform float hatchPitch;\n' + shader.fragmentShader.replace(
          '#include <dithering_fragment>',
          '#include <dithering_fragment>\n  if (!gl_FrontFacing) {\n' +
          '    float hatch = mod(gl_FragCoord.x + gl_FragCoord.y, 7.0 * hatchPitch) < 1.6 * hatchPitch ? 0.6 : 1.0;\n' +
          '    gl_FragColor = vec4(cutColour * hatch, 1.0);\n  }');
      };
      const mesh = new THREE.Mesh(geometry, material);
      mesh.name = p.name;
      const edgeIndex = featureEdges(index, rest, 32);
      edgeCount += edgeIndex.length / 2;
      const edgeGeometry = new THREE.BufferGeometry();
      edgeGeometry.setAttribute('position', position);
      edgeGeometry.setIndex(new THREE.BufferAttribute(edgeIndex, 1));
      edgeGeometry.boundingSphere = geometry.boundingSphere;
      const edges = new THREE.LineSegments(edgeGeometry, new THREE.LineBasicMaterial({
        color: new THREE.Color().setRGB(p.colour[0] * 0.35, p.colour[1] * 0.35, p.colour[2] * 0.35, THREE.SRGBColorSpace),
        clippingPlanes: clipping }));
      mesh.add(edges);
      const holder = new THREE.Group();
      holder.add(mesh);
      groups[p.group].add(holder);
      // the coarser mesh drawn while the view moves (the same part, fewer triangles)
      let motion = null;
      if (p.motion) {
        const mRest = decodeArray(buffer, p.motion.vertices);
        const mGeometry = new THREE.BufferGeometry();
        const mPosition = new THREE.BufferAttribute(new Float32Array(mRest), 3);
        mGeometry.setAttribute('position', mPosition);
        mGeometry.setIndex(new THREE.BufferAttribute(decodeArray(buffer, p.motion.faces), 1));
        mGeometry.boundingBox = geometry.boundingBox;
        mGeometry.boundingSphere = geometry.boundingSphere;
        motion = { geometry: mGeometry, position: mPosition, rest: mRest };
      }
      parts[p.name] = { info: p, mesh, edges, holder, position, rest, material, explodeDz: 0, still: geometry, motion };
      box.union(geometry.boundingBox);
    }
    // while the view moves every part is drawn from its motion mesh (software WebGL pays for each
    // triangle); the full mesh and its edges come back with the still frame
    let motionMeshes = false;
    function useMotionMeshes(on) {
      if (on === motionMeshes) return;
      motionMeshes = on;
      for (const p of Object.values(parts)) if (p.motion) p.mesh.geometry = on ? p.motion.geometry : p.still;
    }
    // outer parts first: they hide the inner ones, whose pixels the depth test then skips
    Object.values(parts)
      .map((p) => [p, Math.max(...['x', 'y'].flatMap((k) => [Math.abs(p.mesh.geometry.boundingBox.min[k]),
        Math.abs(p.mesh.geometry.boundingBox.max[k])]))])
      .sort((a, b) => b[1] - a[1])
      .forEach(([p], i) => { p.mesh.renderOrder = i; });
    const size = box.getSize(new THREE.Vector3());
    const radius = 0.5 * size.length();

    // the WG major axis: a dashed line across the open end that turns with the wave generator
    // (shown while a part of the wave generator is)
    let majorAxisLine = null;
    if (groups.wave_generator) {
      const r = 0.5 * Math.max(size.x, size.y) * 1.08, z = box.max.z + 0.004 * size.z;
      const axis = new THREE.Line(new THREE.BufferGeometry().setFromPoints(
        [new THREE.Vector3(0, -r, z), new THREE.Vector3(0, r, z)]),
        new THREE.LineDashedMaterial({ color: 0xc2410c, dashSize: 0.02 * r, gapSize: 0.012 * r }));
      axis.computeLineDistances();
      axis.name = 'major_axis';
      groups.wave_generator.add(axis);
      majorAxisLine = axis;
    }

    // animations: frames of a part's moving vertices, Int16 multiples of step_mm
    const anims = manifest.animations.map((a) => {
      const part = parts[a.part];
      const track = (enc, position, rest) => ({ step_mm: enc.step_mm, components: enc.components,
        moving: decodeArray(buffer, enc.moving), frames: decodeArray(buffer, enc.frames), position, rest });
      const tracks = [track(a, part.position, part.rest)];
      if (a.motion && part.motion) {
        tracks.push(track(a.motion, part.motion.position, part.motion.rest));
        part.motion.position.setUsage(THREE.DynamicDrawUsage);
      }
      part.mesh.frustumCulled = false;
      part.edges.frustumCulled = false;
      part.position.setUsage(THREE.DynamicDrawUsage); // rewritten every frame while playing
      return { ...a, part, tracks };
    });

    function applyTrack(tr, k0, k1, t) {
      const pos = tr.position.array, rest = tr.rest;
      const mv = tr.moving, Q = tr.frames, comps = tr.components, nc = comps.length, nm = mv.length;
      const w0 = (1 - t) * tr.step_mm, w1 = t * tr.step_mm;
      const b0 = k0 * nm * nc, b1 = k1 * nm * nc;
      for (let i = 0; i < nm; i++) {
        const v = mv[i] * 3;
        for (let c = 0; c < nc; c++) {
          const j = i * nc + c;
          const at = v + comps[c];
          pos[at] = rest[at] + w0 * Q[b0 + j] + w1 * Q[b1 + j];
        }
      }
      tr.position.needsUpdate = true;
    }
    function applyAnimation(anim, phi) {
      const A = anim.wg_angle_deg;
      const K = A.length;
      let k0 = 0, k1 = 0, t = 0;
      if (phi >= A[K - 1]) { k0 = k1 = K - 1; } else if (phi > A[0]) {
        let lo = 0, hi = K - 1;
        while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (A[mid] <= phi) lo = mid; else hi = mid; }
        k0 = lo; k1 = hi; t = (phi - A[lo]) / (A[hi] - A[lo]);
      }
      for (const tr of anim.tracks) applyTrack(tr, k0, k1, t);
      return { k0, k1, t };
    }

    // exploded view: every part after the first group is lifted above the one before it
    (function planExplode() {
      const gap = 0.12 * Math.max(size.x, size.y, size.z);
      const first = manifest.groups[0];
      let top = -Infinity;
      for (const p of Object.values(parts)) if (p.info.group === first) top = Math.max(top, p.mesh.geometry.boundingBox.max.z);
      if (!Number.isFinite(top)) top = box.max.z;
      for (const g of manifest.groups.slice(1)) {
        for (const p of Object.values(parts)) {
          if (p.info.group !== g) continue;
          const bb = p.mesh.geometry.boundingBox;
          p.explodeDz = Math.max(0, top + gap - bb.min.z);
          top = bb.max.z + p.explodeDz;
        }
      }
    })();

    function applyExplode() {
      const s = state.explode * state.explode * (3 - 2 * state.explode);
      for (const p of Object.values(parts)) p.holder.position.z = s * p.explodeDz;
    }

    // the WG major axis at WG angle phi: +Y turned by -phi about Z
    const majorAxis = (phi) => new THREE.Vector3(Math.sin(phi * DEG), Math.cos(phi * DEG), 0);

    function updateClipping() {
      clipping.length = 0;
      if ($('cut-axial').checked) {
        const u = majorAxis(state.phi);
        axialPlane.normal.set(-u.y, u.x, 0); // perpendicular to the major axis, in the XY plane
        axialPlane.constant = 0;
        clipping.push(axialPlane);
      }
      if ($('cut-transverse').checked) {
        transversePlane.constant = parseFloat($('cut-z').value);
        clipping.push(transversePlane);
      }
      const side = clipping.length ? THREE.DoubleSide : THREE.FrontSide;
      for (const p of Object.values(parts)) {
        if (p.material.side !== side) { p.material.side = side; p.material.needsUpdate = true; }
      }
      $('cut-z-value').textContent = `${parseFloat($('cut-z').value).toFixed(2)} mm`;
    }

    const fsRadius = (() => {
      let r = 0;
      for (const p of Object.values(parts)) {
        if (p.info.group !== 'flexspline') continue;
        const v = p.rest;
        for (let i = 0; i < v.length; i += 3) r = Math.max(r, Math.hypot(v[i], v[i + 1]));
      }
      return r || 0.5 * Math.max(size.x, size.y);
    })();

    function readout(frame) {
      const bits = [`WG angle φ = ${state.phi.toFixed(1)}°`];
      if (frame && anims.length) {
        const A = anims[0].wg_angle_deg;
        bits.push(frame.t > 0 ? `between frames ${frame.k0 + 1}–${frame.k1 + 1} of ${A.length}` : `frame ${frame.k0 + 1} of ${A.length}`);
      }
      if (quality.current && quality.current < quality.still - 1e-3) {
        bits.push(`moving: ${Math.round(100 * quality.current / dpr)} % resolution` +
          `${motionMeshes ? ', coarser meshes' : ''}${$('edges').checked ? ', no edges' : ''}`);
      }
      $('readout').textContent = bits.join(' · ');
    }

    let lastFrame = null;
    // The page around the view (slider, read-out, chart cursors) follows the angle at most ten times
    // a second while playing: redrawing the page costs as much as the 3D view on software WebGL.
    let lastPanel = -Infinity;
    function updatePanel(all = true) {
      lastPanel = performance.now();
      $('wg-angle').value = state.phi.toFixed(1);
      $('wg-angle-value').textContent = `${state.phi.toFixed(1)}°`;
      updateChartCursors(state.phi, all);
      readout(lastFrame);
    }
    function applyAngle(throttled = false) {
      if (groups.wave_generator) groups.wave_generator.rotation.z = -state.phi * DEG;
      for (const a of anims) lastFrame = applyAnimation(a, state.phi);
      if ($('cut-axial').checked) updateClipping();
      if (!throttled) updatePanel(true);
      else if (performance.now() - lastPanel > 100) updatePanel(false);
    }

    // Rendering on demand. While something moves (play, explode, orbit, a slider) the view is drawn
    // from the motion meshes at a pixel ratio that adapts to keep above 30 frames per second on slow
    // (software) WebGL;
    // 0.2 s after the motion stops it is drawn once more at twice the resolution (supersampled).
    const dpr = window.devicePixelRatio || 1;
    const quality = { still: Math.min(2, 2 * dpr), motionMax: Math.min(1, dpr), motion: Math.min(1, dpr),
      current: 0, ema: null, count: 0, ceiling: Infinity };
    // a moving frame should take well under 33 ms (30 frames per second): above 26 ms (a running
    // mean) the pixel ratio comes down, not below 0.3 of the device's
    const FRAME_BUDGET_MS = 26, MOTION_FLOOR = 0.3 * Math.min(1, dpr);
    let pending = false;
    let frameTimes = null;
    let interacting = false;
    let lastRender = -Infinity;
    let stillTimer = null;
    let wasMoving = false;
    function setRatio(r) {
      if (Math.abs(quality.current - r) < 1e-3) return;
      quality.current = r;
      hatchPitch.value = Math.max(r, 0.5);
      renderer.setPixelRatio(r);
      renderer.setSize(viewport.clientWidth, viewport.clientHeight, false);
    }
    const wgParts = Object.values(parts).filter((p) => p.info.group === 'wave_generator');
    function renderNow() {
      if (majorAxisLine) majorAxisLine.visible = wgParts.some((p) => p.mesh.visible);
      renderer.render(scene, camera);
    }
    // feature edges cost a third of a frame on software WebGL: they are left out while moving
    function showEdges(on) {
      const visible = on && $('edges').checked;
      for (const p of Object.values(parts)) p.edges.visible = visible;
    }
    function renderStill() {
      clearTimeout(stillTimer);
      stillTimer = null;
      wasMoving = false;
      setRatio(quality.still);
      useMotionMeshes(false);
      showEdges(true);
      renderNow();
      readout(lastFrame);
    }
    function requestRender() {
      if (pending) return;
      pending = true;
      requestAnimationFrame(tick);
    }
    let lastT = null;
    function tick(time) {
      pending = false;
      if (frameTimes) frameTimes.push(time);
      const dt = lastT === null ? 0 : Math.min((time - lastT) / 1000, 0.1);
      lastT = time;
      let again = false;
      if (state.playing) {
        let phi = state.phi + parseFloat($('speed').value) * dt;
        phi %= 360;
        state.phi = phi;
        applyAngle(true);
        again = true;
      }
      if (state.explode !== state.explodeTarget) {
        const stepE = dt > 0 ? dt / 0.45 : 0.05;
        state.explode = state.explodeTarget > state.explode ? Math.min(state.explodeTarget, state.explode + stepE)
          : Math.max(state.explodeTarget, state.explode - stepE);
        applyExplode();
        again = true;
        if (state.explode === state.explodeTarget) fit(currentDirection(), false);
      }
      const sinceLast = time - lastRender;
      const moving = again || interacting || sinceLast < 150;
      if (moving) {
        if (wasMoving) {
          quality.ema = quality.ema === null ? sinceLast : 0.8 * quality.ema + 0.2 * Math.min(sinceLast, 1000);
          quality.count += 1;
          if (quality.count >= 4 && quality.ema > FRAME_BUDGET_MS && quality.motion > MOTION_FLOOR) {
            // too slow: the fragment work scales with the pixels; this ratio is remembered as too
            // much, so that the view does not swing back and forth between two ratios
            quality.ceiling = Math.min(quality.ceiling, quality.motion);
            quality.motion = Math.max(MOTION_FLOOR, quality.motion * Math.max(0.5, Math.sqrt(20 / quality.ema)));
            quality.count = 0; quality.ema = null;
          } else if (quality.count >= 24 && quality.ema < 18 && quality.motion < quality.motionMax) {
            const up = Math.min(quality.motionMax, quality.motion * 1.15, 0.97 * quality.ceiling);
            if (up > quality.motion * 1.02) quality.motion = up;
            quality.count = 0; quality.ema = null;
          }
        }
        setRatio(quality.motion);
        useMotionMeshes(true);
        showEdges(false);
        clearTimeout(stillTimer);
        stillTimer = again ? null : setTimeout(renderStill, 200); // after the last frame of a motion
      } else {
        setRatio(quality.still);
        useMotionMeshes(false);
        showEdges(true);
      }
      wasMoving = moving;
      lastRender = time;
      renderNow();
      if (again) requestRender(); else lastT = null;
    }
    controls.addEventListener('start', () => { interacting = true; });
    controls.addEventListener('end', () => { interacting = false; requestRender(); });

    function resize() {
      const w = viewport.clientWidth, h = viewport.clientHeight;
      renderer.setSize(w, h, false);
      camera.aspect = w / Math.max(h, 1);
      camera.updateProjectionMatrix();
      requestRender();
    }
    new ResizeObserver(resize).observe(viewport);

    function visibleBox() {
      const b = new THREE.Box3();
      for (const p of Object.values(parts)) if (p.mesh.visible) b.expandByObject(p.mesh);
      return b.isEmpty() ? box.clone() : b;
    }
    function currentDirection() {
      return camera.position.clone().sub(controls.target).normalize();
    }
    function fit(direction, instant = true) {
      // the camera distance at which every corner of the visible box is inside the frustum
      scene.updateMatrixWorld(true);
      const b = visibleBox();
      const c = b.getCenter(new THREE.Vector3());
      const back = direction.clone().normalize();
      const right = new THREE.Vector3().crossVectors(camera.up, back);
      if (right.lengthSq() < 1e-12) right.set(1, 0, 0);
      right.normalize();
      const up = new THREE.Vector3().crossVectors(back, right).normalize();
      const ty = Math.tan(0.5 * camera.fov * DEG), tx = ty * camera.aspect;
      let dist = 0;
      const q = new THREE.Vector3();
      for (const p of Object.values(parts)) {
        if (!p.mesh.visible) continue;
        const v = p.rest, stride = 3 * Math.max(1, Math.floor(v.length / 3 / 4000));
        for (let i = 0; i < v.length; i += stride) {
          q.set(v[i], v[i + 1], v[i + 2]).applyMatrix4(p.mesh.matrixWorld).sub(c);
          const z = q.dot(back);
          dist = Math.max(dist, z + Math.abs(q.dot(right)) / tx, z + Math.abs(q.dot(up)) / ty);
        }
      }
      dist *= 1.08;
      const r = 0.5 * b.getSize(new THREE.Vector3()).length();
      controls.target.copy(c);
      camera.position.copy(c).addScaledVector(back, dist);
      camera.near = Math.max((dist - r) / 4, dist / 1000, 0.01);
      camera.far = dist + 4 * r;
      camera.updateProjectionMatrix();
      controls.update();
      if (instant) requestRender();
    }
    const VIEWS = {
      iso: () => fit(new THREE.Vector3(1.0, -1.25, 0.95)),
      top: () => fit(new THREE.Vector3(0, -0.0001, 1)),
      // across the axis, perpendicular to the WG major axis: the axial section faces this way
      side: () => { const u = majorAxis(state.phi); fit(new THREE.Vector3(u.y, -u.x, 0.0001)); },
      mesh: () => {
        // the teeth at the WG major axis, seen along -Z at the transverse section (or the open end)
        const u = majorAxis(state.phi);
        const zTop = $('cut-transverse').checked ? parseFloat($('cut-z').value)
          : (groups.circular_spline ? new THREE.Box3().setFromObject(groups.circular_spline).max.z : box.max.z);
        const target = u.clone().multiplyScalar(fsRadius).setZ(zTop);
        const span = Math.max(0.14 * fsRadius, 2);
        controls.target.copy(target);
        camera.position.copy(target).addScaledVector(u, -0.35 * span).add(new THREE.Vector3(0, 0, 2.2 * span));
        camera.near = span / 100;
        camera.far = radius * 20;
        camera.updateProjectionMatrix();
        controls.update();
        requestRender();
      },
    };
    controls.addEventListener('change', requestRender);

    // ---- controls ----
    buildPartToggles(manifest, parts, groups, requestRender);
    $('view-iso').addEventListener('click', VIEWS.iso);
    $('view-top').addEventListener('click', VIEWS.top);
    $('view-side').addEventListener('click', VIEWS.side);
    $('view-mesh').addEventListener('click', VIEWS.mesh);
    $('explode').addEventListener('change', () => { state.explodeTarget = $('explode').checked ? 1 : 0; requestRender(); });
    $('edges').addEventListener('change', () => { showEdges(true); renderStill(); });
    const cutZ = $('cut-z');
    cutZ.min = box.min.z.toFixed(2);
    cutZ.max = box.max.z.toFixed(2);
    const csBox = groups.circular_spline ? new THREE.Box3().setFromObject(groups.circular_spline) : box;
    cutZ.value = (0.5 * (csBox.min.z + csBox.max.z)).toFixed(2);
    for (const id of ['cut-axial', 'cut-transverse']) $(id).addEventListener('change', () => { updateClipping(); requestRender(); });
    cutZ.addEventListener('input', () => {
      if (!$('cut-transverse').checked) $('cut-transverse').checked = true;
      updateClipping(); requestRender();
    });
    $('wg-angle').addEventListener('input', () => { state.phi = parseFloat($('wg-angle').value); applyAngle(); requestRender(); });
    const play = $('play');
    const setPlaying = (on) => {
      if (state.playing && !on) { updatePanel(); setTimeout(renderStill, 0); }
      state.playing = on;
      play.textContent = on ? '❚❚ Pause' : '▶ Play';
      play.setAttribute('aria-pressed', String(on));
      if (on) { lastT = null; requestRender(); }
    };
    play.addEventListener('click', () => setPlaying(!state.playing));
    $('save-png').addEventListener('click', () => {
      renderStill();
      const a = document.createElement('a');
      a.href = renderer.domElement.toDataURL('image/png');
      a.download = `${manifest.title.replace(/[^A-Za-z0-9_.-]+/g, '_')}-view.png`;
      a.click();
    });
    const notes = anims.map((a) => {
      const A = a.wg_angle_deg;
      const pieces = [`${a.part.info.label}: ${A.length} frames over ${fmt(A[0])}–${fmt(A[A.length - 1])}°, stored to ` +
        `${fmt(a.step_mm * 500, 2)} µm; linear between frames` +
        (a.interpolation_error_mm !== null ? ` (within ${fmt(a.interpolation_error_mm * 1000, 2)} µm of the warp)` : '')];
      if (a.note) pieces.push(a.note);
      return pieces.join('; ');
    });
    $('frames-note').textContent = notes.join(' ') || 'No deformation frames in this report: the WG turns, the FS is shown undeformed.';
    $('axes-note').textContent = 'Z: drive axis, open end up · dashed: WG major axis (+Y at φ = 0) · mm';

    updateClipping();
    applyAngle();
    resize();
    VIEWS.iso();
    renderStill();
    $('overlay').remove();
    const triangles = manifest.parts.reduce((s, p) => s + p.triangle_count, 0);
    $('viewport').dataset.triangles = String(triangles);
    $('viewport').dataset.motionTriangles = String(manifest.parts.reduce(
      (s, p) => s + (p.motion ? p.motion.triangle_count : p.triangle_count), 0));

    // ---- API for tests and scripts ----
    Object.assign(api, {
      THREE, scene, camera, renderer, controls, parts, state, quality,
      edgeCount,
      setAngle(deg) { state.phi = ((deg % 360) + 360) % 360; applyAngle(); renderStill(); return state.phi; },
      positions(name) { return Array.from(parts[name].position.array); },
      motionPositions(name) { return parts[name].motion ? Array.from(parts[name].motion.position.array) : null; },
      render() { renderStill(); },
      snapshot() { renderStill(); return renderer.domElement.toDataURL('image/png'); },
      view(name) { VIEWS[name](); renderStill(); },
      setExplode(on) {
        state.explode = state.explodeTarget = on ? 1 : 0; $('explode').checked = !!on;
        applyExplode(); fit(currentDirection(), false); renderStill();
      },
      play(on) { setPlaying(!!on); },
      startFrameLog() { frameTimes = []; },
      stopFrameLog() { const t = frameTimes || []; frameTimes = null; return t; },
      frameLogLength() { return frameTimes ? frameTimes.length : 0; },
      drawingMotionMeshes() { return motionMeshes; },
    });
    document.body.dataset.viewer = 'ready';
    resolveReady(true);
  }

  function buildPartToggles(manifest, parts, groups, requestRender) {
    const host = $('part-toggles');
    const groupLabels = { flexspline: 'Flexspline', circular_spline: 'Circular spline', wave_generator: 'Wave generator' };
    for (const g of manifest.groups) {
      const members = manifest.parts.filter((p) => p.group === g);
      const box = document.createElement('div');
      box.className = 'group';
      const head = document.createElement('label');
      head.className = 'check group-head';
      const gInput = document.createElement('input');
      gInput.type = 'checkbox'; gInput.checked = true; gInput.dataset.group = g;
      head.appendChild(gInput);
      head.appendChild(document.createTextNode(` ${groupLabels[g] || g}`));
      box.appendChild(head);
      const inputs = [];
      if (members.length > 1 || members[0].label !== (groupLabels[g] || g)) {
        for (const p of members) {
          const row = document.createElement('label');
          row.className = 'check part';
          const input = document.createElement('input');
          input.type = 'checkbox'; input.checked = true; input.dataset.part = p.name;
          const sw = document.createElement('i');
          sw.className = 'swatch';
          sw.style.background = `rgb(${p.colour.map((c) => Math.round(255 * c)).join(',')})`;
          row.appendChild(input); row.appendChild(sw);
          row.appendChild(document.createTextNode(p.label));
          const small = document.createElement('small');
          small.textContent = ` ${p.triangle_count.toLocaleString('en')} △`;
          row.appendChild(small);
          box.appendChild(row);
          inputs.push(input);
          input.addEventListener('change', () => {
            parts[p.name].mesh.visible = input.checked;
            gInput.checked = inputs.some((i) => i.checked);
            gInput.indeterminate = gInput.checked && !inputs.every((i) => i.checked);
            requestRender();
          });
        }
      } else {
        const sw = document.createElement('i');
        sw.className = 'swatch';
        sw.style.background = `rgb(${members[0].colour.map((c) => Math.round(255 * c)).join(',')})`;
        head.insertBefore(sw, head.childNodes[1]);
        gInput.dataset.part = members[0].name;
      }
      gInput.addEventListener('change', () => {
        for (const p of members) parts[p.name].mesh.visible = gInput.checked;
        inputs.forEach((i) => { i.checked = gInput.checked; });
        gInput.indeterminate = false;
        requestRender();
      });
      host.appendChild(box);
    }
  }

  function setupRawReport(report) {
    const details = $('raw-report');
    details.addEventListener('toggle', () => {
      const pre = $('raw-report-text');
      if (details.open && !pre.textContent) pre.textContent = JSON.stringify(report, null, 2);
    });
  }

  main().catch((err) => {
    const overlay = $('overlay');
    if (overlay) overlay.textContent = `The 3D view could not start: ${err && err.message ? err.message : err}`;
    document.body.dataset.viewer = 'error';
    console.error(err);
    rejectReady(err);
  });
})();

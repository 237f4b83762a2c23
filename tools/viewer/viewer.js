// The replay viewer (tools/viewer/view.html): draws a replay's bodies with three.js, plays its
// steps, and overlays the plans, the executed path and the feedback events. World z is up.
"use strict";

(function () {
  const replays = window.LWM_REPLAYS.map((r) => {
    const bin = atob(r.data);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
    return Object.assign({ file: r.file }, lwmDecodeReplay(bytes.buffer));
  });
  document.getElementById("title").textContent = window.LWM_TITLE;

  THREE.Object3D.DefaultUp.set(0, 0, 1);
  const host = document.getElementById("canvas");
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  host.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x3c4450);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x404040, 0.75));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(1, -2, 3);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.addEventListener("change", () => draw());

  let current = null;  // { replay, bodies: [THREE.Group], overlays }
  let step = 0;
  let playing = false;
  const scrubber = document.getElementById("scrubber");
  const toggles = ["waypoints", "substates", "executed", "feedback"];

  function shapeMesh(s, rgba) {
    let g;
    const [a, b, c] = s.size;
    if (s.type === "box") g = new THREE.BoxGeometry(2 * a, 2 * b, 2 * c);
    else if (s.type === "sphere") g = new THREE.SphereGeometry(a, 24, 16);
    else if (s.type === "cylinder") g = new THREE.CylinderGeometry(a, a, 2 * b, 28).rotateX(Math.PI / 2);
    else if (s.type === "capsule") g = new THREE.CapsuleGeometry(a, 2 * b, 8, 20).rotateX(Math.PI / 2);
    else return null;  // a shape type this viewer does not know
    const visual = !s.collide;
    const m = new THREE.MeshLambertMaterial({
      color: new THREE.Color(rgba[0], rgba[1], rgba[2]),
      transparent: visual || rgba[3] < 1, opacity: visual ? 0.35 : rgba[3],
    });
    const mesh = new THREE.Mesh(g, m);
    mesh.position.set(s.pos[0], s.pos[1], s.pos[2]);
    mesh.quaternion.set(s.quat[0], s.quat[1], s.quat[2], s.quat[3]);
    return mesh;
  }

  function line(points, color) {
    const g = new THREE.BufferGeometry().setFromPoints(points.map((p) => new THREE.Vector3(p[0], p[1], p[2])));
    return new THREE.Line(g, new THREE.LineBasicMaterial({ color }));
  }

  function dots(points, color, radius) {
    const group = new THREE.Group();
    const g = new THREE.SphereGeometry(radius, 12, 8);
    const m = new THREE.MeshBasicMaterial({ color });
    for (const p of points) {
      const s = new THREE.Mesh(g, m);
      s.position.set(p[0], p[1], p[2]);
      group.add(s);
    }
    return group;
  }

  /// The plan the episode followed after k steps.
  function planAt(r, k) {
    let plan = null;
    for (const p of r.header.plans) if (p.step <= k) plan = p;
    return plan;
  }

  function clearCurrent() {
    if (!current) return;
    for (const o of current.objects) scene.remove(o);
    current = null;
  }

  function load(index) {
    clearCurrent();
    const r = replays[index];
    const objects = [];
    const bodies = r.header.bodies.map((b) => {
      const group = new THREE.Group();
      group.name = b.name;
      for (const s of b.shapes) {
        const m = shapeMesh(s, b.rgba);
        if (m) group.add(m);
      }
      scene.add(group);
      objects.push(group);
      return group;
    });
    const exec = [];
    for (let k = 0; k < r.frames; ++k) exec.push([r.ee[3 * k], r.ee[3 * k + 1], r.ee[3 * k + 2]]);
    const overlays = { waypoints: new THREE.Group(), substates: new THREE.Group(), executed: line(exec, 0xff40ff),
                       feedback: new THREE.Group() };
    const planObjects = r.header.plans.map((p) => {
      const w = dots(p.waypoints, 0xffe040, 0.012);
      const s = new THREE.Group();
      if (p.substates.length > 0) {
        s.add(line(p.substates, 0x40e0ff));
        s.add(dots(p.substates, 0x40e0ff, 0.004));
      }
      overlays.waypoints.add(w);
      overlays.substates.add(s);
      return { plan: p, w, s };
    });
    const eventObjects = r.header.events.map((e) => {
      const m = dots([e.where], e.replan_ok ? 0xffa020 : 0xff2020, 0.02);
      overlays.feedback.add(m);
      return { event: e, m };
    });
    for (const k of toggles) {
      scene.add(overlays[k]);
      objects.push(overlays[k]);
    }
    current = { index, replay: r, bodies, overlays, planObjects, eventObjects, objects };
    for (const tr of document.querySelectorAll("#episodes tbody tr"))
      tr.classList.toggle("current", Number(tr.dataset.index) === index);
    const h = r.header;
    document.getElementById("info").innerHTML =
      `<p><b>${h.task}</b> ${h.source} ${h.episode}, seed ${h.seed}<br>status ${h.status}, ${h.length} steps` +
      `, return ${h.return.toFixed(2)}${h.success_step >= 0 ? `, success after step ${h.success_step}` : ""}` +
      `<br>${h.plans.length} plan(s), ${h.events.length} feedback event(s)</p>`;
    const ev = document.getElementById("events");
    ev.innerHTML = "";
    for (const e of h.events) {
      const d = document.createElement("div");
      d.textContent = `step ${Math.max(0, e.step)}: ${e.kind}${e.replanned ? (e.replan_ok ? ", replanned" : ", replan failed") : ""}` +
        ` - ${e.text}${e.note ? " (" + e.note + ")" : ""}`;
      d.style.cursor = "pointer";
      d.onclick = () => setStep(Math.max(0, e.step));
      ev.appendChild(d);
    }
    scrubber.max = String(r.frames - 1);
    frameCamera(r);
    setStep(0);
  }

  function frameCamera(r) {
    const box = new THREE.Box3();
    for (let k = 0; k < r.frames; ++k) box.expandByPoint(new THREE.Vector3(r.ee[3 * k], r.ee[3 * k + 1], r.ee[3 * k + 2]));
    const g = r.header.goal;
    box.expandByPoint(new THREE.Vector3(g[0], g[1], g[2]));
    const centre = box.getCenter(new THREE.Vector3());
    const size = Math.max(0.9, box.getSize(new THREE.Vector3()).length());
    controls.target.copy(centre);
    camera.position.set(centre.x + 1.0 * size, centre.y - 0.9 * size, centre.z + 0.75 * size);
    controls.update();
  }

  function setStep(k) {
    if (!current) return;
    const r = current.replay;
    step = Math.max(0, Math.min(r.frames - 1, k | 0));
    const base = step * r.nbodies * 7;
    current.bodies.forEach((g, b) => {
      const o = base + b * 7;
      g.position.set(r.poses[o], r.poses[o + 1], r.poses[o + 2]);
      g.quaternion.set(r.poses[o + 3], r.poses[o + 4], r.poses[o + 5], r.poses[o + 6]);
    });
    const plan = planAt(r, step);
    for (const p of current.planObjects) p.w.visible = p.s.visible = p.plan === plan;
    for (const e of current.eventObjects) e.m.visible = Math.max(0, e.event.step) <= step;
    for (const t of toggles) current.overlays[t].visible = document.getElementById("show-" + t).checked;
    scrubber.value = String(step);
    const dt = r.header.control_dt || 0;
    document.getElementById("time").textContent =
      `step ${step} / ${r.frames - 1}` + (dt > 0 ? `  (${(step * dt).toFixed(2)} s)` : "") +
      `  reward ${r.reward[step].toFixed(3)}`;
    draw();
  }

  function draw() {
    renderer.render(scene, camera);
  }

  function resize() {
    const w = host.clientWidth, h = host.clientHeight;
    renderer.setSize(w, h);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
    draw();
  }

  let lastTick = 0;
  function tick(t) {
    if (playing && current) {
      const dt = (current.replay.header.control_dt || 0.0125) * 1000;
      if (t - lastTick >= dt) {
        lastTick = t;
        if (step + 1 >= current.replay.frames) {
          playing = false;
          document.getElementById("play").textContent = "play";
        } else setStep(step + 1);
      }
    }
    requestAnimationFrame(tick);
  }

  const tbody = document.querySelector("#episodes tbody");
  replays.forEach((r, i) => {
    const h = r.header;
    const tr = document.createElement("tr");
    tr.dataset.index = String(i);
    const name = h.source === "planner" ? `episode ${h.episode}` : `trace ${h.episode} (${h.source})`;
    const cells = [name, h.status, h.success ? "yes" : "no", String(h.length), h.return.toFixed(2)];
    for (const c of cells) {
      const td = document.createElement("td");
      td.textContent = c;
      tr.appendChild(td);
    }
    tr.children[2].className = h.success ? "ok" : "bad";
    tr.onclick = () => load(i);
    tbody.appendChild(tr);
  });

  scrubber.oninput = () => setStep(Number(scrubber.value));
  document.getElementById("play").onclick = () => {
    playing = !playing;
    if (playing && current && step + 1 >= current.replay.frames) setStep(0);
    document.getElementById("play").textContent = playing ? "pause" : "play";
  };
  for (const t of toggles) document.getElementById("show-" + t).onchange = () => setStep(step);
  window.addEventListener("resize", resize);
  resize();
  if (replays.length > 0) load(0);
  requestAnimationFrame(tick);
  // For scripts driving the page (the browser test, tests/viewer/browser_test.mjs).
  window.lwmViewer = { replays, load, setStep, get step() { return step; }, get episode() { return current ? current.index : -1; } };
  document.body.dataset.ready = "1";
})();

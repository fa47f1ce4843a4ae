// The page of `midas serve`: the person's goal in three steps, what the robot is doing, the
// emergency stop; and for the engineer the plan, the automaton, the map and the trace, live
// over a WebSocket (/api/live: it holds none of the browser's six HTTP connections per host,
// so no number of open tabs keeps the stop from being sent). The page says at once when it has
// lost the robot, and finds it again by itself. No framework; docs/web.md describes the API.
"use strict";

const SVG = "http://www.w3.org/2000/svg";
const $ = (id) => document.getElementById(id);

const view = {
  goals: [],        // from /api/goals
  items: [],
  world: null,      // the static world, /api/world
  live: null,       // the latest world snapshot
  plan: null,
  scenario: null,
  state: "",        // the current state
  step: null,       // the plan step it carries out (the server's step map), null for none
  entered: new Set(),
  stepsEntered: new Set(),
  trail: [],        // where the robot has been, this mission
  mission: 0,
  phase: "idle",
  lastEvent: 0,     // the id of the last event the stream delivered
  queued: null,     // the id of the request this page gave while the robot was busy, while it waits
  choice: { item: null, goal: null },
};

// --- Talking to the server -------------------------------------------------------------------

// status 0: the request did not reach the server (or had no answer within `timeout` ms).
async function api(path, options = {}, timeout = 0) {
  const abort = new AbortController();
  const timer = timeout ? setTimeout(() => abort.abort(), timeout) : null;
  try {
    const res = await fetch(path, { credentials: "same-origin", signal: abort.signal, ...options });
    let body = null;
    try { body = await res.json(); } catch (_) { body = null; }
    return { status: res.status, body };
  } catch (_) {
    return { status: 0, body: null };
  } finally {
    if (timer) clearTimeout(timer);
  }
}

function post(path, body, timeout = 0) {
  return api(path, { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) }, timeout);
}

// --- The emergency stop ----------------------------------------------------------------------

// How long the stop may take to be confirmed before the page says it could not be sent.
const STOP_CONFIRM_MS = 2000;
const OWN_STOP_BUTTON = "Press the robot's own stop button.";

// The stop goes two ways at once: on the live view's socket (already open: needs no new
// connection) and as POST /api/stop; the first answer confirms it.
function emergencyStop() {
  const box = $("stop-status");
  const attempt = ++stopAttempts;
  box.dataset.state = "sending";
  box.textContent = "Stopping the robot…";
  let settled = false;
  const confirmed = (answer) => {
    if (settled || attempt !== stopAttempts) return;
    settled = true;
    box.dataset.state = "sent";
    box.textContent = answer && answer.stopped === false ? "Stop sent: the robot had no task running."
      : "Stop sent: the robot is stopping.";
  };
  const failed = (why) => {
    if (settled || attempt !== stopAttempts) return;
    settled = true;
    box.dataset.state = "failed";
    box.textContent = "The stop could not be sent (" + why + "). " + OWN_STOP_BUTTON;
  };
  pendingStop = confirmed;
  const sentOnSocket = live.socket && live.socket.readyState === WebSocket.OPEN;
  if (sentOnSocket) live.socket.send(JSON.stringify({ type: "stop" }));
  post("/api/stop", {}, STOP_CONFIRM_MS).then((r) => {
    if (r.status === 200) return confirmed(r.body);
    if (r.status === 0) {
      // Only the socket can still confirm it, and only if it was open.
      if (!sentOnSocket || !live.connected) failed("the page has lost the robot");
      return;
    }
    failed((r.body && r.body.error) || "answer " + r.status);
  });
  setTimeout(() => failed("no answer from the robot"), STOP_CONFIRM_MS);
}

let stopAttempts = 0;
let pendingStop = null;

// --- The person's three steps: what, where, confirm ---------------------------------------

function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

function showStep(name) {
  for (const s of ["what", "where", "confirm"]) {
    $("step-" + s).hidden = s !== name;
    const crumb = $("crumb-" + s);
    if (s === name) crumb.setAttribute("aria-current", "step"); else crumb.removeAttribute("aria-current");
  }
  // The focus goes to the step's first choice, so that Tab and Enter carry on from there.
  const first = $("step-" + name).querySelector("button");
  if (first) first.focus();
}

function itemLabel(name) {
  const i = view.items.find((x) => x.name === name) || (view.world && view.world.items.find((x) => x.name === name));
  return i ? i.label : name;
}

function renderWhat() {
  const box = $("what-choices");
  box.replaceChildren();
  if (view.items.length === 0) box.append(el("p", {}, "The robot knows of nothing it could fetch."));
  for (const item of view.items) {
    const b = el("button", { type: "button", class: "choice", "data-item": item.name });
    if (item.icon) b.append(el("span", { class: "icon", "aria-hidden": "true" }, item.icon));
    b.append(el("span", {}, item.label));
    b.addEventListener("click", () => chooseItem(item.name));
    box.append(b);
  }
  // Requests of no item ("Stop and come to me"): asked straight away, confirmed as the others.
  for (const g of view.goals.filter((x) => !x.item)) {
    const b = el("button", { type: "button", class: "choice", "data-request": g.request }, g.label);
    b.addEventListener("click", () => chooseGoal(g));
    box.append(b);
  }
}

function chooseItem(name) {
  view.choice.item = name;
  $("goal-error").hidden = true;
  const box = $("where-choices");
  box.replaceChildren();
  for (const g of view.goals.filter((x) => x.item === name)) {
    const b = el("button", { type: "button", class: "choice", "data-request": g.request }, g.label);
    b.addEventListener("click", () => chooseGoal(g));
    box.append(b);
  }
  $("where-title").textContent = "Where should the " + itemLabel(name) + " go?";
  showStep("where");
}

function chooseGoal(goal) {
  view.choice.goal = goal;
  // The package's own sentence when it has one, else the label with "it" named.
  $("confirm-text").textContent = (goal.confirm ||
    (goal.item ? goal.label.replace(/\bit\b/, "the " + itemLabel(goal.item)) : goal.label)) + "?";
  showStep("confirm");
}

async function submitGoal(request) {
  const error = $("goal-error");
  error.hidden = true;
  $("queued-note").hidden = true;
  offerMeanings("");
  const r = await post("/api/missions", { goal: request });
  if (r.status === 202 && r.body && r.body.queued) {
    const what = r.body.said || r.body.goal;
    $("queued-note").textContent = r.body.urgent
      ? "Urgent: the robot leaves what it is doing for this: " + what + "."
      : "The robot is busy: your request waits (number " + r.body.position + " in the queue): " + what + ".";
    $("queued-note").hidden = false;
    view.queued = r.body.request;
  }
  if (r.status === 202) return true;
  error.textContent = (r.body && r.body.error) ||
    (r.status === 0 ? "The goal did not reach the robot: the page has lost it." : "The robot did not take the goal (" + r.status + ").");
  error.hidden = false;
  offerMeanings(error.textContent);
  return false;
}

// "Did you mean 'bring the book'?" (a typo, a name of several things): each meaning a button
// that asks for it.
function offerMeanings(text) {
  const box = $("did-you-mean");
  box.replaceChildren();
  const asked = /Did you mean (.*)\?/.exec(text);
  const meanings = asked ? [...asked[1].matchAll(/'([^']+)'/g)].map((m) => m[1]) : [];
  for (const m of meanings) {
    const b = el("button", { type: "button", class: "choice", "data-meaning": m }, "Yes: " + m);
    b.addEventListener("click", () => submitGoal(m));
    box.append(b);
  }
  box.hidden = meanings.length === 0;
}

// --- What the robot is doing -----------------------------------------------------------------

function applyStatus(s) {
  // A status fetched before the latest event arrived would move the view back in time.
  if (s.event_id < view.lastEvent) return;
  view.mission = s.mission;
  view.phase = s.phase;
  view.state = s.state;
  view.step = s.step ?? null;
  view.entered = new Set(s.states_entered.map((e) => e.state));
  view.stepsEntered = new Set(s.steps_entered || []);
  $("doing").textContent = s.phase === "idle" ? "The robot is waiting for a task." : sentence(s.doing);
  const said = s.messages.filter((m) => forThePerson(m.text));
  const last = said.length ? said[said.length - 1].text : "";
  $("says").textContent = last ? "The robot says: " + last : "";
  showWhy(s.told);
  if (s.error) {
    $("goal-error").textContent = s.error.reason;
    $("goal-error").hidden = false;
  }
  document.body.dataset.phase = s.phase;
  document.body.dataset.outcome = s.report ? s.report.outcome : "";
  renderQueue(s.queue);
  drawAutomaton();
  markPlan();
}

// --- Waiting requests ------------------------------------------------------------------------

// The queue as the server gives it (status.queue, the "queue" event): each request in the
// person's words with a button that cancels it; after a stop, one to go on with them.
function renderQueue(q) {
  if (!q) return;
  const list = $("queue-list");
  list.replaceChildren();
  for (const r of q.requests) {
    const what = sentence(r.said || r.goal);
    const li = el("li", { "data-request-id": String(r.id) });
    li.append(el("span", { class: "what" }, (r.urgent ? "Urgent: " : "") + what));
    const cancel = el("button", { type: "button", class: "cancel", "aria-label": "Cancel: " + what }, "Cancel");
    cancel.addEventListener("click", () => cancelRequest(r.id));
    li.append(cancel);
    list.append(li);
  }
  // The note on where the person's request waits goes once it waits no more (started, cancelled).
  if (view.queued && !q.requests.some((r) => r.id === view.queued)) {
    view.queued = null;
    $("queued-note").hidden = true;
  }
  $("queue").hidden = q.requests.length === 0;
  $("queue-held").hidden = !q.held || q.requests.length === 0;
  document.body.dataset.queue = String(q.requests.length);
}

async function cancelRequest(id) {
  const r = await api("/api/queue/" + id, { method: "DELETE" });
  if (r.status === 200) renderQueue(r.body.queue);
  else refreshStatus();  // gone meanwhile (started, taken on the same trip): the status says
}

async function resumeQueue() {
  const r = await post("/api/queue/resume", {});
  if (r.status === 200) renderQueue(r.body.queue);
}

// The last replan of the mission, in the person's words, until the mission ends (and after).
function showWhy(told) {
  $("why").textContent = told ? "Change of plan: " + told : "";
  $("why").hidden = !told;
}

// DisplayAgentStatus lines ("agent Automate1 in state ...") are for the engineer: the trace
// has them; the person reads the robot's messages.
function forThePerson(text) {
  return !/^agent \S+ in state /.test(text);
}

function sentence(text) {
  if (!text) return "";
  return text.charAt(0).toUpperCase() + text.slice(1);
}

// --- The engineer's view: plan ---------------------------------------------------------------

function drawPlan() {
  const body = $("plan").tBodies[0];
  body.replaceChildren();
  if (!view.plan) {
    $("plan-summary").textContent = "No plan yet.";
    return;
  }
  const p = view.plan;
  $("plan-summary").textContent = `${p.steps.length} steps, cost ${p.cost}, for ${p.goal_pddl} ` +
    `(planned in ${p.planning_seconds.toFixed(2)} s)`;
  for (const s of p.steps) {
    const tr = el("tr", { "data-state": s.state, "data-step": String(s.index) });
    if (s.engineer) tr.title = sentence(s.engineer);  // the package's words for the step
    tr.append(el("td", {}, String(s.index)), el("td", {}, s.action), el("td", {}, s.args.join(" ")));
    body.append(tr);
  }
  markPlan();
}

// The plans this mission left behind (after a replan), each with why, from GET /api/plans.
async function loadPlans() {
  const r = await api("/api/plans");
  const box = $("plans-history");
  box.replaceChildren();
  const earlier = r.status === 200 ? r.body.plans.slice(0, -1) : [];
  $("earlier-plans").hidden = earlier.length === 0;
  earlier.forEach((entry, i) => {
    const next = r.body.plans[i + 1];
    const p = entry.plan;
    const li = el("li", { "data-attempt": String(entry.attempt) });
    li.append(el("p", {}, `Plan ${i + 1}: ${p.steps.length} steps, cost ${p.cost}, from ${entry.time_s.toFixed(1)} s; ` +
      `left for: ${next.reason}`));
    if (next.told) li.append(el("p", { class: "told" }, "The person was told: " + next.told));
    const steps = el("ol", { start: "0" });
    for (const s of p.steps) steps.append(el("li", {}, `${s.action} ${s.args.join(" ")}`));
    li.append(steps);
    box.append(li);
  });
}

// The server says which plan step each state carries out (a later stage of a step, or a step
// that repeats an earlier action, is told apart there): the row is found by the step's index.
function markPlan() {
  const current = view.step == null ? null : String(view.step);
  for (const tr of $("plan").tBodies[0].rows) {
    tr.classList.toggle("current", tr.dataset.step === current);
    tr.classList.toggle("done", view.stepsEntered.has(Number(tr.dataset.step)) && tr.dataset.step !== current);
  }
}

// --- The automaton ---------------------------------------------------------------------------

const BOX = { w: 250, h: 58, gapX: 40, gapY: 44, cols: 4 };

function svg(tag, attrs = {}, text) {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

// A state's name on two lines: the action, then its arguments.
function stateText(g, name, x, y) {
  const [head, ...rest] = name.split(" ");
  const t = svg("text", { x, y, "text-anchor": "middle" });
  t.append(svg("tspan", { x, dy: "-0.2em", class: "head" }, head));
  if (rest.length) t.append(svg("tspan", { x, dy: "1.2em", class: "args" }, rest.join(" ")));
  g.append(t);
}

function drawAutomaton() {
  const root = $("automaton");
  root.replaceChildren();
  if (!view.scenario || !view.scenario.sequences.length) {
    root.setAttribute("viewBox", "0 0 1000 40");
    root.append(svg("text", { x: 10, y: 25 }, "No scenario yet."));
    return;
  }
  const seq = view.scenario.sequences[0];
  const states = seq.states;
  const pos = new Map();
  // A snake: left to right, then right to left, so that each step is next to the one before.
  states.forEach((s, i) => {
    const row = Math.floor(i / BOX.cols);
    let col = i % BOX.cols;
    if (row % 2) col = BOX.cols - 1 - col;
    pos.set(s.name, { x: 20 + col * (BOX.w + BOX.gapX), y: 20 + row * (BOX.h + BOX.gapY) });
  });
  const rows = Math.ceil(states.length / BOX.cols);
  const width = 20 + BOX.cols * (BOX.w + BOX.gapX);
  const allY = 20 + rows * (BOX.h + BOX.gapY);
  const height = allY + (seq.all_states ? 40 + 26 * seq.all_states.transitions.length : 0);
  root.setAttribute("viewBox", `0 0 ${width} ${height}`);
  const defs = svg("defs");
  const marker = svg("marker", { id: "arrow", viewBox: "0 0 10 10", refX: 9, refY: 5, markerWidth: 7, markerHeight: 7, orient: "auto-start-reverse" });
  marker.append(svg("path", { d: "M0,0 L10,5 L0,10 z" }));
  defs.append(marker);
  root.append(defs);

  const center = (p) => ({ x: p.x + BOX.w / 2, y: p.y + BOX.h / 2 });
  const edges = svg("g", { class: "edges" });
  for (const s of states) {
    for (const t of s.transitions) {
      if (!t.next || !pos.has(t.next)) continue;
      const a = center(pos.get(s.name)), b = center(pos.get(t.next));
      const failure = t.next === "PlanFailed";
      const line = clipToBoxes(a, b);
      const path = svg("line", { x1: line.a.x, y1: line.a.y, x2: line.b.x, y2: line.b.y,
        class: failure ? "edge failure" : "edge", "marker-end": "url(#arrow)" });
      path.append(svg("title", {}, `${s.name} --${t.event || t.condition}--> ${t.next}`));
      edges.append(path);
    }
  }
  root.append(edges);

  for (const s of states) {
    const p = pos.get(s.name);
    const cls = ["state", s.kind];
    if (s.name === view.state) cls.push("current");
    else if (view.entered.has(s.name)) cls.push("done");
    const g = svg("g", { class: cls.join(" "), "data-state": s.name });
    if (s.name === view.state) g.setAttribute("aria-current", "step");
    g.append(svg("title", {}, s.name + (s.note ? " — " + s.note : "")));
    g.append(svg("rect", { x: p.x, y: p.y, width: BOX.w, height: BOX.h, rx: s.kind === "final" ? 24 : 6 }));
    stateText(g, s.name, p.x + BOX.w / 2, p.y + BOX.h / 2);
    root.append(g);
  }

  // AllStates apart: always active, its transitions may leave any state.
  if (seq.all_states) {
    const g = svg("g", { class: "state allstates", "data-state": "AllStates" });
    const h = 30 + 26 * seq.all_states.transitions.length;
    g.append(svg("rect", { x: 20, y: allY, width: width - 40, height: h, rx: 6 }));
    g.append(svg("text", { x: 32, y: allY + 22, class: "head" }, "AllStates (active in every state)"));
    seq.all_states.transitions.forEach((t, i) => {
      g.append(svg("text", { x: 32, y: allY + 48 + 26 * i, class: "args" },
        `on ${t.event ? "event " + t.event : "condition " + t.condition} → ${t.next || "(stay)"}` +
        (t.note ? `  (${t.note})` : "")));
    });
    root.append(g);
  }
}

// The segment between two box centres, cut at the boxes' borders.
function clipToBoxes(a, b) {
  const dx = b.x - a.x, dy = b.y - a.y;
  const hw = BOX.w / 2, hh = BOX.h / 2;
  const cut = Math.min(dx ? hw / Math.abs(dx) : Infinity, dy ? hh / Math.abs(dy) : Infinity);
  const s = Math.min(cut, 0.49);
  return { a: { x: a.x + dx * s, y: a.y + dy * s }, b: { x: b.x - dx * s, y: b.y - dy * s } };
}

// --- The map ---------------------------------------------------------------------------------

function mapFrame() {
  const m = view.world.map;
  const W = m.width * m.resolution, H = m.height * m.resolution;
  return { W, H, x: (x) => x - m.origin[0], y: (y) => H - (y - m.origin[1]) };
}

function wallsImage() {
  const m = view.world.map;
  if (!m.width || !m.height) return null;
  const canvas = document.createElement("canvas");
  canvas.width = m.width;
  canvas.height = m.height;
  const ctx = canvas.getContext("2d");
  const img = ctx.createImageData(m.width, m.height);
  for (let r = 0; r < m.height; ++r) {
    const row = m.rows[r];
    for (let c = 0; c < m.width; ++c) {
      const k = 4 * (r * m.width + c);
      const wall = row.charCodeAt(c) === 49;  // '1'
      img.data[k] = img.data[k + 1] = img.data[k + 2] = wall ? 20 : 255;
      img.data[k + 3] = wall ? 255 : 0;
    }
  }
  ctx.putImageData(img, 0, 0);
  return canvas.toDataURL("image/png");
}

let wallsUrl = null;

function waypoint(name) {
  return view.world.waypoints.find((w) => w.name === name);
}

// The room a point lies in (even-odd rule over the room's polygon), or "".
function roomOf(x, y) {
  for (const r of view.world.rooms) {
    let inside = false;
    const a = r.area;
    for (let i = 0, j = a.length - 1; i < a.length; j = i++) {
      if ((a[i][1] > y) !== (a[j][1] > y) && x < (a[j][0] - a[i][0]) * (y - a[i][1]) / (a[j][1] - a[i][1]) + a[i][0]) inside = !inside;
    }
    if (inside) return r.label;
  }
  return "";
}

function drawMap() {
  const root = $("map");
  root.replaceChildren();
  if (!view.world) return;
  const f = mapFrame();
  root.setAttribute("viewBox", `0 0 ${f.W} ${f.H}`);
  const px = f.W / 100;  // sizes in metres that read well at any map size
  for (const r of view.world.rooms) {
    root.append(svg("polygon", { class: "room", points: r.area.map((p) => `${f.x(p[0])},${f.y(p[1])}`).join(" ") }));
  }
  if (wallsUrl === null) wallsUrl = wallsImage() || "";
  if (wallsUrl) {
    root.append(svg("image", { href: wallsUrl, x: 0, y: 0, width: f.W, height: f.H, preserveAspectRatio: "none", class: "walls" }));
  }
  for (const r of view.world.rooms) {
    const xs = r.area.map((p) => p[0]), ys = r.area.map((p) => p[1]);
    const cx = (Math.min(...xs) + Math.max(...xs)) / 2, top = Math.max(...ys);
    root.append(svg("text", { class: "room-label", x: f.x(cx), y: f.y(top) + 4 * px, "text-anchor": "middle", "font-size": 3 * px }, r.label));
  }
  const liveDoors = new Map(((view.live && view.live.doors) || []).map((d) => [d.name, d.open]));
  for (const d of view.world.doors) {
    const open = liveDoors.has(d.name) ? liveDoors.get(d.name) : d.open;
    const poly = svg("polygon", { class: open ? "door open" : "door closed", "data-door": d.name,
      points: d.area.map((p) => `${f.x(p[0])},${f.y(p[1])}`).join(" ") });
    poly.append(svg("title", {}, `${d.name}: ${open ? "open" : "closed"}`));
    root.append(poly);
  }
  if (view.plan && view.plan.route.length) {
    root.append(svg("polyline", { class: "route", "stroke-width": px * 0.8,
      points: view.plan.route.map((p) => `${f.x(p[0])},${f.y(p[1])}`).join(" ") }));
  }
  if (view.trail.length > 1) {
    root.append(svg("polyline", { class: "trail", "stroke-width": px * 0.8,
      points: view.trail.map((p) => `${f.x(p[0])},${f.y(p[1])}`).join(" ") }));
  }
  for (const w of view.world.waypoints) {
    root.append(svg("circle", { class: "waypoint", cx: f.x(w.x), cy: f.y(w.y), r: px }));
    root.append(svg("text", { class: "waypoint-label", x: f.x(w.x) + 1.5 * px, y: f.y(w.y) - 1.5 * px, "font-size": 2.5 * px }, w.name));
  }
  const person = waypoint(view.world.person.waypoint);
  if (person) {
    root.append(svg("text", { class: "person", x: f.x(person.x), y: f.y(person.y) + 6 * px, "text-anchor": "middle", "font-size": 5 * px }, "🧑"));
  }
  // Items where they are now (the snapshot), else where the world file puts them: on the floor
  // plan where they lie (x, y), or, not known, beside the waypoint they are grasped from.
  const liveItems = new Map(((view.live && view.live.items) || []).map((i) => [i.name, i]));
  const r = view.live ? view.live.robot : null;
  const lies = (i) => (i && typeof i.x === "number" ? { x: i.x, y: i.y } : null);
  view.world.items.forEach((item, k) => {
    const now = liveItems.get(item.name);
    let at = null, beside = false;
    if (now && now.place === "held" && r) at = { x: r.x, y: r.y };
    else if (now && now.place === "person" && person) at = person;
    else at = now ? lies(now) : lies(item);
    if (!at) {
      at = waypoint((now && now.waypoint) || item.waypoint);
      beside = true;
    }
    if (!at) return;
    const dx = beside ? (k % 3 - 1) * 3 * px : 0, dy = beside ? -3 * px : 0;
    const t = svg("text", { class: "item", "data-item": item.name, x: f.x(at.x) + dx, y: f.y(at.y) + dy,
      "text-anchor": "middle", "dominant-baseline": "central", "font-size": 4 * px }, item.icon || "◆");
    t.append(svg("title", {}, `${item.label}: ${now ? now.place : "in " + item.scene}`));
    root.append(t);
  });
  const start = waypoint(view.world.robot.start);
  const robot = r || (start ? { x: start.x, y: start.y, theta: start.theta, waypoint: start.name } : null);
  if (robot) {
    const g = svg("g", { id: "map-robot", "data-waypoint": robot.waypoint || "" });
    const rad = Math.max(view.world.robot.radius, 2 * px);
    g.append(svg("circle", { cx: f.x(robot.x), cy: f.y(robot.y), r: rad, class: "robot" }));
    g.append(svg("line", { x1: f.x(robot.x), y1: f.y(robot.y), class: "heading", "stroke-width": px * 0.8,
      x2: f.x(robot.x + rad * Math.cos(robot.theta)), y2: f.y(robot.y + rad * Math.sin(robot.theta)) }));
    root.append(g);
    const room = roomOf(robot.x, robot.y);
    let where = robot.waypoint ? `at ${robot.waypoint}` : "driving";
    if (room) where += ` in the ${room}`;
    if (robot.waypoint && robot.waypoint === view.world.person.waypoint) where += ", with the person";
    $("map-caption").textContent = `Robot ${where}` +
      (view.live ? `; ${view.live.distance_driven_m.toFixed(1)} m driven` : "") + ".";
  }
}

// --- The trace -------------------------------------------------------------------------------

function addTrace(line) {
  const list = $("trace");
  const li = el("li", { class: "trace-" + line.kind }, `${line.time_s.toFixed(1)} s  ${line.kind}  ${line.text}`);
  list.append(li);
  while (list.children.length > 500) list.firstElementChild.remove();
  list.scrollTop = list.scrollHeight;
}

async function loadTrace() {
  const r = await api("/api/trace");
  $("trace").replaceChildren();
  if (r.status === 200) r.body.lines.forEach(addTrace);
}

// --- The connection ----------------------------------------------------------------------------

// The live view's socket, and whether the page has the robot.
const live = { socket: null, connected: false, lastMessage: 0, retry: 0, timer: null };
// No message (not even the idle tick, every 10 s) for this long: the robot is lost.
const SILENCE_MS = 25000;

function showConnection(connected) {
  live.connected = connected;
  document.body.dataset.connection = connected ? "up" : "lost";
  const box = $("connection");
  if (connected) {
    box.hidden = true;
    return;
  }
  box.textContent = "The page has lost the robot: it cannot show what the robot does, and the emergency stop " +
    "cannot be sent from here. " + OWN_STOP_BUTTON + " The page reconnects by itself.";
  box.hidden = false;
  $("doing").textContent = "Not connected to the robot.";
  const stop = $("stop-status");
  if (stop.dataset.state === "sending") {
    stop.dataset.state = "failed";
    stop.textContent = "The stop could not be sent (the page has lost the robot). " + OWN_STOP_BUTTON;
  }
}

function lost() {
  if (live.socket) {
    live.socket.onclose = live.socket.onerror = live.socket.onmessage = null;
    try { live.socket.close(); } catch (_) { /* already closed */ }
    live.socket = null;
  }
  showConnection(false);
  // Again soon, then every few seconds: the server may be restarting.
  const wait = Math.min(500 * 2 ** live.retry, 3000);
  live.retry += 1;
  clearTimeout(live.timer);
  live.timer = setTimeout(connect, wait);
}

// (Re)connects: the whole view from the API, then the live view from the status's event.
async function connect() {
  clearTimeout(live.timer);
  if (!view.world) {
    if (!(await loadStatic())) return lost();
  }
  // A restarted server counts its events from 1 again.
  view.lastEvent = 0;
  const after = await refreshAll();
  if (after === null) return lost();
  listen(after);
}

setInterval(() => {
  if (live.connected && Date.now() - live.lastMessage > SILENCE_MS) lost();
}, 1000);

// The live view's messages as events of their type ("state", "world", ...), so that each is
// handled as the event stream's were.
function openLive(after) {
  const target = new EventTarget();
  const scheme = location.protocol === "https:" ? "wss:" : "ws:";
  const socket = new WebSocket(`${scheme}//${location.host}/api/live?after=${after}`);
  live.socket = socket;
  socket.onopen = () => {
    live.retry = 0;
    live.lastMessage = Date.now();
    showConnection(true);
  };
  socket.onmessage = (m) => {
    live.lastMessage = Date.now();
    let msg = null;
    try { msg = JSON.parse(m.data); } catch (_) { return; }
    if (msg.type === "stopped") {
      if (pendingStop) pendingStop(msg.data);
      return;
    }
    if (msg.type === "tick") return;
    target.dispatchEvent(new MessageEvent(msg.type, {
      data: JSON.stringify(msg.data), lastEventId: msg.id === undefined ? "" : String(msg.id) }));
  };
  socket.onclose = socket.onerror = () => { if (live.socket === socket) lost(); };
  return target;
}

// --- Live updates ----------------------------------------------------------------------------

// Returns the status's event id, or null when the server did not answer.
async function refreshAll() {
  const status = await api("/api/status");
  if (status.status === 0) return null;
  const hasPlan = status.status === 200 && status.body.has_plan;
  const [plan, scenario] = hasPlan ? await Promise.all([api("/api/plan"), api("/api/scenario")]) : [{}, {}];
  // A "plan" event that arrived while the status was on its way is newer than a status without a
  // plan: keep what the event brought.
  const stale = status.status === 200 && status.body.event_id < view.lastEvent;
  if (hasPlan || !stale) {
    view.plan = plan.status === 200 ? plan.body : null;
    view.scenario = scenario.status === 200 ? scenario.body : null;
  }
  drawPlan();
  if (status.status === 200) applyStatus(status.body);
  // The history is fetched only when there is one (a replan): most missions have one plan.
  if (status.status === 200 && status.body.plans > 1) await loadPlans();
  else $("earlier-plans").hidden = true;
  await loadTrace();
  drawMap();
  return status.status === 200 ? status.body.event_id : 0;
}

function listen(after) {
  const source = openLive(after);
  // Every listener first records the event's id (see applyStatus).
  const seen = (e) => { if (e.lastEventId) view.lastEvent = Math.max(view.lastEvent, Number(e.lastEventId)); };
  source.addEventListener("mission", (e) => {
    seen(e);
    view.trail = [];
    view.plan = null;
    view.scenario = null;
    $("goal-error").hidden = true;
    refreshAll();
  });
  source.addEventListener("plan", (e) => {
    seen(e);
    const d = JSON.parse(e.data);
    view.plan = d.plan;
    view.scenario = d.scenario;
    view.step = null;
    view.stepsEntered = new Set();  // a new plan (or a replan): its table starts afresh
    if (d.told) {
      $("doing").textContent = d.told;
      showWhy(d.told);
    }
    drawPlan();
    if (d.plans > 1) loadPlans();
    refreshStatus();
    drawMap();
  });
  source.addEventListener("state", (e) => {
    seen(e);
    const d = JSON.parse(e.data);
    view.state = d.state;
    view.step = d.step ?? null;
    view.entered.add(d.state);
    if (d.step != null) view.stepsEntered.add(d.step);
    addTrace({ time_s: d.time_s, kind: "state", text: d.state });
    $("doing").textContent = sentence(d.says || d.note || d.state);
    drawAutomaton();
    markPlan();
  });
  source.addEventListener("message", (e) => {
    seen(e);
    const d = JSON.parse(e.data);
    addTrace({ time_s: d.time_s, kind: d.kind, text: d.text });
    if (d.kind === "display" && forThePerson(d.text)) $("says").textContent = "The robot says: " + d.text;
  });
  source.addEventListener("world", (e) => {
    view.live = JSON.parse(e.data);
    const r = view.live.robot;
    const last = view.trail[view.trail.length - 1];
    if (!last || last[0] !== r.x || last[1] !== r.y) view.trail.push([r.x, r.y]);
    // A tab in the background draws the map when it is shown again: twenty maps a second in
    // every open tab would take the machine's time from the one the person uses.
    if (!document.hidden) drawMap();
  });
  source.addEventListener("finished", (e) => { seen(e); refreshStatus(); loadTrace(); });
  source.addEventListener("queue", (e) => { seen(e); renderQueue(JSON.parse(e.data)); });
  // A waiting request taken on the same trip: said at once; the plan event that follows tells
  // the change of plan.
  source.addEventListener("merged", (e) => {
    seen(e);
    const d = JSON.parse(e.data);
    $("queued-note").textContent = "Taken on the same trip: " + (d.said || d.goal) + ".";
    $("queued-note").hidden = false;
  });
  source.addEventListener("error", (e) => {
    if (e.data) { seen(e); refreshStatus(); loadTrace(); }
  });
}

async function refreshStatus() {
  const r = await api("/api/status");
  if (r.status === 200) applyStatus(r.body);
}

// --- Start -----------------------------------------------------------------------------------

// The goals and the world: once, from the first server that answers.
async function loadStatic() {
  const [goals, world] = await Promise.all([api("/api/goals"), api("/api/world")]);
  if (goals.status !== 200 || world.status !== 200) {
    $("doing").textContent = goals.status === 0 ? "Not connected to the robot."
      : "The page cannot reach the robot (" + goals.status + ").";
    return false;
  }
  view.goals = goals.body.goals;
  view.items = goals.body.items;
  view.world = world.body;
  view.live = world.body.live;
  renderWhat();
  drawAutomaton();
  return true;
}

async function start() {
  $("stop").addEventListener("click", emergencyStop);
  document.addEventListener("visibilitychange", () => { if (!document.hidden && view.world) drawMap(); });
  document.addEventListener("keydown", (e) => {
    if (e.key === "Escape") { e.preventDefault(); emergencyStop(); }
  });
  $("where-back").addEventListener("click", () => showStep("what"));
  $("queue-resume").addEventListener("click", resumeQueue);
  $("confirm-back").addEventListener("click", () => showStep("where"));
  $("confirm-yes").addEventListener("click", async () => {
    if (view.choice.goal && await submitGoal(view.choice.goal.request)) showStep("what");
  });
  $("goal-form").addEventListener("submit", (e) => {
    e.preventDefault();
    submitGoal($("goal-input").value);
  });

  await connect();
  document.body.dataset.ready = "true";
}

start();

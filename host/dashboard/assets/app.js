// The adaptask dashboard: draws the map, the mission, the fleet and the
// log from the run's server-sent events; deploys and retracts with the
// run's token (taken from the page's URL).
"use strict";

const token = new URLSearchParams(location.search).get("token");
const SVG = "http://www.w3.org/2000/svg";
const COLOURS = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"];
const ROOMS = ["#fdf6e3", "#eef5fb", "#f1f8ee", "#fbeef3", "#f3f0fa"];
const $ = (id) => document.getElementById(id);

let mission = null;      // GET /api/mission
let missionRev = -1;
let frame = null;        // the newest frame
let frame_map = null;    // {x(), y()} of the drawn map
const robotColour = new Map();
const logLines = [];

function el(tag, attrs = {}, text) {
  const node = document.createElementNS(tag === "svg" || attrs.svg ? SVG : "http://www.w3.org/1999/xhtml", tag);
  for (const [k, v] of Object.entries(attrs)) if (k !== "svg") node.setAttribute(k, v);
  if (text !== undefined) node.textContent = text;
  return node;
}
const svg = (tag, attrs, text) => el(tag, { ...attrs, svg: true }, text);
const html = (tag, attrs, text) => el(tag, attrs, text);

$("access").textContent = token ? "operator: deploy and retract enabled" : "view only: open the URL with the run's token to deploy";

// ---- map -------------------------------------------------------------
function drawMap(map) {
  const root = $("map");
  root.replaceChildren();
  const xs = [], ys = [];
  for (const r of Object.values(map.rooms || {})) { xs.push(r.min[0], r.max[0]); ys.push(r.min[1], r.max[1]); }
  for (const w of map.walls || []) { xs.push(w.from[0], w.to[0]); ys.push(w.from[1], w.to[1]); }
  for (const p of Object.values(map.places || {})) { xs.push(p.x); ys.push(p.y); }
  const pad = 0.6;
  const minX = Math.min(...xs) - pad, maxX = Math.max(...xs) + pad;
  const minY = Math.min(...ys) - pad, maxY = Math.max(...ys) + pad;
  root.setAttribute("viewBox", `0 0 ${maxX - minX} ${maxY - minY}`);
  const X = (x) => x - minX, Y = (y) => maxY - y;
  frame_map = { X, Y };
  const base = svg("g", { id: "map-base" });
  Object.entries(map.rooms || {}).forEach(([name, r], i) => {
    base.append(svg("rect", { class: "room", x: X(r.min[0]), y: Y(r.max[1]), width: r.max[0] - r.min[0], height: r.max[1] - r.min[1], fill: ROOMS[i % ROOMS.length] }));
    base.append(svg("text", { class: "room-label", x: X(r.min[0]) + 0.1, y: Y(r.max[1]) + 0.38 }, name));
  });
  for (const route of map.routes || []) {
    const a = map.places[route.from], b = map.places[route.to];
    if (a && b) base.append(svg("line", { class: "route", x1: X(a.x), y1: Y(a.y), x2: X(b.x), y2: Y(b.y) }));
  }
  for (const w of map.walls || []) base.append(svg("line", { class: "wall", x1: X(w.from[0]), y1: Y(w.from[1]), x2: X(w.to[0]), y2: Y(w.to[1]) }));
  for (const [name, p] of Object.entries(map.places || {})) {
    base.append(svg("circle", { class: "place", cx: X(p.x), cy: Y(p.y), r: 0.05 }));
    base.append(svg("text", { class: "place-label", x: X(p.x) + 0.08, y: Y(p.y) - 0.08 }, name));
  }
  root.append(base, svg("g", { id: "map-objects" }), svg("g", { id: "map-humans" }), svg("g", { id: "map-robots" }));
}

function colourOf(robot) {
  if (!robotColour.has(robot)) robotColour.set(robot, COLOURS[robotColour.size % COLOURS.length]);
  return robotColour.get(robot);
}

function drawWorld(world, status) {
  if (!frame_map) return;
  const { X, Y } = frame_map;
  const byId = new Map((status?.robots || []).map((r) => [r.robot, r]));
  // Robots: the world state's poses, else (a coordinator without the world) their reports.
  const robots = world ? world.robots : (status?.robots || []).map((r) => ({ id: r.robot, x: r.pose[0], y: r.pose[1], theta: r.pose[2], nav: "" }));
  const layer = $("map-robots");
  layer.replaceChildren();
  for (const r of robots) {
    const s = byId.get(r.id);
    const g = svg("g", { class: "robot", "data-robot": r.id, transform: `translate(${X(r.x)} ${Y(r.y)})` });
    const colour = colourOf(r.id);
    g.append(svg("circle", { class: "robot-body", r: 0.2, fill: colour }));
    g.append(svg("line", { class: "robot-heading", x1: 0, y1: 0, x2: 0.2 * Math.cos(r.theta), y2: -0.2 * Math.sin(r.theta) }));
    g.append(svg("text", { class: "robot-label", x: 0.26, y: -0.05, fill: colour }, r.id));
    const task = s ? (s.activity ? s.current : s.phase) : "";
    if (task) g.append(svg("text", { class: "robot-task", x: 0.26, y: 0.2 }, task.length > 48 ? task.slice(0, 47) + "…" : task));
    layer.append(g);
  }
  const humans = $("map-humans");
  humans.replaceChildren();
  for (const h of world?.humans || []) {
    const g = svg("g", { class: "human-mark", "data-human": h.id });
    g.append(svg("circle", { class: `human ${h.status}`, cx: X(h.x), cy: Y(h.y), r: 0.17 }));
    g.append(svg("text", { class: "human-label", x: X(h.x) + 0.2, y: Y(h.y) + 0.3 }, `${h.id} (${h.kind}, ${h.posture})`));
    humans.append(g);
  }
  const objects = $("map-objects");
  objects.replaceChildren();
  for (const o of world?.objects || []) {
    const g = svg("g", { class: "object-mark", "data-object": o.name });
    g.append(svg("rect", { class: "object", x: X(o.x) - 0.08, y: Y(o.y) - 0.08, width: 0.16, height: 0.16 }));
    const holder = o.holder ? `, held by ${o.holder}` : "";
    g.append(svg("text", { class: "object-label", x: X(o.x) + 0.12, y: Y(o.y) - 0.12 }, `${o.name}: ${o.state}${holder}`));
    objects.append(g);
  }
}

// ---- mission ---------------------------------------------------------
function kindOf(task) {
  const [kind, body] = Object.entries(task.kind)[0];
  return { kind, body };
}

function taskStates(status) {
  const states = new Map();
  for (const t of status?.tasks || []) states.set(`${t.alternative || ""}/${t.task}`, t);
  return states;
}

function rollUp(children) {
  if (children.some((s) => s === "failed")) return "failed";
  if (children.length && children.every((s) => s === "done")) return "done";
  if (children.some((s) => s === "running" || s === "done")) return "running";
  return "pending";
}

function renderTask(task, alternative, states, status) {
  const li = html("li", { "data-task": task.name });
  const { kind, body } = kindOf(task);
  const line = html("span", { class: "task" });
  const known = states.get(`${alternative || ""}/${task.name}`);
  let state = known?.state || "pending";
  let sub = null;
  if (kind === "abstract") {
    sub = html("ul");
    const childStates = body.subtasks.map((t) => {
      const r = renderTask(t, alternative, states, status);
      sub.append(r.li);
      return r.state;
    });
    state = rollUp(childStates);
  }
  line.append(html("span", {}, task.name), html("span", { class: "kind" }, kind === "abstract" ? `${body.method} (${body.order})` : kind === "concrete" ? (body.skill || `human: ${body.role}`) : `adaptable: ${body.role}`));
  if (known?.robot) line.append(html("span", { class: "who" }, known.robot));
  line.append(html("span", { class: `state ${state}` }, state));
  li.append(line);
  if (sub) li.append(sub);
  if (kind === "adaptable") li.append(renderAlternatives(task.name, states, status));
  return { li, state };
}

function renderAlternatives(taskName, states, status) {
  const box = html("div", { class: "alternatives" });
  const adaptable = (status?.adaptable || []).find((a) => a.task === taskName);
  const names = adaptable ? adaptable.alternatives : (mission?.alternatives || []).filter((a) => a.refines === taskName).map((a) => a.name);
  if (!names.length) box.append(html("div", { class: "answer" }, "no alternative yet"));
  for (const name of names) {
    const answer = adaptable?.answers.find((a) => a.alternative === name);
    const chosen = adaptable?.choice === name;
    const div = html("div", { class: `alternative${chosen ? " chosen" : ""}`, "data-alternative": name });
    div.append(html("span", { class: "alt-name" }, name));
    if (adaptable?.default === name) div.append(html("span", { class: "kind" }, " default"));
    if (chosen) div.append(" ", html("span", { class: "chosen-mark" }, "chosen"));
    if (answer) div.append(html("div", { class: "answer" }, `trigger: ${answer.outcome}${answer.reason ? ` — ${answer.reason}` : ""}`));
    const alt = (mission?.alternatives || []).find((a) => a.name === name);
    if (chosen && alt) {
      const ul = html("ul");
      ul.append(renderTask(alt.root, name, states, status).li);
      div.append(ul);
    }
    box.append(div);
  }
  if (adaptable && !adaptable.choice) box.append(html("div", { class: "answer" }, adaptable.decided ? `${adaptable.robot || "its robot"} decides…` : `to be decided by ${adaptable.robot || "its robot"}`));
  return box;
}

function drawMission(status) {
  if (!mission) return;
  const states = taskStates(status);
  const ul = html("ul");
  ul.append(renderTask(mission.root, null, states, status).li);
  $("mission").replaceChildren(ul);
}

// ---- fleet, header, log ----------------------------------------------
function drawFleet(status) {
  const body = $("fleet").querySelector("tbody");
  body.replaceChildren();
  for (const r of status?.robots || []) {
    const tr = html("tr", { "data-robot": r.robot });
    const revision = r.ready_revision === r.revision ? `${r.revision}` : `${r.revision} (holds ${r.ready_revision ?? "none"})`;
    for (const cell of [r.robot, r.role || "—", r.phase, `${Math.round(r.battery)} %`, revision, `${r.last_seen_s.toFixed(1)} s`, r.activity || r.current]) tr.append(html("td", {}, cell));
    body.append(tr);
  }
  const filter = $("log-filter");
  for (const r of status?.robots || []) {
    if (![...filter.options].some((o) => o.value === r.robot)) filter.append(html("option", { value: r.robot }, r.robot));
  }
}

function drawHeader(status, ended) {
  $("mission-name").textContent = status.mission;
  const badge = $("state");
  badge.textContent = status.state === "failed" ? "failed" : status.state;
  badge.className = `badge ${status.state}`;
  $("clock").textContent = `simulated ${status.sim_time_s.toFixed(1)} s`;
  const outcome = $("outcome");
  if (ended) {
    outcome.hidden = false;
    outcome.textContent = ended;
    outcome.className = status.state === "completed" ? "completed" : "failed";
  }
}

function appendLog(lines) {
  const list = $("log");
  const wanted = $("log-filter").value;
  const atBottom = list.scrollTop + list.clientHeight >= list.scrollHeight - 4;
  for (const line of lines) {
    logLines.push(line);
    const li = html("li", { class: line.level, "data-robot": line.robot || "" }, line.text_line);
    li.hidden = wanted !== "" && line.robot !== wanted;
    list.append(li);
  }
  while (list.children.length > 5000) list.firstChild.remove();
  if (atBottom) list.scrollTop = list.scrollHeight;
}

$("log-filter").addEventListener("change", () => {
  const wanted = $("log-filter").value;
  for (const li of $("log").children) li.hidden = wanted !== "" && li.dataset.robot !== wanted;
});

// ---- deploy and retract ----------------------------------------------
function showAnswer(answer) {
  const box = $("change-answer");
  box.hidden = false;
  box.textContent = answer.text;
  box.className = answer.ok ? "accepted" : "refused";
}

async function send(url, body) {
  const headers = token ? { Authorization: `Bearer ${token}` } : {};
  try {
    const reply = await fetch(url, { method: "POST", headers, body });
    const answer = await reply.json().catch(() => ({ ok: false, text: `the server answered ${reply.status}` }));
    showAnswer(answer);
  } catch (e) {
    showAnswer({ ok: false, text: `the run cannot be reached: ${e}` });
  }
}

$("deploy-form").addEventListener("submit", (event) => {
  event.preventDefault();
  const form = new FormData();
  const alternative = $("alternative-file").files[0];
  if (!alternative) return showAnswer({ ok: false, text: "choose the alternative's YAML file" });
  form.append("alternative", alternative, alternative.name);
  for (const plugin of $("plugin-files").files) form.append("plugin", plugin, plugin.name);
  send("/api/deploy", form);
});

$("retract-form").addEventListener("submit", (event) => {
  event.preventDefault();
  const name = $("retract-name").value;
  if (name) send(`/api/retract?name=${encodeURIComponent(name)}`);
});

function fillRetract() {
  const select = $("retract-name");
  const current = select.value;
  select.replaceChildren(...(mission?.alternatives || []).map((a) => html("option", { value: a.name }, a.name)));
  if (current) select.value = current;
}

// ---- the stream --------------------------------------------------------
async function loadMission() {
  const reply = await fetch("/api/mission");
  if (!reply.ok) return;
  const fresh = await reply.json();
  const first = mission === null;
  mission = fresh;
  if (first) drawMap(mission.map);
  fillRetract();
}

function render() {
  if (!frame) return;
  drawHeader(frame.status, frame.ended);
  drawWorld(frame.world, frame.status);
  drawMission(frame.status);
  drawFleet(frame.status);
}

let lastSeq = 0;
let pending = false;
function connect() {
  const source = new EventSource(`/api/stream?after=${lastSeq}`);
  source.onmessage = async (message) => {
    const data = JSON.parse(message.data);
    if (data.log.length) {
      lastSeq = data.log[data.log.length - 1].seq;
      appendLog(data.log);
    }
    if (!data.frame) return;
    frame = data.frame;
    if (frame.mission_rev !== missionRev && !pending) {
      pending = true;
      await loadMission().finally(() => { pending = false; });
      missionRev = frame.mission_rev;
    }
    render();
  };
  source.onerror = () => {
    $("state").textContent = "reconnecting…";
    source.close();
    setTimeout(connect, 1000);
  };
}

connect();

// The studio's page: re-derives the declaration after each edit, checks it off the
// request thread (a new edit aborts the old check), re-simulates on every gain, and
// draws the closed loop as SVG. No library: the page talks to /api/* only.
"use strict";


const $ = (id) => document.getElementById(id);
const spec = $("spec");
const inflight = {};
/// The edit the page shows: every answer about an older text is dropped.
let edits = 0;
/// Every condition's tag and statement, from /api/conditions.
let conditions = [];
/// The start last suggested for the declaration, so that a new one moves ξ(0).
let lastStart = null;

/// POSTs `body` to `path`, aborting the previous request of the same `kind`.
async function post(kind, path, body) {
  if (inflight[kind]) inflight[kind].abort();
  const controller = new AbortController();
  inflight[kind] = controller;
  const response = await fetch(path, {
    method: "POST",
    headers: { "content-type": "application/json" },
    body: JSON.stringify(body),
    signal: controller.signal,
  });
  let value = null;
  try {
    value = await response.json();
  } catch (e) {
    if (e.name === "AbortError") throw e;
    return { ok: false, value: { error: `HTTP ${response.status}` } };
  }
  return { ok: response.ok, value };
}

function debounce(f, ms) {
  let timer = null;
  return (...args) => { clearTimeout(timer); timer = setTimeout(() => f(...args), ms); };
}

/// Marks each mistake's token in the backdrop behind the editor.
function markSpans(errors) {
  const text = spec.value;
  const lines = text.split("\n");
  const offsets = [];
  let at = 0;
  for (const line of lines) { offsets.push(at); at += line.length + 1; }
  const marks = errors
    .map((e) => {
      // the column counts characters, the string's index UTF-16 units
      const line = lines[e.line - 1] ?? "";
      const before = Array.from(line).slice(0, e.column - 1).join("").length;
      const start = (offsets[e.line - 1] ?? text.length) + before;
      const rest = text.slice(start);
      const word = rest.match(/^[A-Za-z_0-9.]+/);
      return [start, start + Math.max(1, word ? word[0].length : 1)];
    })
    .sort((a, b) => a[0] - b[0]);
  const backdrop = $("backdrop");
  backdrop.textContent = "";
  let from = 0;
  for (const [start, end] of marks) {
    if (start < from) continue;
    backdrop.append(document.createTextNode(text.slice(from, start)));
    const mark = document.createElement("mark");
    mark.textContent = text.slice(start, end) || " ";
    backdrop.append(mark);
    from = end;
  }
  backdrop.append(document.createTextNode(text.slice(from) + "\n"));
  backdrop.scrollTop = spec.scrollTop;
}

function showErrors(errors) {
  const list = $("errors");
  list.textContent = "";
  for (const e of errors) {
    const item = document.createElement("li");
    item.dataset.line = e.line;
    item.dataset.column = e.column;
    item.textContent = `spec:${e.line}:${e.column}: ${e.message}`;
    list.append(item);
  }
  markSpans(errors);
}

/// Clears the closed loop of a text that no longer derives.
function clearRun(reason) {
  if (inflight.simulate) inflight.simulate.abort();
  $("final-norm").textContent = "–";
  $("plot").textContent = "";
  $("run-error").textContent = reason;
}

async function derive() {
  const edit = edits;
  let answer;
  try {
    answer = await post("derive", "/api/derive", { spec: spec.value });
  } catch (e) {
    if (e.name !== "AbortError") $("status").textContent = `derive: ${e.message}`;
    return;
  }
  if (edit !== edits) return;
  if (!answer.ok) {
    const errors = answer.value.errors ?? [{ line: 1, column: 1, message: answer.value.error }];
    showErrors(errors);
    $("law").textContent = "";
    if (inflight.check) inflight.check.abort();
    setChecks(conditions.map((c) => ({ ...c, status: "fail", message: "undecided: the declaration does not read" })));
    clearRun("the declaration does not read");
    return;
  }
  showErrors([]);
  $("law").textContent = answer.value.law;
  const start = answer.value.start;
  if (start && JSON.stringify(start) !== lastStart) {
    lastStart = JSON.stringify(start);
    start.forEach((value, i) => { document.querySelector(`[name="xi0_${i + 1}"]`).value = value; });
  }
  check(edit);
  simulate();
}

function setChecks(rows) {
  const list = $("checks");
  list.textContent = "";
  for (const row of rows) {
    const item = document.createElement("li");
    item.dataset.tag = row.tag;
    item.dataset.status = row.status;
    const tag = document.createElement("span");
    tag.className = "tag";
    tag.textContent = row.tag;
    const statement = document.createElement("span");
    statement.textContent = row.statement ?? "";
    const message = document.createElement("span");
    message.className = "message";
    const regions = (row.regions ?? []).join(", ");
    message.textContent = row.status === "running"
      ? "running…"
      : `${row.status === "pass" ? "holds" : "fails"}: ${row.message}${regions ? ` (region ${regions})` : ""}`;
    item.append(tag, statement, message);
    list.append(item);
  }
}

function running() {
  setChecks(conditions.map((c) => ({ ...c, status: "running" })));
}

async function check(edit) {
  running();
  let answer;
  try {
    answer = await post("check", "/api/check", { spec: spec.value });
  } catch (e) {
    return; // aborted by a newer edit
  }
  if (edit !== edits) return;
  if (!answer.ok) {
    const why = answer.value.error ?? "the declaration does not read";
    setChecks(conditions.map((c) => ({ ...c, status: "fail", message: `undecided: ${why}` })));
    return;
  }
  setChecks(answer.value.checks);
}

function number(name) {
  const value = document.querySelector(`[name="${name}"]`).value;
  return value === "" ? null : Number(value);
}

function gains() {
  return { k1: number("k1"), k2: number("k2"), m: Math.round(number("m")), c: number("c") };
}

/// The names of the run's inputs that do not hold a number.
function notNumbers(names) {
  return names.filter((name) => !Number.isFinite(number(name)));
}

async function simulate() {
  const missing = notNumbers(["k1", "k2", "m", "c", "xi0_1", "xi0_2", "xi0_3", "horizon"]);
  if (missing.length) {
    clearRun(`${missing.join(", ")}: not a number`);
    return;
  }
  const body = {
    spec: spec.value,
    ...gains(),
    xi0: [number("xi0_1"), number("xi0_2"), number("xi0_3")],
    horizon: number("horizon"),
    hybrid: number("threshold") || null,
  };
  let answer;
  try {
    answer = await post("simulate", "/api/simulate", body);
  } catch (e) {
    return;
  }
  if (!answer.ok) {
    $("run-error").textContent = answer.value.error ?? (answer.value.errors ?? []).map((e) => e.message).join("; ");
    $("final-norm").textContent = "–";
    $("plot").textContent = "";
    return;
  }
  const run = answer.value;
  $("run-error").textContent = run.stopped ? `stopped: ${run.stopped}` : "";
  // a plain number, every digit (NaN where the run ends in no number)
  $("final-norm").textContent = run.final_norm === null ? "NaN" : String(run.final_norm);
  draw(run);
  linearize();
}

async function linearize(want) {
  let answer;
  try {
    answer = await post(want ? "tune" : "linearize", "/api/linearize", { ...gains(), ...(want ?? {}) });
  } catch (e) {
    return;
  }
  if (!answer.ok) { $("omega0").textContent = "–"; $("zeta").textContent = answer.value.error; return; }
  $("omega0").textContent = answer.value.omega0.toFixed(4);
  $("zeta").textContent = answer.value.zeta.toFixed(4);
  const tuned = answer.value.gains;
  if (tuned) {
    for (const name of ["k1", "k2", "c"]) document.querySelector(`[name="${name}"]`).value = tuned[name].toPrecision(6);
    simulate();
  }
}

const SVG = "http://www.w3.org/2000/svg";
function element(name, attributes, text) {
  const node = document.createElementNS(SVG, name);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, value);
  if (text !== undefined) node.textContent = text;
  return node;
}

/// One panel: the `series` (arrays over `t`) in [top, top + height), a log scale if asked.
function panel(svg, t, series, top, height, title, log) {
  const width = 600, left = 50, right = 10;
  const value = (v) => (log ? Math.log10(Math.max(v, 1e-300)) : v);
  const all = series.flatMap((s) => s.values.map(value)).filter(Number.isFinite);
  let lo = Math.min(...all), hi = Math.max(...all);
  if (!(hi > lo)) { lo -= 1; hi += 1; }
  const t0 = t[0], t1 = t[t.length - 1] || 1;
  const x = (v) => left + ((v - t0) / (t1 - t0 || 1)) * (width - left - right);
  const y = (v) => top + height - ((value(v) - lo) / (hi - lo)) * height;
  svg.append(element("rect", { x: left, y: top, width: width - left - right, height, fill: "none", stroke: "#ccc" }));
  svg.append(element("text", { x: left + 4, y: top + 12, "font-size": 11 }, title));
  svg.append(element("text", { x: 2, y: top + 10, "font-size": 9 }, log ? `1e${hi.toFixed(0)}` : hi.toPrecision(3)));
  svg.append(element("text", { x: 2, y: top + height, "font-size": 9 }, log ? `1e${lo.toFixed(0)}` : lo.toPrecision(3)));
  for (const s of series) {
    const points = t.map((ti, i) => `${x(ti).toFixed(1)},${y(s.values[i]).toFixed(1)}`).join(" ");
    svg.append(element("polyline", { points, fill: "none", stroke: s.color, "stroke-width": 1.2 }));
  }
}

function draw(run) {
  const svg = element("svg", { viewBox: "0 0 600 420", role: "img" });
  const colors = ["#1f77b4", "#d62728", "#2ca02c"];
  const xi = [0, 1, 2].map((i) => ({ values: run.xi.map((row) => row[i]), color: colors[i] }));
  const u = [0, 1].map((i) => ({ values: run.u.map((row) => row[i]), color: colors[i] }));
  panel(svg, run.t, xi, 10, 120, "ξ1, ξ2, ξ3", false);
  panel(svg, run.t, u, 145, 120, "u1, u2", false);
  panel(svg, run.t, [{ values: run.norm, color: "#444" }], 280, 120, "‖x‖ (log)", true);
  svg.append(element("text", { x: 300, y: 415, "font-size": 10 }, `t [s], 0 … ${run.t[run.t.length - 1]}`));
  $("plot").replaceChildren(svg);
}

async function exportAs(kind) {
  let answer;
  try {
    answer = await post("export", "/api/export", { spec: spec.value, kind });
  } catch (e) {
    return;
  }
  if (!answer.ok) { $("exported").textContent = answer.value.error ?? "the declaration does not read"; return; }
  $("exported").textContent = answer.value.files.map((f) => `// ${f.name}\n${f.text}`).join("\n");
  for (const file of answer.value.files) {
    const link = document.createElement("a");
    link.href = URL.createObjectURL(new Blob([file.text], { type: "text/plain" }));
    link.download = file.name;
    link.textContent = `download ${file.name}`;
    $("exported").prepend(link, document.createTextNode("\n"));
  }
}

const deriveSoon = debounce(derive, 120);
spec.addEventListener("input", () => {
  // answers about the text before this edit are stale from now on
  edits += 1;
  if (inflight.check) inflight.check.abort();
  running();
  deriveSoon();
});
spec.addEventListener("scroll", () => { $("backdrop").scrollTop = spec.scrollTop; });
// no debounce: a newer run aborts the one in flight
$("run").addEventListener("input", () => simulate());
$("run").addEventListener("change", () => simulate());
$("tune").addEventListener("submit", (event) => {
  event.preventDefault();
  linearize({ omega0: number("want_omega0"), zeta: number("want_zeta") });
});
for (const button of document.querySelectorAll("#export button")) {
  button.addEventListener("click", () => exportAs(button.dataset.kind));
}
// the conditions' tags, and the declaration the editor opens with (System A)
Promise.all([
  fetch("/api/conditions").then((r) => r.json()).then((value) => { conditions = value.conditions; }),
  fetch("/assets/example.polar").then((r) => r.text()).then((text) => { spec.value = text; }),
])
  .catch(() => {})
  .finally(() => { running(); derive(); });

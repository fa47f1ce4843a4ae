#!/usr/bin/env node
// The hostile HTTP cases against a live `midas serve`, over raw sockets, as a table: case,
// expected, got. Starts `build/src/cli/midas serve examples/sam --port 0 --speed 10` (or
// MIDAS_SERVE, a command line), or uses MIDAS_URL when set. Exit status 1 when a case fails.
//   node tests/web/hostile.mjs
import net from "node:net";
import { spawn } from "node:child_process";
import { once } from "node:events";
import { randomBytes } from "node:crypto";

const build = process.env.MIDAS_BUILD_DIR || "build";
let server = null;
let url = process.env.MIDAS_URL;

async function startServer(extra = []) {
  const command = process.env.MIDAS_SERVE ? process.env.MIDAS_SERVE.split(" ")
    : [`${build}/src/cli/midas`, "serve", "examples/sam", "--speed", "10"];
  const child = spawn(command[0], [...command.slice(1), ...extra], { stdio: ["ignore", "pipe", "pipe"] });
  let out = "";
  child.stdout.on("data", (d) => { out += d; });
  child.stderr.on("data", (d) => { out += d; });
  const exited = once(child, "exit");
  for (let i = 0; i < 300; ++i) {
    const m = out.match(/midas serve: (http\S+)/);
    if (m) return { child, url: m[1], output: () => out, exited };
    if (child.exitCode !== null) return { child, url: null, output: () => out, exited };
    await new Promise((r) => setTimeout(r, 50));
  }
  child.kill();
  throw new Error("the server did not start: " + out);
}

function connectRaw(port) {
  return new Promise((resolve, reject) => {
    const s = net.connect({ host: "127.0.0.1", port }, () => resolve(s));
    s.on("error", reject);
  });
}

// Sends `bytes` and reads one answer (status line, headers, Content-Length body), or what came
// before the connection closed or `timeout` ms passed. Returns { status, body, ms, text }.
async function raw(port, bytes, timeout = 10000) {
  const s = await connectRaw(port);
  const t0 = performance.now();
  return new Promise((resolve) => {
    let buf = Buffer.alloc(0);
    const done = () => {
      clearTimeout(timer);
      s.destroy();
      const text = buf.toString("latin1");
      const m = text.match(/^HTTP\/1\.1 (\d{3})/);
      const end = text.indexOf("\r\n\r\n");
      resolve({ status: m ? Number(m[1]) : 0, body: end >= 0 ? text.slice(end + 4) : "", text,
        ms: performance.now() - t0 });
    };
    const timer = setTimeout(done, timeout);
    s.on("data", (d) => {
      buf = Buffer.concat([buf, d]);
      const text = buf.toString("latin1");
      const end = text.indexOf("\r\n\r\n");
      if (end < 0) return;
      if (/^HTTP\/1\.1 101/.test(text)) return done();
      const cl = text.slice(0, end).match(/\r\ncontent-length: (\d+)/i);
      if (text.length >= end + 4 + (cl ? Number(cl[1]) : 0)) done();
    });
    s.on("close", done);
    s.on("error", done);
    s.write(bytes);
  });
}

const rows = [];
function row(name, expected, got, ok) {
  rows.push({ name, expected, got: String(got), ok });
}

function req(method, path, host, headers = {}, body = "") {
  let text = `${method} ${path} HTTP/1.1\r\nHost: ${host}\r\n`;
  for (const [k, v] of Object.entries(headers)) text += `${k}: ${v}\r\n`;
  return text + "\r\n" + body;
}

function upgrade(host, origin) {
  return req("GET", "/api/live", host, {
    Upgrade: "websocket", Connection: "Upgrade", "Sec-WebSocket-Version": "13",
    "Sec-WebSocket-Key": randomBytes(16).toString("base64"), ...(origin ? { Origin: origin } : {}) });
}

const GOAL = JSON.stringify({ goal: "bring migralgine to the person" });
const json = { "Content-Type": "application/json", "Content-Length": String(Buffer.byteLength(GOAL)) };

async function waitIdle(port, host) {
  for (let i = 0; i < 600; ++i) {
    const r = await raw(port, req("GET", "/api/status", host));
    const phase = JSON.parse(r.body || "{}").phase;
    if (phase === "idle" || phase === "finished") return;
    await raw(port, req("POST", "/api/stop", host));
    await new Promise((res) => setTimeout(res, 100));
  }
}

async function startMission(port, host) {
  await waitIdle(port, host);
  const r = await raw(port, req("POST", "/api/missions", host, json, GOAL), 30000);
  return r.status;
}

async function main() {
  if (!url) {
    server = await startServer(["--port", "0"]);
    url = server.url;
    if (!url) throw new Error("the server did not start: " + server.output());
  }
  const port = Number(new URL(url).port);
  const host = `127.0.0.1:${port}`;

  // --- Who may talk to the robot.
  for (const [name, h, want] of [["Host 127.evil.example (DNS rebinding)", "127.evil.example", 403],
    [`Host 127.evil.example:${port}`, `127.evil.example:${port}`, 403],
    [`Host evil.example:${port}`, `evil.example:${port}`, 403],
    ["Host localhost (no port)", "localhost", 403],
    [`Host localhost:${port}`, `localhost:${port}`, 200],
    [`Host [::1]:${port}`, `[::1]:${port}`, 200]]) {
    const r = await raw(port, req("GET", "/api/status", h));
    row(name, want, r.status, r.status === want);
  }
  {
    const r = await raw(port, req("POST", "/api/missions", host, { ...json, Origin: "http://evil.example" }, GOAL));
    row("goal from another site's page (Origin)", 403, r.status, r.status === 403);
    const n = await raw(port, req("POST", "/api/missions", host, { ...json, Origin: "null" }, GOAL));
    row("goal from Origin: null", 403, n.status, n.status === 403);
    const f = await raw(port, req("POST", "/api/missions", host,
      { "Content-Type": "application/x-www-form-urlencoded", "Content-Length": "10" }, "goal=x%20y"));
    row("goal as an HTML form post", 415, f.status, f.status === 415);
    const s = await raw(port, req("POST", "/api/stop", host, { Origin: "http://evil.example" }));
    row("stop from another site's page", 403, s.status, s.status === 403);
    const o = await raw(port, req("POST", "/api/stop", host, { Origin: `http://${host}` }));
    row("stop from the page's own origin", 200, o.status, o.status === 200);
    const w = await raw(port, upgrade(host, "http://evil.example"));
    row("live view socket from another site's page", 403, w.status, w.status === 403);
    const v = await raw(port, upgrade(host, `http://${host}`));
    row("live view socket from the own page", 101, v.status, v.status === 101);
  }

  // --- Bad requests.
  for (const [name, bytes, want] of [
    ["path traversal /../../etc/passwd", req("GET", "/../../etc/passwd", host), 404],
    ["path traversal %2e%2e", req("GET", "/%2e%2e/%2e%2e/etc/passwd", host), 404],
    ["body over 16 KiB", req("POST", "/api/missions", host,
      { "Content-Type": "application/json", "Content-Length": "99999999" }), 413],
    ["malformed JSON", req("POST", "/api/missions", host,
      { "Content-Type": "application/json", "Content-Length": "8" }, '{"goal":'), 400],
    ["header over 8 KiB", req("GET", "/", host, { "X-Big": "x".repeat(20000) }), 431],
    ["garbage request line", "GARBAGE\r\n\r\n", 400],
    ["method DELETE", req("DELETE", "/api/missions", host), 405],
    ["DELETE a queued request from another site's page", req("DELETE", "/api/queue/1", host,
      { Origin: "http://evil.example" }), 403],
    ["DELETE a request of no number", req("DELETE", "/api/queue/..%2f..%2fetc", host), 400],
    ["DELETE a request that waits nowhere", req("DELETE", "/api/queue/999999999", host), 404],
    ["PUT on the queue", req("PUT", "/api/queue/1", host), 405],
    ["live view without upgrade", req("GET", "/api/live", host), 426]]) {
    const r = await raw(port, bytes);
    row(name, want, r.status, r.status === want);
  }

  // --- The emergency stop under load. "got": status and milliseconds to the answer.
  const stopCase = async (name, bytes) => {
    const started = await startMission(port, host);
    const r = await raw(port, bytes, 10000);
    const data = JSON.parse(r.body || "{}");
    row(name, "200 stopped:true, < 100 ms", `${r.status} stopped:${data.stopped} ${r.ms.toFixed(1)} ms`,
      started === 202 && r.status === 200 && data.stopped === true && r.ms < 100);
  };
  await stopCase("stop, no body, no Content-Length (curl -X POST)", req("POST", "/api/stop", host));
  await stopCase("stop, Content-Length: 100, body never sent",
    req("POST", "/api/stop", host, { "Content-Length": "100" }));
  const hold = [];
  for (let i = 0; i < 16; ++i) hold.push(await connectRaw(port));
  await stopCase("stop with 16 idle connections open", req("POST", "/api/stop", host));
  for (let i = 0; i < 300; ++i) hold.push(await connectRaw(port));
  for (let i = 0; i < 100; ++i) {
    const s = await connectRaw(port);
    s.write(`GET /api/status HTTP/1.1\r\nHost: ${host}\r\nX-Slow: a`);
    hold.push(s);
  }
  await stopCase("stop with 416 idle and trickling connections", req("POST", "/api/stop", host));
  const views = [];
  for (let i = 0; i < 64; ++i) {
    const s = await connectRaw(port);
    s.write(upgrade(host, `http://${host}`));
    views.push(s);
  }
  await new Promise((r) => setTimeout(r, 300));
  const extra = await raw(port, upgrade(host, `http://${host}`));
  row("65th live view", 503, extra.status, extra.status === 503);
  await stopCase("stop with 64 live views and 416 idle connections", req("POST", "/api/stop", host));
  for (const s of [...hold, ...views]) s.destroy();

  // --- A second server on the same port.
  if (server) {
    const second = await startServer(["--port", String(port)]);
    const [code] = await second.exited;
    const said = second.output().trim().split("\n").pop();
    row("second midas serve on the same port", "exit != 0, 'in use'", `exit ${code}: ${said}`,
      code !== 0 && /in use/.test(said));
    const r = await raw(port, req("GET", "/api/status", host));
    row("the first still answers", 200, r.status, r.status === 200);
  }

  const width = (k) => Math.max(k.length, ...rows.map((r) => String(r[k]).length));
  const [wn, we, wg] = [width("name"), width("expected"), width("got")];
  const line = (a, b, c, d) => `| ${a.padEnd(wn)} | ${b.padEnd(we)} | ${c.padEnd(wg)} | ${d} |`;
  console.log(line("case", "expected", "got", "ok"));
  console.log(`|${"-".repeat(wn + 2)}|${"-".repeat(we + 2)}|${"-".repeat(wg + 2)}|----|`);
  for (const r of rows) console.log(line(r.name, String(r.expected), r.got, r.ok ? "yes" : "NO"));
  const failed = rows.filter((r) => !r.ok).length;
  console.log(`${rows.length - failed} of ${rows.length} cases as expected`);
  return failed ? 1 : 0;
}

let code = 1;
try {
  code = await main();
} catch (e) {
  console.error("hostile: " + (e.stack || e));
} finally {
  if (server) server.child.kill("SIGTERM");
}
process.exit(code);

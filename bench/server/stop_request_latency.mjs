#!/usr/bin/env node
// The emergency stop's latency from the request (POST /api/stop on a new connection, as curl
// sends it) to the base's halt (the scenario's PlanFailed entered, as a live view receives it),
// with 0, 6 and 20 other live views (the page's WebSockets) open, and with the server's
// connections held by idle and trickling sockets. No browser: the views are raw WebSockets that
// read and drop what they get. Prints a table; the target is under 100 ms in every row.
//   node bench/server/stop_request_latency.mjs [RUNS]   (from the source tree, after a build)
// Starts `build/src/cli/midas serve examples/sam --port 0 --speed 10` (MIDAS_SERVE: another
// command line).
import net from "node:net";
import { spawn } from "node:child_process";
import { randomBytes } from "node:crypto";

const runs = Number(process.argv[2] || 10);
const build = process.env.MIDAS_BUILD_DIR || "build";
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function startServer() {
  const command = process.env.MIDAS_SERVE ? process.env.MIDAS_SERVE.split(" ")
    : [`${build}/src/cli/midas`, "serve", "examples/sam", "--port", "0", "--speed", "10"];
  const child = spawn(command[0], command.slice(1), { stdio: ["ignore", "pipe", "pipe"] });
  let out = "";
  child.stdout.on("data", (d) => { out += d; });
  child.stderr.on("data", (d) => { out += d; });
  for (let i = 0; i < 300; ++i) {
    const m = out.match(/midas serve: (http\S+)/);
    if (m) return { child, port: Number(new URL(m[1]).port) };
    if (child.exitCode !== null) break;
    await sleep(50);
  }
  child.kill();
  throw new Error("the server did not start: " + out);
}

function connect(port) {
  return new Promise((resolve, reject) => {
    const s = net.connect({ host: "127.0.0.1", port }, () => resolve(s));
    s.setNoDelay(true);
    s.on("error", reject);
  });
}

// A live view: the upgrade, then the server's text frames (unmasked) to `onMessage`.
async function openView(port, onMessage = () => {}) {
  const s = await connect(port);
  s.write(`GET /api/live HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n` +
    `Sec-WebSocket-Version: 13\r\nSec-WebSocket-Key: ${randomBytes(16).toString("base64")}\r\n\r\n`);
  let buf = Buffer.alloc(0);
  let upgraded = false;
  let parts = [];
  await new Promise((resolve, reject) => {
    s.on("data", (d) => {
      buf = Buffer.concat([buf, d]);
      if (!upgraded) {
        const end = buf.indexOf("\r\n\r\n");
        if (end < 0) return;
        if (!/^HTTP\/1\.1 101/.test(buf.toString("latin1", 0, 12))) return reject(new Error("no upgrade"));
        upgraded = true;
        buf = buf.subarray(end + 4);
        resolve();
      }
      for (;;) {
        if (buf.length < 2) return;
        let len = buf[1] & 0x7f, at = 2;
        if (len === 126) { if (buf.length < 4) return; len = buf.readUInt16BE(2); at = 4; }
        else if (len === 127) { if (buf.length < 10) return; len = Number(buf.readBigUInt64BE(2)); at = 10; }
        if (buf.length < at + len) return;
        const opcode = buf[0] & 0x0f, fin = (buf[0] & 0x80) !== 0;
        const payload = buf.subarray(at, at + len);
        buf = buf.subarray(at + len);
        // The server's pings find views that vanished: a view answers them (a client's frame
        // is masked).
        if (opcode === 9) {
          const mask = randomBytes(4);
          const masked = Buffer.from(payload.map((b, i) => b ^ mask[i % 4]));
          s.write(Buffer.concat([Buffer.from([0x8a, 0x80 | masked.length]), mask, masked]));
        }
        // A long text comes in fragments (opcode 1, then 0s, the last with FIN).
        if (opcode === 1 || opcode === 0) {
          parts.push(Buffer.from(payload));
          if (fin) {
            const text = Buffer.concat(parts).toString("utf8");
            parts = [];
            onMessage(JSON.parse(text));
          }
        }
      }
    });
  });
  return s;
}

// One request on a new connection; resolves with the answer's status when it arrives.
async function request(port, method, path, body = "") {
  const s = await connect(port);
  const headers = body ? `Content-Type: application/json\r\nContent-Length: ${Buffer.byteLength(body)}\r\n` : "";
  return new Promise((resolve) => {
    let text = "";
    s.on("data", (d) => {
      text += d;
      const end = text.indexOf("\r\n\r\n");
      const cl = text.match(/content-length: (\d+)/i);
      if (end >= 0 && cl && text.length >= end + 4 + Number(cl[1])) {
        s.destroy();
        resolve({ status: Number(text.slice(9, 12)), body: text.slice(end + 4) });
      }
    });
    s.write(`${method} ${path} HTTP/1.1\r\nHost: 127.0.0.1:${s.remotePort}\r\n${headers}\r\n${body}`);
  });
}

async function main() {
  const server = await startServer();
  const { port } = server;
  let waiter = null;  // (message) => void, for the observer's next wanted message
  const observer = await openView(port, (m) => { if (waiter) waiter(m, performance.now()); });
  const next = (pred) => new Promise((resolve) => {
    waiter = (m, t) => { if (pred(m)) { waiter = null; resolve(t); } };
  });
  const views = [];
  const held = [];
  const rows = [];
  const GOAL = JSON.stringify({ goal: "bring migralgine to the person" });
  // `queued`: requests given while the robot drives, just before the stop (the queue of issue
  // 19.3; alternately one to take on the same trip, weighed at the next action's start, and one
  // that waits); cancelled after the run, as the stop leaves them held.
  const measure = async (label, queued = 0) => {
    const ack = [], halt = [];
    for (let k = 0; k < runs; ++k) {
      const driving = next((m) => m.type === "state" && m.data.state.startsWith("move-mobile-base"));
      const r = await request(port, "POST", "/api/missions", GOAL);
      if (r.status !== 202) throw new Error("goal refused: " + r.status + " " + r.body);
      await driving;
      for (let i = 0; i < queued; ++i) {
        const goal = JSON.stringify({ goal: i % 2 ? "bring book to the person" : "put glass on table" });
        const q = await request(port, "POST", "/api/missions", goal);
        if (q.status !== 202) throw new Error("request not queued: " + q.status + " " + q.body);
      }
      await sleep(100);  // into the drive
      const halted = next((m) => m.type === "state" && m.data.state === "PlanFailed");
      const t0 = performance.now();
      const answer = await request(port, "POST", "/api/stop");
      const t1 = performance.now();
      if (answer.status !== 200) throw new Error("stop answered " + answer.status);
      const t2 = await halted;
      // The run has ended before the next one starts.
      for (let i = 0; i < 600; ++i) {
        const st = JSON.parse((await request(port, "GET", "/api/status")).body);
        if (st.phase === "finished") break;
        await sleep(20);
      }
      const waiting = JSON.parse((await request(port, "GET", "/api/queue")).body).requests;
      for (const w of waiting) await request(port, "DELETE", "/api/queue/" + w.id);
      ack.push(t1 - t0);
      halt.push(t2 - t0);
    }
    const stat = (v) => { v.sort((a, b) => a - b); return { median: v[Math.floor(v.length / 2)], max: v[v.length - 1] }; };
    rows.push({ label, ack: stat(ack), halt: stat(halt) });
    console.error(`${label}: answer ${ack.map((x) => x.toFixed(1)).join(" ")}; halt ${halt.map((x) => x.toFixed(1)).join(" ")} ms`);
  };
  const openViews = async (n) => { while (views.length < n) views.push(await openView(port)); };
  const hold = async (idle, trickling) => {
    for (let i = 0; i < idle + trickling; ++i) {
      const s = await connect(port);
      if (i >= idle) s.write(`GET /api/status HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nX-Slow: a`);
      held.push(s);
    }
  };
  try {
    await measure("0 other views");
    await measure("0 other views, 8 requests waiting", 8);
    await openViews(6);
    await measure("6 other views");
    await openViews(20);
    await measure("20 other views");
    await hold(16, 0);
    await measure("20 views + 16 idle connections");
    await hold(300, 100);
    await measure("20 views + 316 idle + 100 trickling connections");
  } finally {
    for (const s of [observer, ...views, ...held]) s.destroy();
    server.child.kill("SIGTERM");
  }
  console.log(`POST /api/stop to its answer and to the base's halt (PlanFailed on a live view), median (max) ms, ${runs} runs per row`);
  console.log("| views and connections | answer | halt | halt < 100 ms |");
  console.log("|---|---|---|---|");
  const f = (x) => `${x.median.toFixed(1)} (${x.max.toFixed(1)})`;
  for (const r of rows) console.log(`| ${r.label} | ${f(r.ack)} | ${f(r.halt)} | ${r.halt.max < 100 ? "yes" : "NO"} |`);
}

await main();

#!/usr/bin/env node
// The emergency stop's latency from the Escape key press in a page, with 0, 6 and 20 other tabs
// of the page open, and with the server's connections held by idle and trickling sockets. Three
// times, as the page shows them: "sent" (the server has the stop: its answer on the socket or to
// the POST), "halted" (the scenario's PlanFailed entered: the executor has taken the stop and
// the base stands) and "report" (the run's report "stopped" shown). Prints a table; the target
// is under 100 ms in every row.
//   node bench/server/stop_latency.mjs [RUNS]      (from the source tree, after a build)
// Starts `build/src/cli/midas serve examples/sam --port 0 --speed 10` (MIDAS_SERVE: another
// command line, e.g. "build/tests/server/serve_double 0 5"). Needs tests/web's playwright-core
// and Debian's chromium, as the browser tests do.
import { createRequire } from "node:module";
import { spawn } from "node:child_process";
import net from "node:net";
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";

const require = createRequire(resolve("tests/web/package.json"));
const { chromium } = require("playwright-core");
const runs = Number(process.argv[2] || 5);
const build = process.env.MIDAS_BUILD_DIR || "build";

async function startServer() {
  const command = process.env.MIDAS_SERVE ? process.env.MIDAS_SERVE.split(" ")
    : [`${build}/src/cli/midas`, "serve", "examples/sam", "--port", "0", "--speed", "10"];
  const child = spawn(command[0], command.slice(1), { stdio: ["ignore", "pipe", "pipe"] });
  let out = "";
  child.stdout.on("data", (d) => { out += d; });
  child.stderr.on("data", (d) => { out += d; });
  for (let i = 0; i < 300; ++i) {
    const m = out.match(/midas serve: (http\S+)/);
    if (m) return { child, url: m[1] };
    if (child.exitCode !== null) break;
    await new Promise((r) => setTimeout(r, 50));
  }
  child.kill();
  throw new Error("the server did not start: " + out);
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function main() {
  const server = await startServer();
  const port = Number(new URL(server.url).port);
  const profile = mkdtempSync(join(tmpdir(), "midas-bench-"));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium", headless: true,
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking"],
  });
  const rows = [];
  const tabs = [];
  const held = [];
  try {
    const page = context.pages()[0] || await context.newPage();
    await page.goto(server.url);
    await page.waitForSelector("body[data-ready=true]");
    const openTabs = async (n) => {
      while (tabs.length < n) {
        const t = await context.newPage();
        await t.goto(server.url);
        await t.waitForSelector("body[data-ready=true]");
        tabs.push(t);
      }
    };
    const hold = async (idle, trickling) => {
      for (let i = 0; i < idle + trickling; ++i) {
        const s = net.connect({ host: "127.0.0.1", port });
        await new Promise((r) => s.on("connect", r));
        if (i >= idle) s.write(`GET /api/status HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nX-Slow: a`);
        held.push(s);
      }
    };
    const measure = async (label) => {
      const ms = {};
      for (let k = 0; k < runs; ++k) {
        await page.bringToFront();
        await page.waitForFunction(() => ["idle", "finished"].includes(document.body.dataset.phase), null, { timeout: 60000 });
        const r = await page.evaluate(async () => (await fetch("/api/missions", { method: "POST",
          headers: { "Content-Type": "application/json" }, body: JSON.stringify({ goal: "bring migralgine to the person" }) })).status);
        if (r !== 202) throw new Error("the goal was refused: " + r);
        await page.waitForFunction(() => document.querySelector('#automaton g.state.current[data-state^="move-mobile-base"]'),
          null, { timeout: 120000, polling: 20 });
        // In the page: the key press's time, and the time the report "stopped" is shown.
        await page.evaluate(() => {
          const t = window.__stop = { pressed: 0, sent: 0, halted: 0, report: 0 };
          // The last run's answer and outcome are not this one's.
          document.getElementById("stop-status").dataset.state = "";
          document.body.dataset.outcome = "";
          document.addEventListener("keydown", (e) => { if (e.key === "Escape") t.pressed = performance.now(); },
            { capture: true, once: true });
          new MutationObserver(() => {
            const now = performance.now();
            if (!t.sent && document.querySelector('#stop-status[data-state="sent"]')) t.sent = now;
            if (!t.halted && document.querySelector('#automaton g.state.current[data-state="PlanFailed"]')) t.halted = now;
            if (!t.report && document.body.dataset.outcome === "stopped") t.report = now;
          }).observe(document.body, { attributes: true, childList: true, subtree: true, characterData: true });
        });
        await page.keyboard.press("Escape");
        await page.waitForFunction(() => window.__stop.sent && window.__stop.halted && window.__stop.report, null,
          { timeout: 30000, polling: 20 });
        const t = await page.evaluate(() => window.__stop);
        for (const k of ["sent", "halted", "report"]) ms[k] = [...(ms[k] || []), t[k] - t.pressed];
        await sleep(200);
      }
      const row = { label };
      for (const k of ["sent", "halted", "report"]) {
        const v = ms[k].sort((a, b) => a - b);
        row[k] = { median: v[Math.floor(v.length / 2)], max: v[v.length - 1] };
      }
      rows.push(row);
      console.error(`${label}: sent ${ms.sent.map((x) => x.toFixed(0)).join(" ")}; halted ` +
        `${ms.halted.map((x) => x.toFixed(0)).join(" ")}; report ${ms.report.map((x) => x.toFixed(0)).join(" ")} ms`);
    };
    // A row that does not complete (a run not stopped within 30 s) is reported as such.
    const row = async (label, before) => {
      try {
        await before();
        await measure(label);
      } catch (e) {
        console.error(`${label}: ${e.message.split("\n")[0]}`);
        rows.push({ label, failed: e.message.split("\n")[0] });
      }
    };
    await row("0 other tabs", async () => {});
    await row("6 other tabs", () => openTabs(6));
    await row("20 other tabs", () => openTabs(20));
    await row("20 tabs + 16 idle connections", () => hold(16, 0));
    await row("20 tabs + 316 idle + 100 trickling connections", () => hold(300, 100));
  } finally {
    for (const s of held) s.destroy();
    await context.close();
    rmSync(profile, { recursive: true, force: true });
    server.child.kill("SIGTERM");
  }
  console.log(`Escape to: the stop sent / the base halted (PlanFailed) / the report shown, median (max) ms, ${runs} runs per row`);
  console.log("| views and connections | sent | halted | report | halted < 100 ms |");
  console.log("|---|---|---|---|---|");
  const f = (x) => `${x.median.toFixed(1)} (${x.max.toFixed(1)})`;
  for (const r of rows) {
    if (r.failed) {
      console.log(`| ${r.label} | - | - | - | NO (${r.failed}) |`);
      continue;
    }
    console.log(`| ${r.label} | ${f(r.sent)} | ${f(r.halted)} | ${f(r.report)} | ${r.halted.max < 100 ? "yes" : "NO"} |`);
  }
}

await main();

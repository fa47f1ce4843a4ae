// Debian's chromium, headless, with a fresh profile, driven by playwright-core; screenshots go
// to $MIDAS_ARTIFACTS (build/web-artifacts/ by default, see ./run).
import { chromium } from "playwright-core";
import { mkdtempSync, mkdirSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";

export const url = process.env.MIDAS_URL;
export const artifacts = process.env.MIDAS_ARTIFACTS || "build/web-artifacts";
if (!url) throw new Error("MIDAS_URL is not set: run the browser tests with tests/web/run");

// A fresh browser with the page at `at` (the run script's server by default); more tabs of the
// same browser (one connection pool per host, as for the person) with `b.newTab()`.
export async function openPage(at = url) {
  const profile = mkdtempSync(join(tmpdir(), "midas-chromium-"));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    viewport: { width: 1280, height: 1000 },
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
      "--disable-background-networking", "--disable-component-update", "--disable-sync"],
  });
  const page = context.pages()[0] || await context.newPage();
  const problems = [];
  page.on("pageerror", (e) => problems.push(String(e)));
  page.on("console", (m) => { if (m.type() === "error") problems.push(m.text()); });
  await page.goto(at);
  await page.waitForSelector("body[data-ready=true]");
  return {
    page,
    problems,
    async newTab() {
      const tab = await context.newPage();
      tab.on("pageerror", (e) => problems.push(String(e)));
      await tab.goto(at);
      await tab.waitForSelector("body[data-ready=true]");
      return tab;
    },
    async shot(name) {
      mkdirSync(artifacts, { recursive: true });
      await page.screenshot({ path: join(artifacts, name + ".png"), fullPage: true });
    },
    async close() {
      await context.close();
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

// Waits until no mission runs, so that each test starts its own.
export async function idle(page) {
  await page.waitForFunction(() => document.body.dataset.phase === "idle" || document.body.dataset.phase === "finished",
    null, { timeout: 60000 });
}

// Presses Tab until the focused element matches `selector`; fails after `limit` presses.
export async function tabTo(page, selector, limit = 40) {
  for (let i = 0; i < limit; ++i) {
    if (await page.evaluate((s) => document.activeElement && document.activeElement.matches(s), selector)) return;
    await page.keyboard.press("Tab");
  }
  throw new Error(`Tab never reached ${selector}`);
}

// A server of the test's own (the run script's is shared by the other tests), on `port` (0: any
// free one) and `speed` times faster than real time: the same program as ./run starts, with
// `extra` arguments (the real server's: `--fault ...`). Returns { url, port, kill(signal) }.
export async function startServer(port = 0, speed = process.env.MIDAS_WEB_SPEED || "10", extra = []) {
  const { spawn } = await import("node:child_process");
  const build = process.env.MIDAS_BUILD_DIR || "build";
  const [cmd, args] = process.env.MIDAS_WEB_SERVER === "double"
    ? [`${build}/tests/server/serve_double`, [String(port), String(speed)]]
    : [`${build}/src/cli/midas`, ["serve", "examples/sam", "--port", String(port), "--speed", String(speed), ...extra]];
  const child = spawn(cmd, args, { stdio: ["ignore", "pipe", "pipe"] });
  let out = "";
  child.stdout.on("data", (d) => { out += d; });
  child.stderr.on("data", (d) => { out += d; });
  for (let i = 0; i < 300; ++i) {
    const m = out.match(/midas serve: (http\S+)/);
    if (m) {
      const at = new URL(m[1]);
      return {
        url: m[1], port: Number(at.port),
        async kill(signal = "SIGKILL") {
          if (child.exitCode !== null || child.signalCode !== null) return;
          const gone = new Promise((r) => child.once("exit", r));
          child.kill(signal);
          await gone;
        },
      };
    }
    if (child.exitCode !== null) break;
    await new Promise((r) => setTimeout(r, 50));
  }
  child.kill("SIGKILL");
  throw new Error("the test's server did not start: " + out);
}

// Debian's chromium, headless, with a fresh profile, driven by playwright-core; screenshots go
// to $MIDAS_ARTIFACTS (build/web-artifacts/ by default, see ./run).
import { chromium } from "playwright-core";
import { mkdtempSync, mkdirSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";

export const url = process.env.MIDAS_URL;
export const artifacts = process.env.MIDAS_ARTIFACTS || "build/web-artifacts";
if (!url) throw new Error("MIDAS_URL is not set: run the browser tests with tests/web/run");

export async function openPage() {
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
  await page.goto(url);
  await page.waitForSelector("body[data-ready=true]");
  return {
    page,
    problems,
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

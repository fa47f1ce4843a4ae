// Many tabs of the page in one browser: each tab's live view is a WebSocket, which holds none of
// the browser's six HTTP connections per host, so a seventh tab loads and Escape in any tab
// stops the robot. (With an event stream per tab, six tabs held all six connections: the stop
// never left the browser, and a seventh tab never loaded.) On a slow server of its own, so that
// the robot is still driving when the last tab has caught up.
import { test } from "node:test";
import assert from "node:assert/strict";
import { openPage, startServer } from "./browser.mjs";

const GOAL = "bring migralgine to the person";
const TABS = Number(process.env.MIDAS_WEB_TABS || 8);

test(`${TABS} tabs open: every one loads and follows, Escape in the last stops the robot`, async () => {
  const server = await startServer(0, 2);
  const b = await openPage(server.url);
  try {
    const tabs = [b.page];
    for (let i = 1; i < TABS; ++i) tabs.push(await b.newTab());
    for (const t of tabs) assert.equal(await t.evaluate(() => document.body.dataset.connection), "up");
    const r = await b.page.evaluate(async (goal) => (await fetch("/api/missions", { method: "POST",
      headers: { "Content-Type": "application/json" }, body: JSON.stringify({ goal }) })).status, GOAL);
    assert.equal(r, 202);
    // Every tab sees the drive begin (its live view works); background tabs get no animation
    // frames, so the check polls on a timer.
    for (const t of tabs) {
      await t.waitForFunction(() => document.querySelector('#automaton g.state[data-state^="move-mobile-base"]:is(.current, .done)'),
        null, { timeout: 60000, polling: 100 });
    }
    const last = tabs[tabs.length - 1];
    await last.bringToFront();
    await last.keyboard.press("Escape");
    // ...and the stop, pressed in the last, reaches the robot: every tab shows it stopped.
    await last.waitForSelector('#stop-status[data-state="sent"]', { timeout: 30000 });
    // The robot was still driving: the stop found a task to stop.
    assert.match(await last.textContent("#stop-status"), /the robot is stopping/);
    for (const t of tabs) {
      await t.waitForFunction(() => document.body.dataset.outcome === "stopped", null, { timeout: 30000, polling: 100 });
    }
    assert.match(await last.textContent("#stop-status"), /Stop sent/);
    await last.screenshot({ path: `${process.env.MIDAS_ARTIFACTS || "build/web-artifacts"}/10-tabs-stopped.png` });
    assert.deepEqual(b.problems, []);
  } finally {
    await b.close();
    await server.kill("SIGTERM");
  }
});

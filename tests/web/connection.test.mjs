// The server killed during a run: the page says at once that it has lost the robot, that the
// stop cannot be sent and what to do instead (the robot's own stop button); after a restart on
// the same port it reconnects by itself, and goals and the stop work again. On a server of the
// test's own, as it is killed.
import { test } from "node:test";
import assert from "node:assert/strict";
import { openPage, startServer } from "./browser.mjs";

const GOAL = "bring migralgine to the person";

async function submit(page) {
  return page.evaluate(async (goal) => (await fetch("/api/missions", { method: "POST",
    headers: { "Content-Type": "application/json" }, body: JSON.stringify({ goal }) })).status, GOAL);
}

test("the server killed mid-run: the loss is shown, the stop is said unsent, the page recovers", async () => {
  let server = await startServer(0);
  const port = server.port;
  const b = await openPage(server.url);
  const { page } = b;
  try {
    assert.equal(await page.evaluate(() => document.body.dataset.connection), "up");
    assert.equal(await page.isHidden("#connection"), true);
    assert.equal(await submit(page), 202);
    await page.waitForSelector('#automaton g.state.current[data-state^="move-mobile-base"]', { timeout: 60000 });

    await server.kill("SIGKILL");
    // At once: the socket's end, not a silence of 25 s (the watchdog) nor a failed request.
    await page.waitForSelector("#connection:not([hidden])", { timeout: 10000 });
    assert.equal(await page.evaluate(() => document.body.dataset.connection), "lost");
    const banner = await page.textContent("#connection");
    assert.match(banner, /lost the robot/);
    assert.match(banner, /robot's own stop button/);
    assert.equal(await page.getAttribute("#connection", "role"), "alert");
    assert.doesNotMatch(await page.textContent("#doing"), /Drive|drive/);
    await b.shot("11-connection-lost");

    // The stop cannot be sent: the page says so, and what to do.
    await page.keyboard.press("Escape");
    await page.waitForSelector('#stop-status[data-state="failed"]', { timeout: 10000 });
    const said = await page.textContent("#stop-status");
    assert.match(said, /could not be sent/);
    assert.match(said, /robot's own stop button/);
    await b.shot("12-stop-not-sent");

    // The server comes back on the same port: the page finds it by itself.
    server = await startServer(port);
    await page.waitForFunction(() => document.body.dataset.connection === "up", null, { timeout: 30000 });
    assert.equal(await page.isHidden("#connection"), true);
    await page.waitForFunction(() => document.body.dataset.phase === "idle", null, { timeout: 10000 });
    assert.match(await page.textContent("#doing"), /waiting for a task/);
    // Its live view works again: a new goal's drive is shown, and the stop is sent and stops it.
    assert.equal(await submit(page), 202);
    await page.waitForSelector('#automaton g.state.current[data-state^="move-mobile-base"]', { timeout: 60000 });
    await page.keyboard.press("Escape");
    await page.waitForSelector('#stop-status[data-state="sent"]', { timeout: 10000 });
    await page.waitForFunction(() => document.body.dataset.outcome === "stopped", null, { timeout: 30000 });
    await b.shot("13-reconnected-stopped");
  } finally {
    await b.close();
    await server.kill("SIGTERM");
  }
});

test("the server restarted twice in a row: the page finds it again each time", async () => {
  let server = await startServer(0);
  const port = server.port;
  const b = await openPage(server.url);
  try {
    for (let round = 0; round < 2; ++round) {
      await server.kill("SIGKILL");
      await b.page.waitForSelector("#connection:not([hidden])", { timeout: 10000 });
      server = await startServer(port);
      await b.page.waitForFunction(() => document.body.dataset.connection === "up", null, { timeout: 30000 });
      assert.equal(await b.page.isHidden("#connection"), true);
    }
  } finally {
    await b.close();
    await server.kill("SIGTERM");
  }
});

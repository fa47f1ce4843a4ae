// Requests while the robot is busy, on the page (issue 19.3): a request given while a mission
// runs is shown waiting, in the person's words, with a Cancel button that cancels it; after the
// emergency stop the queue waits for the person ("Go on with them"); the urgent request is
// offered on the first step. Works with the real mission and with the double.
import { test } from "node:test";
import assert from "node:assert/strict";
import { openPage, idle, startServer } from "./browser.mjs";

test("a request given while busy waits, is cancelled, and after a stop waits for the person", async () => {
  const server = await startServer(0, "5");
  const b = await openPage(server.url);
  const { page } = b;
  const give = (goal) => page.evaluate(async (g) => {
    const r = await fetch("/api/missions", { method: "POST", headers: { "Content-Type": "application/json" },
      body: JSON.stringify({ goal: g }) });
    return { status: r.status, body: await r.json() };
  }, goal);
  // The double's world has no book: its water instead.
  const second = process.env.MIDAS_WEB_SERVER === "double" ? "bring water to the person" : "bring book to the person";
  try {
    await idle(page);
    if (process.env.MIDAS_WEB_SERVER !== "double") {
      assert.ok(await page.$('#what-choices button[data-request="stop and come to me"]'), "the urgent request is offered");
    }
    const first = await give("bring migralgine to the person");
    assert.equal(first.status, 202, JSON.stringify(first.body));
    await page.waitForFunction(() => document.body.dataset.phase === "running", null, { timeout: 30000 });
    // The person asks for the book through the page while the robot is busy.
    await page.click("#free-goal summary");
    await page.fill("#goal-input", second);
    await page.click("#goal-form button[type=submit]");
    await page.waitForSelector("#queued-note:not([hidden])");
    assert.match(await page.textContent("#queued-note"), /The robot is busy: your request waits \(number 1 in the queue\)/);
    await page.waitForSelector("#queue:not([hidden]) #queue-list li");
    assert.equal((await page.$$("#queue-list li")).length, 1);
    await b.shot("queue-waiting");
    // Cancelled with its button: gone from the page and from the server.
    await page.click("#queue-list li button.cancel");
    await page.waitForSelector("#queue", { state: "hidden" });
    await page.waitForSelector("#queued-note", { state: "hidden" });  // it waits no more
    const after = await page.evaluate(async () => (await (await fetch("/api/queue")).json()).requests.length);
    assert.equal(after, 0);
    // Given again, then the emergency stop: the robot stops, the request waits for the person.
    const again = await give(second);
    assert.equal(again.status, 202);
    assert.equal(again.body.queued, true);
    await page.keyboard.press("Escape");
    await page.waitForFunction(() => document.body.dataset.outcome === "stopped", null, { timeout: 30000 });
    await page.waitForSelector("#queue-held:not([hidden])");
    await b.shot("queue-held-after-stop");
    await new Promise((r) => setTimeout(r, 1000));
    assert.equal(await page.evaluate(() => document.body.dataset.outcome), "stopped", "nothing started by itself");
    await page.click("#queue-resume");
    await page.waitForFunction((id) => fetch("/api/status").then((r) => r.json()).then((s) => s.request === id),
      again.body.request, { timeout: 30000, polling: 200 });
    await page.waitForSelector("#queue", { state: "hidden" });
    await page.keyboard.press("Escape");
    await page.waitForFunction(() => document.body.dataset.outcome === "stopped", null, { timeout: 30000 });
    assert.deepEqual(b.problems, []);
  } finally {
    await b.close();
    await server.kill();
  }
});
